// Expressions: names, indexing, operators and calls, evaluated into graph values.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "model/lowering.hpp"
#include "model/parser.hpp"

namespace ocpgen::model {

using expr::Expr;
using expr::Matrix;

namespace {

const char* kind_name(Statement::Kind kind) {
  switch (kind) {
    case Statement::Kind::constant: return "constant";
    case Statement::Kind::parameter: return "parameter";
    case Statement::Kind::state: return "state";
    case Statement::Kind::control: return "control";
    default: return "definition";
  }
}

}  // namespace

std::string row_name(const std::string& base, const Matrix& shape, int k) {
  if (shape.size() == 1) return base;
  if (shape.is_vector()) return fmt::format("{}[{}]", base, k);
  return fmt::format("{}[{},{}]", base, k % shape.rows(), k / shape.rows());
}

Value Lowering::eval(const Node& n, int order) {
  switch (n.kind) {
    case Node::Kind::number:
      return Value::scalar(problem_.graph->constant(n.value));
    case Node::Kind::name:
      return resolve(n, order);
    case Node::Kind::colon:
      diagnostics_.error(n.where, "':' is only allowed as an index");
      return Value::poison();
    case Node::Kind::unary:
      return ops_.negate(eval(n.args[0], order));
    case Node::Kind::binary:
      return ops_.binary(n.text, eval(n.args[0], order), eval(n.args[1], order), n.where);
    case Node::Kind::index:
      return index(n, order);
    case Node::Kind::call:
    case Node::Kind::columns:
    case Node::Kind::stack: {
      std::vector<Argument> args;
      for (const Node& a : n.args) args.push_back({eval(a, order), a.where});
      if (n.kind == Node::Kind::call) return ops_.call(n.text, args, n.where);
      return n.kind == Node::Kind::columns ? ops_.columns(args) : ops_.stack(args);
    }
    case Node::Kind::relation:
      if (n.args.size() != 2) {
        diagnostics_.error(n.where, "a chained comparison is only allowed in a constraint or bound");
        return Value::poison();
      }
      return ops_.compare(n.ops[0], eval(n.args[0], order), eval(n.args[1], order), n.where);
  }
  return Value::poison();
}

std::vector<std::string> Lowering::visible_names() const {
  std::vector<std::string> names = {"pi", "dt"};
  for (const auto& [name, d] : globals_) names.push_back(name);
  for (const auto& scope : locals_)
    for (const auto& [name, v] : scope) names.push_back(name);
  return names;
}

Value Lowering::resolve(const Node& n, int order) {
  for (auto scope = locals_.rbegin(); scope != locals_.rend(); ++scope) {
    auto found = scope->find(n.text);
    if (found != scope->end()) return found->second;
  }
  auto found = globals_.find(n.text);
  if (found != globals_.end()) {
    Declaration& d = found->second;
    bool ordered = d.statement->kind != Statement::Kind::let;
    if (ordered && d.order >= order) {
      diagnostics_.error(n.where, fmt::format("{} '{}' is used before its definition", kind_name(d.statement->kind), n.text));
      diagnostics_.note(d.statement->name_where, fmt::format("'{}' is defined here", n.text));
      return Value::poison();
    }
    return force(d, n.where);
  }
  if (n.text == "pi") return Value::scalar(problem_.graph->constant(std::numbers::pi));
  if (n.text == "dt") {
    if (dt_) return Value::scalar(problem_.graph->constant(*dt_));
    diagnostics_.error(n.where, "'dt' needs a valid discretization block (horizon and intervals)");
    return Value::poison();
  }
  if (program_.unparsed_names.count(n.text)) return Value::poison();  // its statement's syntax error is reported
  std::string hint = closest_name(n.text, visible_names());
  if (hint.empty()) {
    std::vector<std::string> functions = Operations::function_names();
    if (std::find(functions.begin(), functions.end(), n.text) != functions.end()) hint = n.text + "(...)";
  }
  diagnostics_.error(n.where, fmt::format("unknown symbol '{}'{}", n.text,
                                          hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
  return Value::poison();
}

Value Lowering::force(Declaration& d, const SourceLocation& use) {
  if (d.state == Declaration::State::done) return d.value;
  const Statement& s = *d.statement;
  if (d.state == Declaration::State::active) {
    std::string cycle;
    auto start = std::find(let_stack_.begin(), let_stack_.end(), s.name);
    for (auto it = start; it != let_stack_.end(); ++it) cycle += *it + " -> ";
    diagnostics_.error(use, fmt::format("cycle among let definitions: {}{}", cycle, s.name));
    return Value::poison();
  }
  // Only constants and lets are resolved on demand; variables are made in declaration order by
  // create_variables(), so a pending one is used in a size before its turn.
  if (s.kind != Statement::Kind::constant && s.kind != Statement::Kind::let) {
    diagnostics_.error(use, fmt::format("'{}' is used in a size before it exists", s.name));
    return Value::poison();
  }
  if (let_stack_.size() >= static_cast<std::size_t>(max_nesting)) {
    diagnostics_.error(use, fmt::format("definitions nested deeper than {} levels", max_nesting));
    return Value::poison();
  }
  d.state = Declaration::State::active;
  let_stack_.push_back(s.name);
  Value v = eval(*s.value, d.order);
  let_stack_.pop_back();
  if (v.ok && s.kind == Statement::Kind::constant && !v.is_constant()) {
    diagnostics_.error(s.value->where, fmt::format("the value of constant '{}' is not constant (use 'let' for an "
                                                   "expression of states, controls or parameters)", s.name));
    v = Value::poison();
  }
  if (v.ok && s.kind == Statement::Kind::let) {
    for (int k = 0; k < v.m.size(); ++k)
      if (!v.m[k].is_literal() && !v.m[k].is_constant() && !v.m[k].is_variable())
        problem_.graph->set_name(v.m[k], row_name(s.name, v.m, k));
  }
  d.value = v;
  d.state = Declaration::State::done;
  return v;
}

Value Lowering::index(const Node& n, int order) {
  Value base = eval(n.args[0], order);
  if (!base.ok) return base;
  const std::size_t count = n.args.size() - 1;
  const Matrix& m = base.m;
  if (count > 2 || (count == 1 && !m.is_vector() && m.rows() != 1)) {
    diagnostics_.error(n.where, fmt::format("dimension mismatch in indexing: {} index{} into a {} value", count,
                                            count == 1 ? "" : "es", base.shape()));
    return Value::poison();
  }
  // One index into a vector (or a row) picks an entry; two pick (row, column), ':' meaning all.
  const int dims[2] = {count == 1 ? m.size() : m.rows(), m.cols()};
  std::vector<int> picks[2];
  for (std::size_t i = 0; i < count; ++i) {
    const Node& a = n.args[i + 1];
    if (a.kind == Node::Kind::colon) {
      for (int k = 0; k < dims[i]; ++k) picks[i].push_back(k);
      continue;
    }
    auto k = constant_integer(a, order, "an index", 0, dims[i] - 1);
    if (!k) return Value::poison();
    picks[i].push_back(*k);
  }
  if (count == 1) {
    std::vector<Expr> entries;
    for (int k : picks[0]) entries.push_back(m[k]);
    if (entries.size() == 1) return Value::scalar(entries[0]);
    return {Matrix::column(entries), true};
  }
  Matrix out(static_cast<int>(picks[0].size()), static_cast<int>(picks[1].size()));
  for (std::size_t i = 0; i < picks[0].size(); ++i)
    for (std::size_t j = 0; j < picks[1].size(); ++j)
      out(static_cast<int>(i), static_cast<int>(j)) = m(picks[0][i], picks[1][j]);
  return {out, true};
}

std::optional<int> Lowering::constant_integer(const Node& n, int order, const char* what, int min, int max) {
  Value v = eval(n, order);
  if (!v.ok) return std::nullopt;
  if (!v.is_scalar() || !v.is_constant()) {
    diagnostics_.error(n.where, fmt::format("{} must be a constant integer, found a {} {}", what, v.shape(),
                                            v.is_constant() ? "constant" : "expression"));
    return std::nullopt;
  }
  double x = v.m[0].constant_value();
  if (x != std::floor(x) || x < min || x > max) {
    diagnostics_.error(n.where, fmt::format("{} must be an integer in {}..{}, found {}", what, min, max, x));
    return std::nullopt;
  }
  return static_cast<int>(x);
}

bool Lowering::parameters_only(const Value& v, const SourceLocation& where, const std::string& what) {
  if (!v.ok) return false;
  ocp::Dependence d = dependence_->of(v.m.entries());
  if (!d.x && !d.u) return true;
  diagnostics_.error(where, fmt::format("{} must depend on parameters only, but depends on {}", what,
                                        d.x && d.u ? "states and controls" : d.x ? "states" : "controls"));
  return false;
}

}  // namespace ocpgen::model
