// The emitted C++ (compiled into this test with -Wall -Wextra -pedantic -Werror) against the graph
// evaluator: values, Jacobians and the variational product agree to 1e-12 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "emitted_test_functions.hpp"
#include "expr/evaluator.hpp"
#include "test_functions.hpp"

namespace ocpgen::test {
namespace {

namespace gen = ocpgen_test_generated;
using Call = std::function<void(const std::vector<const double*>&, const std::vector<double*>&)>;

const std::map<std::string, Call>& compiled() {
  static const std::map<std::string, Call> calls = {
      {"aircraft_f", [](const auto& in, const auto& out) { gen::aircraft_f(in[0], in[1], in[2], out[0]); }},
      {"aircraft_jacobian_dense", [](const auto& in, const auto& out) { gen::aircraft_jacobian_dense(in[0], in[1], in[2], out[0]); }},
      {"aircraft_jacobian_nonzeros", [](const auto& in, const auto& out) { gen::aircraft_jacobian_nonzeros(in[0], in[1], in[2], out[0]); }},
      {"aircraft_forward", [](const auto& in, const auto& out) { gen::aircraft_forward(in[0], in[1], in[2], in[3], out[0], out[1]); }},
      {"every_op", [](const auto& in, const auto& out) { gen::every_op(in[0], out[0], out[1]); }},
  };
  return calls;
}

void expect_close(double emitted, double evaluated, const std::string& what) {
  if (std::isnan(evaluated)) {
    EXPECT_TRUE(std::isnan(emitted)) << what;
    return;
  }
  EXPECT_NEAR(emitted, evaluated, 1e-12 * std::max(1.0, std::fabs(evaluated))) << what;
}

// Inputs near a flight condition, perturbed off SO(3) so the Gram-Schmidt terms are exercised.
std::vector<double> point(const emit::CppInput& in, std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  std::vector<double> v(in.symbols.size());
  const std::vector<double> trim = level_flight_state(50, 0.1, 4.6, 0.19);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = (in.name == "x" ? trim[i] : 0.0) + d(rng);
  if (in.name == "a") v = {0.8 + d(rng), 1.3 + d(rng)};
  return v;
}

TEST(CompiledFunction, MatchesTheEvaluator) {
  expr::Graph g;
  const TestFunctions t = build_test_functions(g);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 3; ++trial)
    for (const emit::CppFunction& f : t.functions) {
      std::vector<std::vector<double>> in_values;
      std::vector<expr::Expr> inputs;
      std::vector<double> flat;
      for (const emit::CppInput& in : f.inputs) {
        in_values.push_back(point(in, rng));
        inputs.insert(inputs.end(), in.symbols.begin(), in.symbols.end());
        flat.insert(flat.end(), in_values.back().begin(), in_values.back().end());
      }
      std::vector<std::vector<double>> out_values;
      std::vector<const double*> in_ptrs;
      std::vector<double*> out_ptrs;
      for (const auto& v : in_values) in_ptrs.push_back(v.data());
      for (const emit::CppOutput& o : f.outputs) out_values.emplace_back(o.entries.size(), -12345.0);
      for (auto& v : out_values) out_ptrs.push_back(v.data());
      compiled().at(f.name)(in_ptrs, out_ptrs);
      for (std::size_t k = 0; k < f.outputs.size(); ++k) {
        const std::vector<double> expected = expr::evaluate(f.outputs[k].entries, inputs, flat);
        for (std::size_t i = 0; i < expected.size(); ++i)
          expect_close(out_values[k][i], expected[i], f.name + " " + f.outputs[k].name + "[" + std::to_string(i) + "]");
      }
    }
}

TEST(CompiledFunction, NonzerosAndPatternRebuildTheDenseJacobian) {
  const double x[22] = {1, 2, 3, 49, 1, -2, 0.99, 0.01, 0.1, -0.01, 1, 0.02, -0.1, -0.02, 0.99, 0.1, -0.2, 0.05, 1, 4, -1, 0.2};
  const double u[4] = {1, -1, 0.5, 0.3}, p[3] = {1, -2, 0.5};
  std::array<double, 22 * 26> dense{};
  std::array<double, gen::aircraft_jacobian_row.size()> nz{};
  gen::aircraft_jacobian_dense(x, u, p, dense.data());
  gen::aircraft_jacobian_nonzeros(x, u, p, nz.data());
  std::array<double, 22 * 26> rebuilt{};
  for (int j = 0; j < 26; ++j)
    for (int k = gen::aircraft_jacobian_col_start[static_cast<std::size_t>(j)]; k < gen::aircraft_jacobian_col_start[static_cast<std::size_t>(j) + 1]; ++k)
      rebuilt[static_cast<std::size_t>(j * 22 + gen::aircraft_jacobian_row[static_cast<std::size_t>(k)])] = nz[static_cast<std::size_t>(k)];
  EXPECT_EQ(rebuilt, dense);
  EXPECT_LT(gen::aircraft_jacobian_row.size(), 22u * 26u / 2u);  // sparse: under half the entries
}

}  // namespace
}  // namespace ocpgen::test
