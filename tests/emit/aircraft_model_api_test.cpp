// The committed aircraft model (generated/aircraft): its value-only functions and Jacobian
// patterns agree with the full functions at random points near the trim, and its NodeData and
// SoftRowIndex agree with the model file as the front end reads it (parameter offsets, the rows
// each soft constraint names).
#include <gtest/gtest.h>

#include <random>
#include <type_traits>

#include "aircraft_model.hpp"
#include "model/load.hpp"
#include "model_checks.hpp"

namespace ocpgen::test {
namespace {

using M = aircraft::Model;
using aircraft::NodeData;
using aircraft::SoftRowIndex;
static_assert(HasValueFunctions<M> && HasJacobianPatterns<M>);
static_assert(std::is_same_v<decltype(NodeData::Qbeta), double>);
static_assert(std::is_same_v<decltype(NodeData::obstacle_center), std::array<double, 9>>);
static_assert(NodeData::wind_offset + NodeData::wind_size == M::np);
static_assert(NodeData::from_parameters(M::default_parameters).Qbeta == M::default_parameters[NodeData::Qbeta_offset]);

ocp::Problem aircraft_problem_from_the_model_file() {
  model::SourceFiles files;
  model::Diagnostics diagnostics;
  std::optional<ocp::Problem> problem =
      model::load_model(std::string(OCPGEN_SOURCE_DIR) + "/models/aircraft.ocp", files, diagnostics, "aircraft");
  EXPECT_TRUE(problem.has_value()) << diagnostics.render(files);
  return problem ? std::move(*problem) : ocp::Problem{};
}

// Parameters with every obstacle active and placed near the aircraft, so that the obstacle rows'
// derivatives are exercised, plus noise on every entry.
std::array<double, M::np> parameters_near(const double* x, std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  NodeData data = NodeData::from_parameters(M::default_parameters);
  for (int j = 0; j < 3; ++j) {
    data.obstacle_active[static_cast<std::size_t>(j)] = 1.0;
    data.obstacle_radius[static_cast<std::size_t>(j)] = 5.0 + j;
    for (int i = 0; i < 3; ++i) data.obstacle_center[static_cast<std::size_t>(3 * j + i)] = x[i] + 10.0 * (i == j) + d(rng);
  }
  std::array<double, M::np> p{};
  data.to_parameters(p);
  for (double& v : p) v *= 1.0 + 0.1 * d(rng);
  return p;
}

// A state and control near the trim (the default references) and parameters near them.
struct Point {
  std::array<double, M::nx> x;
  std::array<double, M::nu> u;
  std::array<double, M::np> p;
};
Point point_near_the_trim(std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-0.2, 0.2);
  const NodeData defaults = NodeData::from_parameters(M::default_parameters);
  Point at{defaults.x_ref, defaults.u_ref, {}};
  for (double& v : at.x) v += d(rng);
  for (double& v : at.u) v += d(rng);
  at.p = parameters_near(at.x.data(), rng);
  return at;
}

TEST(AircraftModel, ValueFunctionsEqualTheFullFunctionsValues) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Point at = point_near_the_trim(rng);
    expect_value_functions_match<M>(at.x.data(), at.u.data(), at.p.data());
  }
}

TEST(AircraftModel, EveryJacobianNonzeroIsInsideItsPattern) {
  expect_valid_patterns<M>();
  std::mt19937 rng(12);
  const int pattern_nonzeros = static_cast<int>(
      M::stage_residual_jacobian_x_row.size() + M::stage_residual_jacobian_u_row.size() +
      M::terminal_residual_jacobian_x_row.size() + M::stage_constraint_jacobian_x_row.size() +
      M::stage_constraint_jacobian_u_row.size() + M::terminal_constraint_jacobian_x_row.size());
  int most = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Point at = point_near_the_trim(rng);
    most = std::max(most, expect_jacobians_inside_patterns<M>(at.x.data(), at.u.data(), at.p.data()));
  }
  // The patterns are the structural ones: at a generic point every entry of them is nonzero.
  EXPECT_EQ(most, pattern_nonzeros);
}

TEST(AircraftModel, NodeDataRoundTripsTheParameterVector) {
  const NodeData d = NodeData::from_parameters(M::default_parameters);
  std::array<double, M::np> back{};
  d.to_parameters(back);
  EXPECT_EQ(back, M::default_parameters);
  std::array<double, M::np> distinct{};
  for (int i = 0; i < M::np; ++i) distinct[static_cast<std::size_t>(i)] = i + 0.5;
  std::array<double, M::np> again{};
  NodeData::from_parameters(distinct).to_parameters(again);
  EXPECT_EQ(again, distinct);
  EXPECT_EQ(NodeData::from_parameters(distinct).obstacle_center[4], NodeData::obstacle_center_offset + 4.5);
}

TEST(AircraftModel, NodeDataOffsetsAreTheModelFilesParameters) {
  const ocp::Problem problem = aircraft_problem_from_the_model_file();
  const std::vector<std::tuple<std::string, int, int>> generated = {
      {"x_ref", NodeData::x_ref_offset, NodeData::x_ref_size}, {"Qbeta", NodeData::Qbeta_offset, NodeData::Qbeta_size},
      {"W_obs_l1", NodeData::W_obs_l1_offset, NodeData::W_obs_l1_size},
      {"obstacle_center", NodeData::obstacle_center_offset, NodeData::obstacle_center_size},
      {"wind", NodeData::wind_offset, NodeData::wind_size}};
  for (const auto& [name, offset, size] : generated) {
    auto found = std::find_if(problem.parameters.begin(), problem.parameters.end(),
                              [&](const ocp::Parameter& par) { return par.name == name; });
    ASSERT_NE(found, problem.parameters.end()) << name;
    EXPECT_EQ(found->offset, offset) << name;
    EXPECT_EQ(found->size(), size) << name;
  }
}

TEST(AircraftModel, SoftRowIndicesNameTheRowsOfIdxsh) {
  const ocp::Problem problem = aircraft_problem_from_the_model_file();
  const std::vector<std::string>& rows = problem.stage_constraints.row_names;
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(M::nh));
  const auto row_of = [&](int slack) { return rows[static_cast<std::size_t>(M::idxsh[static_cast<std::size_t>(slack)])]; };
  EXPECT_EQ(row_of(SoftRowIndex::CL_max), "CL_max");
  EXPECT_EQ(row_of(SoftRowIndex::CL_min), "CL_min");
  EXPECT_EQ(row_of(SoftRowIndex::V_max), "V_max");
  EXPECT_EQ(row_of(SoftRowIndex::F3_max), "F3_max");
  EXPECT_EQ(row_of(SoftRowIndex::F3_min), "F3_min");
  EXPECT_EQ(row_of(SoftRowIndex::TR_max), "TR_max");
  EXPECT_EQ(row_of(SoftRowIndex::TR_min), "TR_min");
  static_assert(SoftRowIndex::obstacle_count == 3 && SoftRowIndex::obstacle + SoftRowIndex::obstacle_count == M::nsh);
  for (int j = 0; j < SoftRowIndex::obstacle_count; ++j)
    EXPECT_EQ(row_of(SoftRowIndex::obstacle + j), "obstacle[" + std::to_string(j) + "]");
}

}  // namespace
}  // namespace ocpgen::test
