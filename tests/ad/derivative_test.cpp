// Every operation's derivative against its hand derivation and central finite differences, forward
// against reverse mode, second derivatives against finite differences, and the NaN traps.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "ad/derivatives.hpp"
#include "expr/evaluator.hpp"

namespace ocpgen::ad {
namespace {

using expr::Evaluator;
using expr::Graph;

double central_difference(const Evaluator& f, std::vector<double> at, std::size_t i) {
  const double h = 1e-6 * std::max(1.0, std::fabs(at[i]));
  at[i] += h;
  const double up = f(at)[0];
  at[i] -= 2 * h;
  return (up - f(at)[0]) / (2 * h);
}

struct Case {
  const char* name;
  std::function<Expr(const Expr&, const Expr&)> f;
  // Hand derivations d f / d a and d f / d b.
  std::function<double(double, double)> da, db;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"add", [](const Expr& a, const Expr& b) { return a + b; }, [](double, double) { return 1.0; }, [](double, double) { return 1.0; }},
      {"sub", [](const Expr& a, const Expr& b) { return a - b; }, [](double, double) { return 1.0; }, [](double, double) { return -1.0; }},
      {"mul", [](const Expr& a, const Expr& b) { return a * b; }, [](double, double b) { return b; }, [](double a, double) { return a; }},
      {"div", [](const Expr& a, const Expr& b) { return a / b; }, [](double, double b) { return 1 / b; }, [](double a, double b) { return -a / (b * b); }},
      {"neg", [](const Expr& a, const Expr&) { return -a; }, [](double, double) { return -1.0; }, [](double, double) { return 0.0; }},
      {"pow", [](const Expr& a, const Expr& b) { return pow(a, b); }, [](double a, double b) { return b * std::pow(a, b - 1); },
       [](double a, double b) { return std::pow(a, b) * std::log(a); }},
      {"powi", [](const Expr& a, const Expr&) { return pow(a, 5); }, [](double a, double) { return 5 * std::pow(a, 4); }, [](double, double) { return 0.0; }},
      {"pow_neg", [](const Expr& a, const Expr&) { return pow(a, -2); }, [](double a, double) { return -2 / (a * a * a); }, [](double, double) { return 0.0; }},
      {"sqrt", [](const Expr& a, const Expr&) { return sqrt(a); }, [](double a, double) { return 0.5 / std::sqrt(a); }, [](double, double) { return 0.0; }},
      {"exp", [](const Expr& a, const Expr&) { return exp(a); }, [](double a, double) { return std::exp(a); }, [](double, double) { return 0.0; }},
      {"log", [](const Expr& a, const Expr&) { return log(a); }, [](double a, double) { return 1 / a; }, [](double, double) { return 0.0; }},
      {"sin", [](const Expr& a, const Expr&) { return sin(a); }, [](double a, double) { return std::cos(a); }, [](double, double) { return 0.0; }},
      {"cos", [](const Expr& a, const Expr&) { return cos(a); }, [](double a, double) { return -std::sin(a); }, [](double, double) { return 0.0; }},
      {"tan", [](const Expr& a, const Expr&) { return tan(a); }, [](double a, double) { return 1 / (std::cos(a) * std::cos(a)); }, [](double, double) { return 0.0; }},
      {"atan", [](const Expr& a, const Expr&) { return atan(a); }, [](double a, double) { return 1 / (1 + a * a); }, [](double, double) { return 0.0; }},
      {"atan2", [](const Expr& a, const Expr& b) { return atan2(a, b); }, [](double a, double b) { return b / (a * a + b * b); },
       [](double a, double b) { return -a / (a * a + b * b); }},
      {"tanh", [](const Expr& a, const Expr&) { return tanh(a); }, [](double a, double) { return 1 / (std::cosh(a) * std::cosh(a)); }, [](double, double) { return 0.0; }},
      {"abs", [](const Expr& a, const Expr&) { return abs(a); }, [](double a, double) { return a < 0 ? -1.0 : 1.0; }, [](double, double) { return 0.0; }},
      {"min", [](const Expr& a, const Expr& b) { return min(a, b); }, [](double a, double b) { return a <= b ? 1.0 : 0.0; },
       [](double a, double b) { return a <= b ? 0.0 : 1.0; }},
      {"max", [](const Expr& a, const Expr& b) { return max(a, b); }, [](double a, double b) { return a >= b ? 1.0 : 0.0; },
       [](double a, double b) { return a >= b ? 0.0 : 1.0; }},
      {"sat", [](const Expr& a, const Expr&) { return sat(a, -0.5, 0.5); }, [](double a, double) { return std::fabs(a) < 0.5 ? 1.0 : 0.0; },
       [](double, double) { return 0.0; }},
      {"smooth_sat", [](const Expr& a, const Expr&) { return smooth_sat(a, -1.0, 1.0); },
       [](double a, double) { return 1 / (std::cosh(a) * std::cosh(a)); }, [](double, double) { return 0.0; }},
      {"select", [](const Expr& a, const Expr& b) { return select(lt(a, b), a * a, b * b * b); },
       [](double a, double b) { return a < b ? 2 * a : 0.0; }, [](double a, double b) { return a < b ? 0.0 : 3 * b * b; }},
      {"compare", [](const Expr& a, const Expr& b) { return lt(a, b) + le(a, b) + gt(a, b) + ge(a, b) + eq(a, b); },
       [](double, double) { return 0.0; }, [](double, double) { return 0.0; }},
  };
  return all;
}

