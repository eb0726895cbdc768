#include "expr/op_table.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace ocpgen::expr {
namespace {

Expr zero(const Expr*, const Expr&, int) { return Expr(0.0); }
double no_value(double, double, double) { throw std::logic_error("constant and variable nodes have no op value"); }

// Derivatives through select, not products with 0/1 flags: see the NaN note in graph.hpp.
Expr select_partial(const Expr* a, const Expr&, int i) {
  if (i == 0) return Expr(0.0);
  return i == 1 ? select(a[0], 1.0, 0.0) : select(a[0], 0.0, 1.0);
}
Expr min_partial(const Expr* a, const Expr&, int i) {
  return i == 0 ? select(le(a[0], a[1]), 1.0, 0.0) : select(le(a[0], a[1]), 0.0, 1.0);
}
Expr max_partial(const Expr* a, const Expr&, int i) {
  return i == 0 ? select(ge(a[0], a[1]), 1.0, 0.0) : select(ge(a[0], a[1]), 0.0, 1.0);
}

const std::array<OpInfo, static_cast<std::size_t>(Op::count_)> table = {{
    {"constant", 0, false, 0, no_value, zero, ""},
    {"variable", 0, false, 0, no_value, zero, ""},
    {"add", 2, true, 1, [](double a, double b, double) { return a + b; },
     [](const Expr*, const Expr&, int) { return Expr(1.0); }, "({0} + {1})"},
    {"sub", 2, false, 1, [](double a, double b, double) { return a - b; },
     [](const Expr*, const Expr&, int i) { return Expr(i == 0 ? 1.0 : -1.0); }, "({0} - {1})"},
    {"mul", 2, true, 1, [](double a, double b, double) { return a * b; },
     [](const Expr* a, const Expr&, int i) { return a[1 - i]; }, "({0} * {1})"},
    {"div", 2, false, 4, [](double a, double b, double) { return a / b; },
     [](const Expr* a, const Expr& r, int i) { return i == 0 ? 1.0 / a[1] : -r / a[1]; }, "({0} / {1})"},
    {"neg", 1, false, 1, [](double a, double, double) { return -a; },
     [](const Expr*, const Expr&, int) { return Expr(-1.0); }, "(-{0})"},
    {"pow", 2, false, 40, [](double a, double b, double) { return std::pow(a, b); },
     [](const Expr* a, const Expr& r, int i) { return i == 0 ? a[1] * pow(a[0], a[1] - 1.0) : r * log(a[0]); },
     "std::pow({0}, {1})"},
    {"sqrt", 1, false, 8, [](double a, double, double) { return std::sqrt(a); },
     [](const Expr*, const Expr& r, int) { return 0.5 / r; }, "std::sqrt({0})"},
    {"exp", 1, false, 20, [](double a, double, double) { return std::exp(a); },
     [](const Expr*, const Expr& r, int) { return r; }, "std::exp({0})"},
    {"log", 1, false, 20, [](double a, double, double) { return std::log(a); },
     [](const Expr* a, const Expr&, int) { return 1.0 / a[0]; }, "std::log({0})"},
    {"sin", 1, false, 20, [](double a, double, double) { return std::sin(a); },
     [](const Expr* a, const Expr&, int) { return cos(a[0]); }, "std::sin({0})"},
    {"cos", 1, false, 20, [](double a, double, double) { return std::cos(a); },
     [](const Expr* a, const Expr&, int) { return -sin(a[0]); }, "std::cos({0})"},
    {"tan", 1, false, 20, [](double a, double, double) { return std::tan(a); },
     [](const Expr*, const Expr& r, int) { return 1.0 + r * r; }, "std::tan({0})"},
    {"atan", 1, false, 20, [](double a, double, double) { return std::atan(a); },
     [](const Expr* a, const Expr&, int) { return 1.0 / (1.0 + a[0] * a[0]); }, "std::atan({0})"},
    {"atan2", 2, false, 25, [](double a, double b, double) { return std::atan2(a, b); },
     [](const Expr* a, const Expr&, int i) {
       const Expr d = a[0] * a[0] + a[1] * a[1];
       return i == 0 ? a[1] / d : -a[0] / d;
     },
     "std::atan2({0}, {1})"},
    {"tanh", 1, false, 20, [](double a, double, double) { return std::tanh(a); },
     [](const Expr*, const Expr& r, int) { return 1.0 - r * r; }, "std::tanh({0})"},
    {"abs", 1, false, 1, [](double a, double, double) { return std::fabs(a); },
     [](const Expr* a, const Expr&, int) { return select(lt(a[0], 0.0), -1.0, 1.0); }, "std::fabs({0})"},
    {"min", 2, true, 1, [](double a, double b, double) { return std::fmin(a, b); }, min_partial,
     "std::fmin({0}, {1})"},
    {"max", 2, true, 1, [](double a, double b, double) { return std::fmax(a, b); }, max_partial,
     "std::fmax({0}, {1})"},
    {"lt", 2, false, 1, [](double a, double b, double) { return a < b ? 1.0 : 0.0; }, zero,
     "({0} < {1} ? 1.0 : 0.0)"},
    {"le", 2, false, 1, [](double a, double b, double) { return a <= b ? 1.0 : 0.0; }, zero,
     "({0} <= {1} ? 1.0 : 0.0)"},
    {"eq", 2, true, 1, [](double a, double b, double) { return a == b ? 1.0 : 0.0; }, zero,
     "({0} == {1} ? 1.0 : 0.0)"},
    {"select", 3, false, 1, [](double c, double a, double b) { return c != 0.0 ? a : b; }, select_partial,
     "({0} != 0.0 ? {1} : {2})"},
}};

}  // namespace

const OpInfo& op_info(Op op) { return table.at(static_cast<std::size_t>(op)); }

}  // namespace ocpgen::expr
