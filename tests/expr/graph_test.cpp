// Hash-consing, simplification (with node counts), literals, the evaluator and operation counts.
#include <gtest/gtest.h>

#include <cmath>

#include "expr/evaluator.hpp"
#include "expr/graph.hpp"

namespace ocpgen::expr {
namespace {

// Operation nodes in the graph (constants are values, not work).
int operation_nodes(const Graph& g) {
  int n = 0;
  for (int id = 0; id < g.size(); ++id) n += g.node(id).op != Op::constant;
  return n;
}

TEST(Graph, SameOperationOnSameOperandsIsOneNode) {
  Graph g;
  const Expr x = g.variable("x"), y = g.variable("y");
  const int before = g.size();
  const Expr a = sin(x * y), b = sin(x * y);
  EXPECT_TRUE(same(a, b));
  EXPECT_EQ(g.size(), before + 2);  // one mul, one sin
}

TEST(Graph, CommutativeOperandsAreCanonicalised) {
  Graph g;
  const Expr x = g.variable("x"), y = g.variable("y");
  EXPECT_TRUE(same(x * y, y * x));
  EXPECT_TRUE(same(x + y, y + x));
  EXPECT_TRUE(same(min(x, y), min(y, x)));
  EXPECT_FALSE(same(x - y, y - x));
  EXPECT_FALSE(same(x / y, y / x));
}

TEST(Graph, EachVariableCallIsANewSymbol) {
  Graph g;
  const Expr a = g.variable("a"), b = g.variable("a");
  EXPECT_FALSE(same(a, b));
  EXPECT_EQ(g.variable_count(), 2);
  EXPECT_EQ(g.variable_name(1), "a");
}

TEST(Graph, LocalSimplificationsBuildNoNode) {
  Graph g;
  const Expr x = g.variable("x");
  const Expr y = g.variable("y");
  const Expr x_lt_y = lt(x, y);
  const int before = operation_nodes(g);
  EXPECT_TRUE(same(x + 0.0, x));
  EXPECT_TRUE(same(0.0 + x, x));
  EXPECT_TRUE(same(x * 1.0, x));
  EXPECT_TRUE(same(x / 1.0, x));
  EXPECT_TRUE((x * 0.0).is_constant(0.0));
  EXPECT_TRUE((x - x).is_constant(0.0));
  EXPECT_TRUE(same(x - 0.0, x));
  EXPECT_TRUE(same(select(1.0, x, y), x));
  EXPECT_TRUE(same(select(0.0, x, y), y));
  EXPECT_TRUE(same(select(x_lt_y, x, x), x));
  EXPECT_TRUE(same(pow(x, 1), x));
  EXPECT_TRUE(pow(x, 0).is_constant(1.0));
  EXPECT_TRUE(lt(x, x).is_constant(0.0));
  EXPECT_TRUE(le(x, x).is_constant(1.0));
  EXPECT_EQ(operation_nodes(g), before);
}

TEST(Graph, NegationsCancel) {
  Graph g;
  const Expr x = g.variable("x"), y = g.variable("y");
  EXPECT_TRUE(same(-(-x), x));
  EXPECT_TRUE(same(x + (-y), x - y));
  EXPECT_TRUE(same(x - (-y), x + y));
  EXPECT_TRUE(same((-x) * (-y), x * y));
  EXPECT_TRUE(same(-(x - y), y - x));
  EXPECT_TRUE(same(abs(-x), abs(x)));
}

TEST(Graph, ConstantsFold) {
  Graph g;
  const Expr two = g.constant(2.0);
  const Expr e = sqrt(two * 8.0) + exp(g.constant(0.0));
  ASSERT_TRUE(e.is_constant());
  EXPECT_DOUBLE_EQ(e.constant_value(), 5.0);
  EXPECT_TRUE(same(g.constant(3.0), g.constant(3.0)));
}

TEST(Graph, LiteralsFoldWithoutAGraphAndJoinOnUse) {
  const Expr a = Expr(3.0) * 2.0 + 1.0;
  EXPECT_TRUE(a.is_literal());
  EXPECT_DOUBLE_EQ(a.constant_value(), 7.0);
  Graph g;
  const Expr x = g.variable("x");
  const Expr y = x * a;
  EXPECT_EQ(y.graph(), &g);
  EXPECT_DOUBLE_EQ(evaluate({y}, {x}, {2.0})[0], 14.0);
}

TEST(Graph, OperandsOfDifferentGraphsAreRejected) {
  Graph g, h;
  const Expr x = g.variable("x"), y = h.variable("y");
  EXPECT_THROW(x + y, std::invalid_argument);
}

TEST(Graph, IntegerPowersAreExpandedExactly) {
  Graph g;
  const Expr x = g.variable("x");
  const Expr p10 = pow(x, 10);
  // x^10 by square-and-multiply: x^2, x^4, x^8, x^8 * x^2 = 4 multiplications.
  EXPECT_EQ(count_operations({p10}).nodes, 4);
  EXPECT_EQ(evaluate({p10}, {x}, {1.5})[0], 1.5 * 1.5 * 1.5 * 1.5 * 1.5 * 1.5 * 1.5 * 1.5 * 1.5 * 1.5);
  EXPECT_DOUBLE_EQ(evaluate({pow(x, -3)}, {x}, {2.0})[0], 0.125);
  EXPECT_TRUE(same(pow(x, 2.0), x * x));  // a double that is an integer takes the exact path
  EXPECT_EQ(pow(x, 2.5).op(), Op::pow);
  EXPECT_DOUBLE_EQ(evaluate({pow(x, 2.5)}, {x}, {4.0})[0], 32.0);
}

TEST(Evaluator, EvaluatesEveryOperation) {
  Graph g;
  const Expr x = g.variable("x"), y = g.variable("y");
  const std::vector<Expr> out = {x + y, x - y, x * y, x / y, -x, sqrt(x), exp(x), log(x), sin(x), cos(x),
                                 tan(x), atan(x), atan2(x, y), tanh(x), abs(-x), min(x, y), max(x, y),
                                 lt(x, y), le(y, x), gt(x, y), ge(x, y), eq(x, x + 0.0), select(lt(x, y), x, y),
                                 sat(x, -0.1, 0.2), pow(x, y)};
  const double a = 0.3, b = 1.7;
  const std::vector<double> expected = {a + b, a - b, a * b, a / b, -a, std::sqrt(a), std::exp(a), std::log(a),
                                        std::sin(a), std::cos(a), std::tan(a), std::atan(a), std::atan2(a, b),
                                        std::tanh(a), a, a, b, 1, 0, 0, 0, 1, a, 0.2, std::pow(a, b)};
  const std::vector<double> v = evaluate(out, {x, y}, {a, b});
  ASSERT_EQ(v.size(), expected.size());
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_DOUBLE_EQ(v[i], expected[i]) << i;
}

TEST(Evaluator, SmoothSaturationHasSlopeOneAtTheMiddleAndStaysInside) {
  Graph g;
  const Expr x = g.variable("x");
  const Evaluator f({smooth_sat(x, -1.0, 3.0)}, {x});
  EXPECT_DOUBLE_EQ(f({1.0})[0], 1.0);
  EXPECT_NEAR((f({1.0 + 1e-6})[0] - f({1.0 - 1e-6})[0]) / 2e-6, 1.0, 1e-8);
  EXPECT_GT(f({-100.0})[0], -1.0 - 1e-12);
  EXPECT_LT(f({100.0})[0], 3.0 + 1e-12);
}

TEST(Evaluator, SelectIgnoresTheInactiveBranch) {
  Graph g;
  const Expr x = g.variable("x");
  const Expr guarded = select(gt(x, 0.0), log(x), 0.0);
  EXPECT_EQ(evaluate({guarded}, {x}, {-1.0})[0], 0.0);
}

TEST(Evaluator, MissingInputIsAnError) {
  Graph g;
  const Expr x = g.variable("x"), y = g.variable("y");
  EXPECT_THROW(evaluate({x + y}, {x}, {1.0}), std::invalid_argument);
}

TEST(OperationCount, CountsSharedNodesOnceAndDropsDeadOnes) {
  Graph g;
  const Expr x = g.variable("x"), y = g.variable("y");
  const Expr s = sin(x * y);
  [[maybe_unused]] const Expr dead = cos(x) * exp(y);
  const OperationCount c = count_operations({s + s * s, s});
  EXPECT_EQ(c.nodes, 4);  // x*y, sin, s*s, +
  EXPECT_EQ(c.variables, 2);
  EXPECT_EQ(c.flops, 1 + 20 + 1 + 1);
}

}  // namespace
}  // namespace ocpgen::expr