TEST(Derivative, EveryOperationMatchesHandDerivationAndFiniteDifferences) {
  // Points away from kinks (abs, min, max, sat, select switch) so finite differences are valid.
  const std::vector<std::pair<double, double>> points = {{0.7, 1.3}, {1.9, 0.4}, {-0.8, 2.1}, {0.3, -1.2}};
  for (const Case& c : cases()) {
    Graph g;
    const Expr a = g.variable("a"), b = g.variable("b");
    const Expr f = c.f(a, b);
    const std::vector<Expr> grad = gradient(f, {a, b});
    const Evaluator value({f}, {a, b}), derivative(grad, {a, b});
    for (auto [x, y] : points) {
      const bool needs_positive = std::string(c.name) == "pow" || std::string(c.name) == "sqrt" || std::string(c.name) == "log";
      if (needs_positive && x <= 0) continue;
      const std::vector<double> d = derivative({x, y});
      const double tol = 1e-6 * (1 + std::fabs(c.da(x, y)) + std::fabs(c.db(x, y)));
      EXPECT_NEAR(d[0], c.da(x, y), 1e-13 * (1 + std::fabs(c.da(x, y)))) << c.name << " d/da at " << x << "," << y;
      EXPECT_NEAR(d[1], c.db(x, y), 1e-13 * (1 + std::fabs(c.db(x, y)))) << c.name << " d/db at " << x << "," << y;
      EXPECT_NEAR(d[0], central_difference(value, {x, y}, 0), tol) << c.name;
      EXPECT_NEAR(d[1], central_difference(value, {x, y}, 1), tol) << c.name;
    }
  }
}

TEST(Derivative, ForwardAndReverseModeAgree) {
  Graph g;
  const Expr a = g.variable("a"), b = g.variable("b"), c = g.variable("c");
  const std::vector<Expr> f = {sin(a * b) * exp(c), atan2(a, c) + pow(b, 3) / (1 + a * a), sqrt(a * a + b * b + c * c)};
  const std::vector<Expr> in = {a, b, c};
  const SparseMatrix J = jacobian(f, in);
  const std::vector<double> at = {0.4, -1.1, 0.9};
  const std::vector<double> Jv = Evaluator(J.to_dense().entries(), in)(at);
  for (int j = 0; j < 3; ++j) {
    std::vector<Expr> seed(3, Expr(0.0));
    seed[static_cast<std::size_t>(j)] = 1.0;
    const std::vector<double> col = Evaluator(forward(f, in, seed), in)(at);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(col[static_cast<std::size_t>(i)], Jv[static_cast<std::size_t>(j * 3 + i)], 1e-14);
  }
  for (int i = 0; i < 3; ++i) {
    std::vector<Expr> w(3, Expr(0.0));
    w[static_cast<std::size_t>(i)] = 1.0;
    const std::vector<double> row = Evaluator(reverse(f, in, w), in)(at);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(row[static_cast<std::size_t>(j)], Jv[static_cast<std::size_t>(j * 3 + i)], 1e-14);
  }
}

