#include "expr/op_table.hpp"

#include <algorithm>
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
     "({0} < {1} ? {3} : {4})"},
    {"le", 2, false, 1, [](double a, double b, double) { return a <= b ? 1.0 : 0.0; }, zero,
     "({0} <= {1} ? {3} : {4})"},
    {"eq", 2, true, 1, [](double a, double b, double) { return a == b ? 1.0 : 0.0; }, zero,
     "({0} == {1} ? {3} : {4})"},
    {"select", 3, false, 1, [](double c, double a, double b) { return c != 0.0 ? a : b; }, select_partial,
     "({0} != {4} ? {1} : {2})"},
}};

constexpr BuiltinInfo entrywise(const char* name, int arguments, Expr (*entry)(const Expr*), bool refuses_zero = false) {
  return {.name = name, .arguments = arguments, .kind = BuiltinKind::entrywise, .entry = entry,
          .refuses_constant_zero = refuses_zero};
}
constexpr BuiltinInfo on_matrices(const char* name, int arguments, Matrix (*matrix)(const Matrix*),
                                  int vector_rows = BuiltinInfo::any_shape, bool same_shape = false) {
  return {.name = name, .arguments = arguments, .kind = BuiltinKind::matrix, .matrix = matrix,
          .vector_rows = vector_rows, .same_shape = same_shape};
}
constexpr BuiltinInfo from_sizes(const char* name, int arguments, Matrix (*sized)(int, int)) {
  return {.name = name, .arguments = arguments, .kind = BuiltinKind::sizes, .sized = sized};
}

Matrix scalar(const Expr& e) { return Matrix(1, 1, e); }

Matrix diagonal(const Matrix* a) {
  Matrix d(a[0].rows(), a[0].rows());
  for (int i = 0; i < a[0].rows(); ++i) d(i, i) = a[0][i];
  return d;
}

const BuiltinInfo builtins[] = {
    entrywise("sqrt", 1, [](const Expr* a) { return sqrt(a[0]); }),
    entrywise("exp", 1, [](const Expr* a) { return exp(a[0]); }),
    entrywise("log", 1, [](const Expr* a) { return log(a[0]); }, true),
    entrywise("sin", 1, [](const Expr* a) { return sin(a[0]); }),
    entrywise("cos", 1, [](const Expr* a) { return cos(a[0]); }),
    entrywise("tan", 1, [](const Expr* a) { return tan(a[0]); }),
    entrywise("atan", 1, [](const Expr* a) { return atan(a[0]); }),
    entrywise("tanh", 1, [](const Expr* a) { return tanh(a[0]); }),
    entrywise("abs", 1, [](const Expr* a) { return abs(a[0]); }),
    entrywise("square", 1, [](const Expr* a) { return square(a[0]); }),
    entrywise("atan2", 2, [](const Expr* a) { return atan2(a[0], a[1]); }),
    entrywise("min", 2, [](const Expr* a) { return min(a[0], a[1]); }),
    entrywise("max", 2, [](const Expr* a) { return max(a[0], a[1]); }),
    entrywise("sat", 3, [](const Expr* a) { return sat(a[0], a[1], a[2]); }),
    entrywise("smooth_sat", 3, [](const Expr* a) { return smooth_sat(a[0], a[1], a[2]); }),
    entrywise("select", 3, [](const Expr* a) { return select(a[0], a[1], a[2]); }),
    on_matrices("dot", 2, [](const Matrix* a) { return scalar(dot(a[0], a[1])); }, BuiltinInfo::any_shape, true),
    on_matrices("cross", 2, [](const Matrix* a) { return cross(a[0], a[1]); }, 3, true),
    on_matrices("norm", 1, [](const Matrix* a) { return scalar(norm(a[0])); }),
    on_matrices("squared_norm", 1, [](const Matrix* a) { return scalar(squared_norm(a[0])); }),
    on_matrices("normalize", 1, [](const Matrix* a) { return a[0] / norm(a[0]); }),
    on_matrices("transpose", 1, [](const Matrix* a) { return a[0].transpose(); }),
    on_matrices("skew", 1, [](const Matrix* a) { return skew(a[0]); }, 3),
    on_matrices("sum", 1, [](const Matrix* a) { return scalar(sum(a[0])); }),
    on_matrices("diag", 1, diagonal, BuiltinInfo::any_length),
    from_sizes("eye", 1, [](int n, int) { return Matrix::identity(n); }),
    from_sizes("zeros", 2, [](int rows, int cols) { return Matrix(rows, cols, 0.0); }),
    from_sizes("ones", 2, [](int rows, int cols) { return Matrix(rows, cols, 1.0); }),
};

}  // namespace

const OpInfo& op_info(Op op) { return table.at(static_cast<std::size_t>(op)); }

const BuiltinInfo* builtin_info(std::string_view name) {
  const auto found = std::find_if(std::begin(builtins), std::end(builtins), [&](const BuiltinInfo& b) { return name == b.name; });
  return found == std::end(builtins) ? nullptr : &*found;
}

const std::vector<std::string>& builtin_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const BuiltinInfo& b : builtins) out.emplace_back(b.name);
    return out;
  }();
  return names;
}

}  // namespace ocpgen::expr
