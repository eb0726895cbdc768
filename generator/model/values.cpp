#include "model/values.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <map>

namespace ocpgen::model {

using expr::Expr;
using expr::Matrix;

bool Value::is_constant() const {
  for (const Expr& e : m.entries())
    if (!e.is_constant()) return false;
  return true;
}

std::string Value::shape() const { return fmt::format("{}x{}", m.rows(), m.cols()); }

namespace {

bool same_shape(const Value& a, const Value& b) { return a.m.rows() == b.m.rows() && a.m.cols() == b.m.cols(); }

bool has_constant_zero(const Value& v) {
  for (const Expr& e : v.m.entries())
    if (e.is_constant(0.0)) return true;
  return false;
}

// a and b of one shape, or one of them a scalar spread over the other's shape.
bool broadcast(const Value& a, const Value& b, Matrix& wide_a, Matrix& wide_b) {
  if (same_shape(a, b)) {
    wide_a = a.m;
    wide_b = b.m;
    return true;
  }
  if (a.is_scalar()) {
    wide_a = Matrix(b.m.rows(), b.m.cols(), a.m[0]);
    wide_b = b.m;
    return true;
  }
  if (b.is_scalar()) {
    wide_a = a.m;
    wide_b = Matrix(a.m.rows(), a.m.cols(), b.m[0]);
    return true;
  }
  return false;
}

Matrix zip(const Matrix& a, const Matrix& b, const std::function<Expr(const Expr&, const Expr&)>& f) {
  Matrix out(a.rows(), a.cols());
  for (int k = 0; k < a.size(); ++k) out[k] = f(a[k], b[k]);
  return out;
}

Expr power(const Expr& x, const Expr& y) {
  if (y.is_constant()) {
    double n = y.constant_value();
    if (n == std::floor(n) && std::abs(n) <= 64) return expr::pow(x, static_cast<int>(n));
  }
  return expr::pow(x, y);
}

}  // namespace

Value Operations::checked(Value v, const SourceLocation& where) {
  if (!v.ok) return v;
  for (const Expr& e : v.m.entries()) {
    if (e.is_constant() && !std::isfinite(e.constant_value())) {
      diagnostics_.error(where, fmt::format("expression evaluates to a non-finite constant ({})", e.constant_value()));
      return Value::poison();
    }
  }
  return v;
}

Value Operations::binary(const std::string& op, const Value& a, const Value& b, const SourceLocation& where) {
  if (!a.ok || !b.ok) return Value::poison();
  auto mismatch = [&](const std::string& detail) {
    diagnostics_.error(where, fmt::format("dimension mismatch in '{}': {} and {}{}", op, a.shape(), b.shape(), detail));
    return Value::poison();
  };
  if (op == "+" || op == "-") {
    if (!same_shape(a, b)) return mismatch("");
    return checked({op == "+" ? a.m + b.m : a.m - b.m, true}, where);
  }
  if (op == "*") {
    if (a.is_scalar()) return checked({a.m[0] * b.m, true}, where);
    if (b.is_scalar()) return checked({a.m * b.m[0], true}, where);
    if (a.m.cols() != b.m.rows())
      return mismatch(fmt::format(" (inner dimensions {} and {}; use .* for an entrywise product)", a.m.cols(), b.m.rows()));
    return checked({a.m * b.m, true}, where);
  }
  if (op == "/" || op == "./") {
    if (op == "/" && !b.is_scalar()) return mismatch(" (the divisor must be a scalar; use ./ entrywise)");
    Matrix wa, wb;
    if (!broadcast(a, b, wa, wb)) return mismatch("");
    if (has_constant_zero(b)) {
      diagnostics_.error(where, "division by a constant zero");
      return Value::poison();
    }
    return checked({zip(wa, wb, [](const Expr& x, const Expr& y) { return x / y; }), true}, where);
  }
  if (op == ".*") {
    Matrix wa, wb;
    if (!broadcast(a, b, wa, wb)) return mismatch("");
    return checked({zip(wa, wb, [](const Expr& x, const Expr& y) { return x * y; }), true}, where);
  }
  if (op == "^") {
    if (!b.is_scalar()) return mismatch(" (the exponent must be a scalar)");
    if (b.m[0].is_constant() && b.m[0].constant_value() < 0 && has_constant_zero(a)) {
      diagnostics_.error(where, "division by a constant zero (zero to a negative power)");
      return Value::poison();
    }
    Expr y = b.m[0];
    return checked({a.m.map([&](const Expr& x) { return power(x, y); }), true}, where);
  }
  diagnostics_.error(where, fmt::format("unknown operator '{}'", op));
  return Value::poison();
}

Value Operations::negate(const Value& a) {
  if (!a.ok) return a;
  return {-a.m, true};
}

Value Operations::compare(const std::string& op, const Value& a, const Value& b, const SourceLocation& where) {
  if (!a.ok || !b.ok) return Value::poison();
  Matrix wa, wb;
  if (!broadcast(a, b, wa, wb)) {
    diagnostics_.error(where, fmt::format("dimension mismatch in '{}': {} and {}", op, a.shape(), b.shape()));
    return Value::poison();
  }
  std::function<Expr(const Expr&, const Expr&)> f;
  if (op == "<") f = [](const Expr& x, const Expr& y) { return expr::lt(x, y); };
  else if (op == "<=") f = [](const Expr& x, const Expr& y) { return expr::le(x, y); };
  else if (op == ">") f = [](const Expr& x, const Expr& y) { return expr::gt(x, y); };
  else if (op == ">=") f = [](const Expr& x, const Expr& y) { return expr::ge(x, y); };
  else f = [](const Expr& x, const Expr& y) { return expr::eq(x, y); };
  return {zip(wa, wb, f), true};
}

Value Operations::columns(const std::vector<Argument>& items) {
  for (const Argument& item : items)
    if (!item.value.ok) return Value::poison();
  if (items.front().value.is_scalar()) {
    std::vector<Expr> entries;
    for (const Argument& item : items) {
      if (!item.value.is_scalar()) {
        diagnostics_.error(item.where, fmt::format("dimension mismatch in '[ , ]': entry {} is {} in a vector of scalars "
                                                   "(use [a; b] to stack vectors)", &item - items.data(), item.value.shape()));
        return Value::poison();
      }
      entries.push_back(item.value.m[0]);
    }
    return {Matrix::column(entries), true};
  }
  std::vector<Matrix> cols;
  const Value& first = items.front().value;
  for (const Argument& item : items) {
    if (!item.value.m.is_vector() || item.value.m.rows() != first.m.rows()) {
      diagnostics_.error(item.where, fmt::format("dimension mismatch in '[ , ]': column {} is {}, expected {}x1",
                                                 &item - items.data(), item.value.shape(), first.m.rows()));
      return Value::poison();
    }
    cols.push_back(item.value.m);
  }
  return {Matrix::from_columns(cols), true};
}

Value Operations::stack(const std::vector<Argument>& items) {
  std::vector<Matrix> blocks;
  for (const Argument& item : items) {
    if (!item.value.ok) return Value::poison();
    if (item.value.m.cols() != items.front().value.m.cols()) {
      diagnostics_.error(item.where, fmt::format("dimension mismatch in '[ ; ]': block {} is {}, the first is {}",
                                                 &item - items.data(), item.value.shape(), items.front().value.shape()));
      return Value::poison();
    }
    blocks.push_back(item.value.m);
  }
  return {expr::vertcat(blocks), true};
}

bool Operations::expect_count(const std::string& name, const std::vector<Argument>& args, std::size_t count,
                              const SourceLocation& where) {
  if (args.size() == count) return true;
  diagnostics_.error(where, fmt::format("'{}' takes {} argument{}, found {}", name, count, count == 1 ? "" : "s", args.size()));
  return false;
}

Value Operations::elementwise(const std::vector<Argument>& args, const SourceLocation& where, const std::string& name,
                              const std::function<Expr(const std::vector<Expr>&)>& f) {
  // The widest argument sets the shape; the others must have it or be scalars.
  const Value* widest = &args.front().value;
  for (const Argument& a : args)
    if (!a.value.is_scalar()) widest = &a.value;
  Matrix out(widest->m.rows(), widest->m.cols());
  for (const Argument& a : args) {
    if (!a.value.is_scalar() && !same_shape(a.value, *widest)) {
      diagnostics_.error(a.where, fmt::format("dimension mismatch in '{}': {} and {}", name, a.value.shape(), widest->shape()));
      return Value::poison();
    }
  }
  std::vector<Expr> operands(args.size());
  for (int k = 0; k < out.size(); ++k) {
    for (std::size_t i = 0; i < args.size(); ++i)
      operands[i] = args[i].value.is_scalar() ? args[i].value.m[0] : args[i].value.m[k];
    out[k] = f(operands);
  }
  return checked({out, true}, where);
}

const std::vector<std::string>& Operations::function_names() {
  static const std::vector<std::string> names = {
      "sqrt", "exp", "log", "sin", "cos", "tan", "atan", "tanh", "abs", "square", "atan2", "min", "max",
      "sat", "smooth_sat", "select", "dot", "cross", "norm", "squared_norm", "normalize", "transpose",
      "skew", "sum", "diag", "eye", "zeros", "ones"};
  return names;
}

Value Operations::call(const std::string& name, const std::vector<Argument>& args, const SourceLocation& where) {
  for (const Argument& a : args)
    if (!a.value.ok) return Value::poison();
  using Unary = Expr (*)(const Expr&);
  static const std::map<std::string, Unary> unary = {
      {"sqrt", expr::sqrt}, {"exp", expr::exp}, {"log", expr::log}, {"sin", expr::sin}, {"cos", expr::cos},
      {"tan", expr::tan}, {"atan", expr::atan}, {"tanh", expr::tanh}, {"abs", expr::abs}, {"square", expr::square}};
  using Binary = Expr (*)(const Expr&, const Expr&);
  static const std::map<std::string, Binary> binary = {{"atan2", expr::atan2}, {"min", expr::min}, {"max", expr::max}};
  using Ternary = Expr (*)(const Expr&, const Expr&, const Expr&);
  static const std::map<std::string, Ternary> ternary = {
      {"sat", expr::sat}, {"smooth_sat", expr::smooth_sat}, {"select", expr::select}};

  if (auto f = unary.find(name); f != unary.end()) {
    if (!expect_count(name, args, 1, where)) return Value::poison();
    if (name == "log" && has_constant_zero(args[0].value)) {
      diagnostics_.error(where, "log of a constant zero");
      return Value::poison();
    }
    return elementwise(args, where, name, [&](const std::vector<Expr>& x) { return f->second(x[0]); });
  }
  if (auto f = binary.find(name); f != binary.end()) {
    if (!expect_count(name, args, 2, where)) return Value::poison();
    return elementwise(args, where, name, [&](const std::vector<Expr>& x) { return f->second(x[0], x[1]); });
  }
  if (auto f = ternary.find(name); f != ternary.end()) {
    if (!expect_count(name, args, 3, where)) return Value::poison();
    return elementwise(args, where, name, [&](const std::vector<Expr>& x) { return f->second(x[0], x[1], x[2]); });
  }
  auto need_vector = [&](const Argument& a, int rows) {
    if (a.value.m.is_vector() && (rows < 0 || a.value.m.rows() == rows)) return true;
    diagnostics_.error(a.where, fmt::format("dimension mismatch in '{}': expected a {} vector, found {}", name,
                                            rows < 0 ? std::string("column") : fmt::format("{}x1", rows), a.value.shape()));
    return false;
  };
  if (name == "dot" || name == "cross") {
    if (!expect_count(name, args, 2, where)) return Value::poison();
    if (name == "cross" && !(need_vector(args[0], 3) && need_vector(args[1], 3))) return Value::poison();
    if (!same_shape(args[0].value, args[1].value)) {
      diagnostics_.error(where, fmt::format("dimension mismatch in '{}': {} and {}", name, args[0].value.shape(),
                                            args[1].value.shape()));
      return Value::poison();
    }
    if (name == "cross") return {expr::cross(args[0].value.m, args[1].value.m), true};
    return Value::scalar(expr::dot(args[0].value.m, args[1].value.m));
  }
  if (name == "norm" || name == "squared_norm" || name == "sum" || name == "transpose" || name == "normalize" ||
      name == "skew" || name == "diag") {
    if (!expect_count(name, args, 1, where)) return Value::poison();
    const Matrix& a = args[0].value.m;
    if (name == "norm") return Value::scalar(expr::norm(a));
    if (name == "squared_norm") return Value::scalar(expr::squared_norm(a));
    if (name == "sum") return Value::scalar(expr::sum(a));
    if (name == "transpose") return {a.transpose(), true};
    if (name == "normalize") return {a / expr::norm(a), true};
    if (name == "skew") return need_vector(args[0], 3) ? Value{expr::skew(a), true} : Value::poison();
    if (!need_vector(args[0], -1)) return Value::poison();
    Matrix d(a.rows(), a.rows());
    for (int i = 0; i < a.rows(); ++i) d(i, i) = a[i];
    return {d, true};
  }
  if (name == "eye" || name == "zeros" || name == "ones") {
    std::vector<int> sizes;
    for (const Argument& a : args) {
      double v = a.value.is_scalar() && a.value.is_constant() ? a.value.m[0].constant_value() : -1;
      if (v < 1 || v > 10000 || v != std::floor(v)) {
        diagnostics_.error(a.where, fmt::format("'{}' needs constant positive integer sizes", name));
        return Value::poison();
      }
      sizes.push_back(static_cast<int>(v));
    }
    if (args.empty() || args.size() > (name == "eye" ? 1u : 2u)) {
      diagnostics_.error(where, fmt::format("'{}' takes {} size{}", name, name == "eye" ? "one" : "one or two",
                                            name == "eye" ? "" : "s"));
      return Value::poison();
    }
    if (name == "eye") return {Matrix::identity(sizes[0]), true};
    return {Matrix(sizes[0], sizes.size() > 1 ? sizes[1] : 1, name == "ones" ? 1.0 : 0.0), true};
  }
  std::string hint = closest_name(name, function_names());
  diagnostics_.error(where, fmt::format("unknown function '{}'{}", name,
                                        hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
  return Value::poison();
}

}  // namespace ocpgen::model