TEST(Derivative, SecondDerivativesMatchFiniteDifferencesOfTheGradient) {
  Graph g;
  const Expr a = g.variable("a"), b = g.variable("b"), l0 = g.variable("l0"), l1 = g.variable("l1");
  const std::vector<Expr> f = {exp(a * b) + pow(a, 3), log(1 + a * a) * cos(b) + tanh(a / b)};
  const std::vector<Expr> in = {a, b};
  const SparseMatrix H = hessian(f, {l0, l1}, in);
  const std::vector<Expr> grad = reverse(f, in, {l0, l1});
  const std::vector<Expr> all = {a, b, l0, l1};
  const std::vector<double> at = {0.3, 0.8, 1.5, -0.7};
  const std::vector<double> Hv = Evaluator(H.to_dense().entries(), all)(at);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const double fd = central_difference(Evaluator({grad[static_cast<std::size_t>(i)]}, all), at, static_cast<std::size_t>(j));
      EXPECT_NEAR(Hv[static_cast<std::size_t>(j * 2 + i)], fd, 1e-6) << i << "," << j;
    }
  EXPECT_NEAR(Hv[1], Hv[2], 1e-13);  // symmetric
}

TEST(Derivative, ThirdDerivativeOfAPolynomialIsExact) {
  Graph g;
  const Expr x = g.variable("x");
  Expr d = pow(x, 4);
  for (int k = 0; k < 3; ++k) d = gradient(d, {x})[0];
  EXPECT_DOUBLE_EQ(Evaluator({d}, {x})({1.5})[0], 24 * 1.5);
}

TEST(NanTrap, InactiveSelectBranchDoesNotLeakIntoTheDerivative) {
  Graph g;
  const Expr x = g.variable("x");
  // sqrt and log are NaN for x < 0; that branch is inactive there.
  const Expr f = select(gt(x, 0.0), sqrt(x) + log(x), -x);
  const std::vector<double> d = Evaluator({gradient(f, {x})[0], f}, {x})({-2.0});
  EXPECT_EQ(d[0], -1.0);
  EXPECT_EQ(d[1], 2.0);
  // min and max differentiate through selects too: fmin(NaN, 1) = 1 picks the constant, and the
  // NaN derivative of sqrt(-1) stays in the inactive branch.
  const Expr m = max(x, 0.0) * 3.0 + min(sqrt(x), 1.0);
  EXPECT_EQ(Evaluator({gradient(m, {x})[0]}, {x})({-1.0})[0], 0.0);
}

TEST(NanTrap, SqrtDerivativeAtZeroIsInfiniteNotSilentlyWrong) {
  Graph g;
  const Expr x = g.variable("x");
  EXPECT_TRUE(std::isinf(Evaluator({gradient(sqrt(x), {x})[0]}, {x})({0.0})[0]));
  // The documented remedy: an offset keeps the derivative finite.
  EXPECT_TRUE(std::isfinite(Evaluator({gradient(sqrt(x * x + 1e-12), {x})[0]}, {x})({0.0})[0]));
}

TEST(Derivative, ConstantExponentOfPowHasNoLogTerm) {
  Graph g;
  const Expr x = g.variable("x");
  // d/dx x^2.5 never builds log(x): at x = 0 it is 0, not 0 * log(0) = NaN.
  EXPECT_EQ(Evaluator({gradient(pow(x, 2.5), {x})[0]}, {x})({0.0})[0], 0.0);
}

}  // namespace
}  // namespace ocpgen::ad
