#include "model/values.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>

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

const std::vector<std::string>& Operations::function_names() { return expr::builtin_names(); }

Value Operations::call(const std::string& name, const std::vector<Argument>& args, const SourceLocation& where) {
  for (const Argument& a : args)
    if (!a.value.ok) return Value::poison();
  const expr::BuiltinInfo* f = expr::builtin_info(name);
  if (f == nullptr) {
    std::string hint = closest_name(name, function_names());
    diagnostics_.error(where, fmt::format("unknown function '{}'{}", name,
                                          hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
    return Value::poison();
  }
  switch (f->kind) {
    case expr::BuiltinKind::entrywise: return call_entrywise(*f, args, where);
    case expr::BuiltinKind::matrix: return call_on_matrices(*f, args, where);
    case expr::BuiltinKind::sizes: return call_with_sizes(*f, args, where);
  }
  return Value::poison();
}

Value Operations::call_entrywise(const expr::BuiltinInfo& f, const std::vector<Argument>& args, const SourceLocation& where) {
  if (!expect_count(f.name, args, static_cast<std::size_t>(f.arguments), where)) return Value::poison();
  if (f.refuses_constant_zero && has_constant_zero(args[0].value)) {
    diagnostics_.error(where, fmt::format("{} of a constant zero", f.name));
    return Value::poison();
  }
  return elementwise(args, where, f.name, [&](const std::vector<Expr>& x) { return f.entry(x.data()); });
}

Value Operations::call_on_matrices(const expr::BuiltinInfo& f, const std::vector<Argument>& args, const SourceLocation& where) {
  if (!expect_count(f.name, args, static_cast<std::size_t>(f.arguments), where)) return Value::poison();
  std::vector<Matrix> operands;
  for (const Argument& a : args) {
    const Matrix& m = a.value.m;
    const bool vector_ok = f.vector_rows == expr::BuiltinInfo::any_shape ||
                           (m.is_vector() && (f.vector_rows == expr::BuiltinInfo::any_length || m.rows() == f.vector_rows));
    if (!vector_ok) {
      const std::string expected = f.vector_rows == expr::BuiltinInfo::any_length ? std::string("column")
                                                                                  : fmt::format("{}x1", f.vector_rows);
      diagnostics_.error(a.where, fmt::format("dimension mismatch in '{}': expected a {} vector, found {}", f.name,
                                              expected, a.value.shape()));
      return Value::poison();
    }
    operands.push_back(m);
  }
  if (f.same_shape && !same_shape(args[0].value, args[1].value)) {
    diagnostics_.error(where, fmt::format("dimension mismatch in '{}': {} and {}", f.name, args[0].value.shape(),
                                          args[1].value.shape()));
    return Value::poison();
  }
  return {f.matrix(operands.data()), true};
}

Value Operations::call_with_sizes(const expr::BuiltinInfo& f, const std::vector<Argument>& args, const SourceLocation& where) {
  std::vector<int> sizes;
  for (const Argument& a : args) {
    double v = a.value.is_scalar() && a.value.is_constant() ? a.value.m[0].constant_value() : -1;
    if (v < 1 || v > 10000 || v != std::floor(v)) {
      diagnostics_.error(a.where, fmt::format("'{}' needs constant positive integer sizes", f.name));
      return Value::poison();
    }
    sizes.push_back(static_cast<int>(v));
  }
  if (args.empty() || args.size() > static_cast<std::size_t>(f.arguments)) {
    diagnostics_.error(where, fmt::format("'{}' takes {} size{}", f.name, f.arguments == 1 ? "one" : "one or two",
                                          f.arguments == 1 ? "" : "s"));
    return Value::poison();
  }
  return {f.sized(sizes[0], sizes.size() > 1 ? sizes[1] : 1), true};
}

}  // namespace ocpgen::model
