#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "expr/evaluator.hpp"
#include "model_text.hpp"

namespace ocpgen::model {
namespace {

using testing::load_text;
using testing::minimal_model;

double value_of(const ocp::Problem& p, const expr::Expr& e, const std::vector<double>& x,
                const std::vector<double>& u, const std::vector<double>& params) {
  std::vector<expr::Expr> inputs = p.x;
  inputs.insert(inputs.end(), p.u.begin(), p.u.end());
  inputs.insert(inputs.end(), p.p.begin(), p.p.end());
  std::vector<double> values = x;
  values.insert(values.end(), u.begin(), u.end());
  values.insert(values.end(), params.begin(), params.end());
  return expr::evaluate({e}, inputs, values)[0];
}

TEST(Lowering, SymbolsGetOffsetsInDeclarationOrderAndKeepComments) {
  auto l = load_text("state a[2]   # m\nstate b\ncontrol c[3]\nparam w[2, 3] = 1\n"
                     "der a = [c[0], c[1]]\nder b = c[2]\n");
  ASSERT_TRUE(l.problem) << l.report;
  const ocp::Problem& p = *l.problem;
  ASSERT_EQ(p.states.size(), 2u);
  EXPECT_EQ(p.states[1].offset, 2);
  EXPECT_EQ(p.states[0].comment, "m");
  EXPECT_EQ(p.x.size(), 3u);
  EXPECT_EQ(p.u.size(), 3u);
  ASSERT_EQ(p.parameters.size(), 1u);
  EXPECT_EQ(p.parameters[0].rows, 2);
  EXPECT_EQ(p.parameters[0].cols, 3);
  EXPECT_EQ(p.parameters[0].default_value, std::vector<double>(6, 1.0));  // scalar default spread
  EXPECT_EQ(p.ode.size(), 3u);
}

TEST(Lowering, LetsMayBeUsedBeforeTheyAreWritten) {
  auto l = load_text("state x\ncontrol u\nder x = a\nlet a = 2 * b\nlet b = u + x\n");
  ASSERT_TRUE(l.problem) << l.report;
  EXPECT_DOUBLE_EQ(value_of(*l.problem, l.problem->ode[0], {1}, {2}, {}), 6.0);
  ASSERT_EQ(l.problem->named.size(), 2u);
  EXPECT_EQ(l.problem->named[0].first, "a");
}

TEST(Lowering, MatrixFromColumnsTransposeAndProducts) {
  auto l = load_text("state v[3]\ncontrol u\nlet M = [[1, 0, 0], [0, 2, 0], [0, 0, 3]]\n"
                     "der v = transpose(M) * v + cross(v, [0, 0, 1]) * u + dot(v, v) * [1, 1, 1] .* v\n");
  ASSERT_TRUE(l.problem) << l.report;
  // v = (1, 2, 3), u = 1: M^T v = (1, 4, 9); v x e3 = (2, -1, 0); |v|^2 v = 14 (1, 2, 3)
  std::vector<double> x = {1, 2, 3};
  EXPECT_DOUBLE_EQ(value_of(*l.problem, l.problem->ode[0], x, {1}, {}), 1 + 2 + 14);
  EXPECT_DOUBLE_EQ(value_of(*l.problem, l.problem->ode[1], x, {1}, {}), 4 - 1 + 28);
  EXPECT_DOUBLE_EQ(value_of(*l.problem, l.problem->ode[2], x, {1}, {}), 9 + 0 + 42);
}

TEST(Lowering, CostRowsWeightsAndDt) {
  auto l = load_text(std::string(minimal_model) + "param r[2] = [3, 4]\ncost c = [x; u] - r weight r * dt\n"
                     "terminal cost t = x weight 5\ndiscretization {\n horizon = 2\n intervals = 4\n}\n");
  ASSERT_TRUE(l.problem) << l.report;
  const ocp::Problem& p = *l.problem;
  ASSERT_EQ(p.stage_cost.residual.size(), 2u);
  EXPECT_EQ(p.stage_cost.row_names[1], "c[1]");
  EXPECT_DOUBLE_EQ(value_of(p, p.stage_cost.weight[1], {0}, {0}, {3, 4}), 4 * 0.5);
  EXPECT_DOUBLE_EQ(value_of(p, p.stage_cost.residual[0], {7}, {0}, {3, 4}), 4.0);
  EXPECT_EQ(p.terminal_cost.row_names[0], "t");
  EXPECT_EQ(p.discretization.N, 4);
}

TEST(Lowering, BackedOffSoftConstraintIsNormalised) {
  auto l = load_text(std::string(minimal_model) +
                     "param w = 7\nsoft constraint c: x <= 2 backoff 0.2 l1 w l2 3\n"
                     "soft constraint d: x * x >= 4 backoff 0.25 l1 1\n");
  ASSERT_TRUE(l.problem) << l.report;
  const ocp::ConstraintRows& c = l.problem->stage_constraints;
  ASSERT_EQ(c.h.size(), 2u);
  // x / ((1 - 0.2) 2) <= 1
  EXPECT_DOUBLE_EQ(value_of(*l.problem, c.h[0], {1.6}, {0}, {7}), 1.0);
  EXPECT_DOUBLE_EQ(c.upper[0].constant_value(), 1.0);
  EXPECT_TRUE(std::isinf(c.lower[0].constant_value()));
  // x^2 / ((1 + 0.25) 4) >= 1
  EXPECT_DOUBLE_EQ(value_of(*l.problem, c.h[1], {std::sqrt(5.0)}, {0}, {7}), 1.0);
  EXPECT_DOUBLE_EQ(c.lower[1].constant_value(), 1.0);
  EXPECT_DOUBLE_EQ(value_of(*l.problem, c.z_upper[0], {0}, {0}, {7}), 7.0);
  EXPECT_DOUBLE_EQ(c.Z_upper[0].constant_value(), 3.0);
  EXPECT_DOUBLE_EQ(c.Z_upper[1].constant_value(), 0.0);
  EXPECT_EQ(c.soft, (std::vector<bool>{true, true}));
}

TEST(Lowering, WhenFlagOpensTheBoundsOfAnInactiveRow) {
  auto l = load_text(std::string(minimal_model) +
                     "param on = 1\nconstraint c: x >= 1 when on\n");
  ASSERT_TRUE(l.problem) << l.report;
  const ocp::ConstraintRows& c = l.problem->stage_constraints;
  EXPECT_DOUBLE_EQ(value_of(*l.problem, c.lower[0], {0}, {0}, {1}), 1.0);
  EXPECT_EQ(value_of(*l.problem, c.lower[0], {0}, {0}, {0}), -std::numeric_limits<double>::infinity());
}

TEST(Lowering, ExpressionOnBothSidesBecomesADifference) {
  auto l = load_text(std::string(minimal_model) + "constraint c: x <= u\n");
  ASSERT_TRUE(l.problem) << l.report;
  const ocp::ConstraintRows& c = l.problem->stage_constraints;
  EXPECT_DOUBLE_EQ(value_of(*l.problem, c.h[0], {5}, {2}, {}), 3.0);
  EXPECT_DOUBLE_EQ(c.upper[0].constant_value(), 0.0);
}

TEST(Lowering, BoundsOnVectorsAndSplitBoundsMerge) {
  auto l = load_text("state x[2]\ncontrol u\nder x = [u, u]\nparam b[2] = [1, 2]\n"
                     "bound -b <= x <= b\nbound u >= 0\nbound u <= 3\n");
  ASSERT_TRUE(l.problem) << l.report;
  const ocp::Problem& p = *l.problem;
  ASSERT_EQ(p.state_bounds.size(), 2u);
  EXPECT_EQ(p.state_bounds[1].index, 1);
  EXPECT_DOUBLE_EQ(value_of(p, p.state_bounds[1].lower, {0, 0}, {0}, {1, 2}), -2.0);
  ASSERT_EQ(p.control_bounds.size(), 1u);
  EXPECT_DOUBLE_EQ(p.control_bounds[0].lower.constant_value(), 0.0);
  EXPECT_DOUBLE_EQ(p.control_bounds[0].upper.constant_value(), 3.0);
}

TEST(Lowering, LoopsUnrollWithIndexedRowNames) {
  auto l = load_text(std::string(minimal_model) + "const n = 3\nparam c[n] = [1, 2, 3]\n"
                     "for j in 0 .. n - 1 {\n let d = x - c[j]\n constraint gap: d * d >= 1\n}\n");
  ASSERT_TRUE(l.problem) << l.report;
  const ocp::ConstraintRows& rows = l.problem->stage_constraints;
  ASSERT_EQ(rows.h.size(), 3u);
  EXPECT_EQ(rows.row_names[2], "gap[2]");
  EXPECT_DOUBLE_EQ(value_of(*l.problem, rows.h[2], {1}, {0}, {1, 2, 3}), 4.0);
}

TEST(Lowering, DiscretizationSettings) {
  auto l = load_text(std::string(minimal_model) +
                     "discretization {\n horizon = 3\n intervals = 6\n integrator = gauss\n stages = 3\n"
                     " steps = 2\n newton_iterations = 4\n}\n");
  ASSERT_TRUE(l.problem) << l.report;
  const ocp::Discretization& d = l.problem->discretization;
  EXPECT_EQ(d.integrator, ocp::Integrator::gauss_legendre);
  EXPECT_EQ(d.stages, 3);
  EXPECT_EQ(d.steps, 2);
  EXPECT_EQ(d.newton_iterations, 4);
  EXPECT_DOUBLE_EQ(d.dt(), 0.5);
  auto rk4 = load_text(std::string(minimal_model) + "discretization {\n integrator = rk4\n}\n");
  ASSERT_TRUE(rk4.problem) << rk4.report;
  EXPECT_EQ(rk4.problem->discretization.stages, 4);
}

TEST(Lowering, IncludeSplicesAnotherFileRelativeToTheIncluder) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "ocpgen_include_test";
  fs::create_directories(dir / "shared");
  std::ofstream(dir / "shared" / "constants.ocp") << "const k = 4   # 1/s\n";
  auto l = load_text(std::string("include \"shared/constants.ocp\"\n") + minimal_model + "cost c = k * x weight 1\n",
                     (dir / "model.ocp").string());
  ASSERT_TRUE(l.problem) << l.report;
  EXPECT_DOUBLE_EQ(value_of(*l.problem, l.problem->stage_cost.residual[0], {2}, {0}, {}), 8.0);
  fs::remove_all(dir);
}

TEST(Lowering, ProblemIsNamedAfterTheFile) {
  auto l = load_text(minimal_model, "dir/my-model.ocp");
  ASSERT_TRUE(l.problem) << l.report;
  EXPECT_EQ(l.problem->name, "my_model");
}

}  // namespace
}  // namespace ocpgen::model
