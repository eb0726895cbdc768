// Statements: declarations, discretization, ODE, costs, constraints, bounds and loops.
#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "model/lowering.hpp"
#include "model/parser.hpp"

namespace ocpgen::model {

using expr::Expr;
using expr::Matrix;

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr int max_size = 100000;

bool declares_name(Statement::Kind k) {
  return k == Statement::Kind::constant || k == Statement::Kind::parameter || k == Statement::Kind::state ||
         k == Statement::Kind::control || k == Statement::Kind::let;
}

ocp::Problem make_problem(std::string name) {
  ocp::Problem problem;
  problem.name = std::move(name);
  problem.graph = std::make_shared<expr::Graph>();
  return problem;
}

}  // namespace

Lowering::Lowering(const Program& program, Diagnostics& diagnostics, std::string name, SourceLocation model_start)
    : program_(program), diagnostics_(diagnostics), model_start_(std::move(model_start)),
      problem_(make_problem(std::move(name))), ops_(diagnostics) {}

std::optional<ocp::Problem> Lowering::run() {
  const std::vector<Statement>& statements = program_.statements;
  for (std::size_t i = 0; i < statements.size(); ++i) declare(statements[i], static_cast<int>(i));
  create_variables();
  dependence_.emplace(problem_.x, problem_.u, problem_.p);
  const Statement* discretization = nullptr;
  for (std::size_t i = 0; i < statements.size(); ++i) {
    if (statements[i].kind != Statement::Kind::discretization) continue;
    if (discretization != nullptr) {
      diagnostics_.error(statements[i].where, "duplicate discretization block");
      diagnostics_.note(discretization->where, "the first discretization block is here");
      continue;
    }
    discretization = &statements[i];
    discretize(statements[i], static_cast<int>(i));
  }
  if (discretization == nullptr) dt_ = problem_.discretization.dt();
  for (std::size_t i = 0; i < statements.size() && !diagnostics_.too_many(); ++i)
    lower(statements[i], static_cast<int>(i), "");
  finish();
  if (diagnostics_.has_errors()) return std::nullopt;
  return std::move(problem_);
}

void Lowering::declare(const Statement& s, int order) {
  if (!declares_name(s.kind)) return;
  if (s.name == "pi" || s.name == "dt") {
    diagnostics_.error(s.name_where, fmt::format("'{}' is built in and cannot be redefined", s.name));
    return;
  }
  Declaration declaration;
  declaration.statement = &s;
  declaration.order = order;
  auto [it, inserted] = globals_.try_emplace(s.name, declaration);
  if (inserted) return;
  diagnostics_.error(s.name_where, fmt::format("duplicate definition of '{}'", s.name));
  diagnostics_.note(it->second.statement->name_where, fmt::format("'{}' is first defined here", s.name));
}

void Lowering::create_variables() {
  for (std::size_t i = 0; i < program_.statements.size(); ++i) {
    const Statement& s = program_.statements[i];
    if (s.kind != Statement::Kind::state && s.kind != Statement::Kind::control && s.kind != Statement::Kind::parameter)
      continue;
    Declaration& d = globals_.at(s.name);
    if (d.statement != &s) continue;  // a duplicate, already reported
    int order = static_cast<int>(i);
    int rows = 1, cols = 1;
    bool sized = true;
    if (!s.dims.empty()) {
      auto r = constant_integer(s.dims[0], order, "a size", 1, max_size);
      auto c = s.dims.size() > 1 ? constant_integer(s.dims[1], order, "a size", 1, max_size) : std::optional<int>(1);
      sized = r && c;
      rows = r.value_or(1);
      cols = c.value_or(1);
    }
    d.state = Declaration::State::done;
    if (!sized) {
      d.value = Value::poison();
      continue;
    }
    Matrix vars = Matrix::variables(*problem_.graph, s.name, rows, cols);
    d.value = {vars, true};
    ocp::Symbol symbol{s.name, rows, cols, 0, s.comment, s.name_where};
    std::vector<Expr>* flat = &problem_.p;
    if (s.kind == Statement::Kind::state) {
      flat = &problem_.x;
      d.symbol = static_cast<int>(problem_.states.size());
      symbol.offset = static_cast<int>(flat->size());
      problem_.states.push_back(symbol);
      ode_.emplace_back();
      der_of_.push_back(nullptr);
    } else if (s.kind == Statement::Kind::control) {
      flat = &problem_.u;
      d.symbol = static_cast<int>(problem_.controls.size());
      symbol.offset = static_cast<int>(flat->size());
      problem_.controls.push_back(symbol);
    } else {
      d.symbol = static_cast<int>(problem_.parameters.size());
      symbol.offset = static_cast<int>(flat->size());
      ocp::Parameter parameter;
      static_cast<ocp::Symbol&>(parameter) = symbol;
      problem_.parameters.push_back(parameter);
    }
    flat->insert(flat->end(), vars.entries().begin(), vars.entries().end());
  }
}

void Lowering::discretize(const Statement& s, int order) {
  ocp::Discretization& disc = problem_.discretization;
  bool stages_given = false;
  bool valid = true;
  static const std::vector<std::string> keys = {"horizon", "intervals", "integrator", "stages", "steps",
                                                "newton_iterations"};
  for (std::size_t i = 0; i < s.settings.size(); ++i) {
    const auto& [key, value] = s.settings[i];
    const SourceLocation& where = s.setting_where[i];
    if (key == "horizon") {
      Value v = eval(value, order);
      if (v.ok && v.is_scalar() && v.is_constant() && v.m[0].constant_value() > 0) {
        disc.horizon = v.m[0].constant_value();
      } else {
        if (v.ok) diagnostics_.error(value.where, "the horizon must be a positive constant (seconds)");
        valid = false;
      }
    } else if (key == "integrator") {
      std::string name = value.kind == Node::Kind::name ? value.text : "";
      if (name == "rk4") disc.integrator = ocp::Integrator::explicit_rk4;
      else if (name == "radau") disc.integrator = ocp::Integrator::radau_iia;
      else if (name == "gauss") disc.integrator = ocp::Integrator::gauss_legendre;
      else diagnostics_.error(value.where, "unknown integrator: expected rk4, radau or gauss");
    } else if (key == "intervals" || key == "stages" || key == "steps" || key == "newton_iterations") {
      int& slot = key == "intervals" ? disc.N : key == "stages" ? disc.stages : key == "steps" ? disc.steps
                                                                                              : disc.newton_iterations;
      auto n = constant_integer(value, order, fmt::format("'{}'", key).c_str(), 1, key == "stages" ? 9 : 100000);
      if (n) slot = *n;
      valid = valid && (n || key != "intervals");
      stages_given = stages_given || key == "stages";
    } else {
      std::string hint = closest_name(key, keys);
      diagnostics_.error(where, fmt::format("unknown discretization setting '{}'{}", key,
                                            hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
    }
  }
  if (disc.integrator == ocp::Integrator::explicit_rk4) {
    if (stages_given && disc.stages != 4) diagnostics_.error(s.where, "rk4 has 4 stages");
    disc.stages = 4;
  }
  if (valid) dt_ = disc.dt();
}

void Lowering::lower(const Statement& s, int order, const std::string& suffix) {
  const bool in_loop = !locals_.empty();
  switch (s.kind) {
    case Statement::Kind::constant:
    case Statement::Kind::let:
      if (in_loop && s.kind == Statement::Kind::let) {
        if (globals_.count(s.name) || locals_.back().count(s.name)) {
          diagnostics_.error(s.name_where, fmt::format("duplicate definition of '{}'", s.name));
          return;
        }
        locals_.back()[s.name] = eval(*s.value, order);
      } else if (!in_loop) {
        Declaration& d = globals_.at(s.name);
        if (d.statement == &s) force(d, s.name_where);
      } else {
        diagnostics_.error(s.where, "only let, cost, constraint, bound and for are allowed in a loop");
      }
      return;
    case Statement::Kind::parameter:
    case Statement::Kind::state:
    case Statement::Kind::control:
    case Statement::Kind::der:
    case Statement::Kind::discretization:
      if (in_loop) {
        diagnostics_.error(s.where, "only let, cost, constraint, bound and for are allowed in a loop");
        return;
      }
      if (s.kind == Statement::Kind::parameter) lower_parameter_default(s, order);
      if (s.kind == Statement::Kind::der) lower_der(s, order);
      return;
    case Statement::Kind::cost: return lower_cost(s, order, suffix);
    case Statement::Kind::constraint: return lower_constraint(s, order, suffix);
    case Statement::Kind::bound: return lower_bound(s, order);
    case Statement::Kind::loop: return lower_loop(s, order, suffix);
  }
}

void Lowering::lower_parameter_default(const Statement& s, int order) {
  Declaration& d = globals_.at(s.name);
  if (d.statement != &s || !d.value.ok) return;
  Value v = eval(*s.value, order);
  if (!v.ok) return;
  if (!v.is_constant()) {
    diagnostics_.error(s.value->where, fmt::format("the default of parameter '{}' must be a constant expression", s.name));
    return;
  }
  const Matrix& shape = d.value.m;
  if (!v.is_scalar() && (v.m.rows() != shape.rows() || v.m.cols() != shape.cols())) {
    diagnostics_.error(s.value->where, fmt::format("dimension mismatch in the default of parameter '{}': the parameter "
                                                   "is {}, the default is {}", s.name, d.value.shape(), v.shape()));
    return;
  }
  ocp::Parameter& p = problem_.parameters[static_cast<std::size_t>(d.symbol)];
  p.default_value.clear();
  for (int k = 0; k < shape.size(); ++k) p.default_value.push_back(v.m[v.is_scalar() ? 0 : k].constant_value());
}

void Lowering::lower_der(const Statement& s, int order) {
  auto found = globals_.find(s.name);
  if (found == globals_.end() || found->second.statement->kind != Statement::Kind::state) {
    if (found == globals_.end()) {
      std::string hint = closest_name(s.name, visible_names());
      diagnostics_.error(s.name_where, fmt::format("unknown state '{}'{}", s.name,
                                                   hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
    } else {
      diagnostics_.error(s.name_where, fmt::format("'der' needs a state, but '{}' is not one", s.name));
    }
    eval(*s.value, order);  // still report errors in the right-hand side
    return;
  }
  Declaration& d = found->second;
  Value rhs = eval(*s.value, order);
  if (d.symbol < 0) return;
  auto symbol = static_cast<std::size_t>(d.symbol);
  if (der_of_[symbol] != nullptr) {
    diagnostics_.error(s.name_where, fmt::format("second ODE for state '{}'", s.name));
    diagnostics_.note(der_of_[symbol]->name_where, "the first one is here");
    return;
  }
  der_of_[symbol] = &s;  // even if its right-hand side failed: "no ODE" would only repeat that error
  if (!rhs.ok) return;
  if (rhs.m.rows() != d.value.m.rows() || rhs.m.cols() != d.value.m.cols()) {
    diagnostics_.error(s.value->where, fmt::format("dimension mismatch in 'der {}': the state is {}, the right-hand "
                                                   "side is {}", s.name, d.value.shape(), rhs.shape()));
    return;
  }
  ode_[symbol] = rhs.m.entries();
}

void Lowering::lower_cost(const Statement& s, int order, const std::string& suffix) {
  Value r = eval(*s.value, order);
  Value w = eval(*s.weight, order);
  if (!r.ok || !w.ok) return;
  const std::string name = s.name + suffix;
  if (!w.is_scalar() && (w.m.rows() != r.m.rows() || w.m.cols() != r.m.cols())) {
    diagnostics_.error(s.weight->where, fmt::format("dimension mismatch in cost '{}': the residual is {}, the weight is {}",
                                                    name, r.shape(), w.shape()));
    return;
  }
  if (!parameters_only(w, s.weight->where, fmt::format("the weight of cost '{}'", name))) return;
  if (s.terminal && dependence_->of(r.m.entries()).u) {
    diagnostics_.error(s.value->where, fmt::format("terminal cost '{}' depends on controls", name));
    return;
  }
  ocp::LeastSquares& cost = s.terminal ? problem_.terminal_cost : problem_.stage_cost;
  for (int k = 0; k < r.m.size(); ++k) {
    cost.residual.push_back(problem_.graph->adopt(r.m[k]));
    cost.weight.push_back(problem_.graph->adopt(w.m[w.is_scalar() ? 0 : k]));
    cost.row_names.push_back(row_name(name, r.m, k));
  }
}

std::vector<Lowering::Row> Lowering::relation_rows(const Node& relation, int order, const std::string& what,
                                                   Matrix& shape) {
  if (relation.kind != Node::Kind::relation) {
    diagnostics_.error(relation.where, fmt::format("expected a relation (<=, >= or ==) in {}", what));
    return {};
  }
  const std::vector<std::string>& ops = relation.ops;
  for (const std::string& op : ops) {
    if (op == "<" || op == ">") {
      diagnostics_.error(relation.where, fmt::format("strict inequality '{}' in {}: use '{}='", op, what, op));
      return {};
    }
  }
  bool upward = std::all_of(ops.begin(), ops.end(), [](const std::string& o) { return o == "<="; });
  bool downward = std::all_of(ops.begin(), ops.end(), [](const std::string& o) { return o == ">="; });
  bool equal = ops.size() == 1 && ops[0] == "==";
  if (!upward && !downward && !equal) {
    diagnostics_.error(relation.where, fmt::format("{} mixes directions: write lo <= e <= hi", what));
    return {};
  }
  std::vector<Value> values;
  for (const Node& a : relation.args) values.push_back(eval(a, order));
  for (const Value& v : values)
    if (!v.ok) return {};
  if (downward) std::reverse(values.begin(), values.end());
  auto is_bound = [&](const Value& v) { return !dependence_->of(v.m.entries()).x && !dependence_->of(v.m.entries()).u; };
  const Value inf = Value::scalar(infinity), minus_inf = Value::scalar(-infinity);
  Value lower, h, upper;
  if (values.size() == 3) {
    lower = values[0], h = values[1], upper = values[2];
    if (!parameters_only(lower, relation.args.front().where, fmt::format("the lower side of {}", what)) ||
        !parameters_only(upper, relation.args.back().where, fmt::format("the upper side of {}", what)))
      return {};
  } else if (is_bound(values[1])) {
    lower = equal ? values[1] : minus_inf, h = values[0], upper = values[1];
  } else if (is_bound(values[0])) {
    lower = values[0], h = values[1], upper = equal ? values[0] : inf;
  } else {
    h = ops_.binary("-", values[0], values[1], relation.where);
    if (!h.ok) return {};
    lower = equal ? Value::scalar(0.0) : minus_inf, upper = Value::scalar(0.0);
  }
  for (const Value* side : {&lower, &upper}) {
    if (!side->is_scalar() && (side->m.rows() != h.m.rows() || side->m.cols() != h.m.cols())) {
      diagnostics_.error(relation.where, fmt::format("dimension mismatch in {}: {} and {}", what, h.shape(), side->shape()));
      return {};
    }
  }
  if (!dependence_->of(h.m.entries()).x && !dependence_->of(h.m.entries()).u) {
    diagnostics_.error(relation.where, fmt::format("{} depends on neither states nor controls", what));
    return {};
  }
  shape = h.m;
  std::vector<Row> rows;
  for (int k = 0; k < h.m.size(); ++k)
    rows.push_back({lower.m[lower.is_scalar() ? 0 : k], h.m[k], upper.m[upper.is_scalar() ? 0 : k]});
  return rows;
}

void Lowering::lower_constraint(const Statement& s, int order, const std::string& suffix) {
  const std::string name = s.name + suffix;
  const std::string what = fmt::format("constraint '{}'", name);
  Matrix shape;
  std::vector<Row> rows = relation_rows(*s.value, order, what, shape);
  if (rows.empty()) return;
  // An option is a scalar or one value per row, and depends on parameters only.
  auto option = [&](const std::optional<Node>& node, const char* label, double fallback) -> std::optional<Value> {
    if (!node) return Value::scalar(fallback);
    Value v = eval(*node, order);
    if (!v.ok) return std::nullopt;
    if (!v.is_scalar() && v.m.size() != static_cast<int>(rows.size())) {
      diagnostics_.error(node->where, fmt::format("dimension mismatch in the {} of {}: {} rows and {}", label, what,
                                                  rows.size(), v.shape()));
      return std::nullopt;
    }
    if (!parameters_only(v, node->where, fmt::format("the {} of {}", label, what))) return std::nullopt;
    return v;
  };
  auto backoff = option(s.backoff, "back-off", 0.0);
  auto l1 = option(s.l1, "l1 weight", 0.0);
  auto l2 = option(s.l2, "l2 weight", 0.0);
  auto when = option(s.when, "condition", 1.0);
  if (!backoff || !l1 || !l2 || !when) return;
  if (s.soft && !s.l1 && !s.l2) {
    diagnostics_.error(s.where, fmt::format("soft {} needs a slack weight (l1 or l2)", what));
    return;
  }
  if (!s.soft && (s.l1 || s.l2)) {
    diagnostics_.error(s.l1 ? s.l1->where : s.l2->where, fmt::format("slack weights need a soft constraint: 'soft constraint {}'", name));
    return;
  }
  auto at = [](const Value& v, std::size_t k) { return v.m[v.is_scalar() ? 0 : static_cast<int>(k)]; };
  if (s.terminal) {
    for (const Row& r : rows) {
      if (dependence_->of(r.h).u) {
        diagnostics_.error(s.value->where, fmt::format("terminal {} depends on controls", what));
        return;
      }
    }
  }
  ocp::ConstraintRows& out = s.terminal ? problem_.terminal_constraints : problem_.stage_constraints;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    Row r = rows[k];
    if (s.backoff) {
      // The normalised, backed-off form of the spec: h / ((1 - eps) hmax) <= 1, h / ((1 + eps) hmin) >= 1.
      bool has_lower = !r.lower.is_constant(-infinity), has_upper = !r.upper.is_constant(infinity);
      if (has_lower == has_upper) {
        diagnostics_.error(s.backoff->where, fmt::format("a back-off needs a one-sided constraint ({})", what));
        return;
      }
      Expr limit = has_upper ? r.upper : r.lower;
      if (limit.is_constant() && limit.constant_value() <= 0) {
        diagnostics_.error(s.backoff->where, fmt::format("a back-off needs a positive limit, {} has {}", what,
                                                         limit.constant_value()));
        return;
      }
      Expr eps = at(*backoff, k);
      r.h = r.h / ((has_upper ? 1.0 - eps : 1.0 + eps) * limit);
      (has_upper ? r.upper : r.lower) = 1.0;
    }
    if (s.when) {
      r.lower = expr::select(at(*when, k), r.lower, -infinity);
      r.upper = expr::select(at(*when, k), r.upper, infinity);
    }
    auto& graph = *problem_.graph;
    out.h.push_back(graph.adopt(r.h));
    out.lower.push_back(graph.adopt(r.lower));
    out.upper.push_back(graph.adopt(r.upper));
    out.soft.push_back(s.soft);
    if (s.soft) {
      out.z_lower.push_back(graph.adopt(at(*l1, k)));
      out.z_upper.push_back(graph.adopt(at(*l1, k)));
      out.Z_lower.push_back(graph.adopt(at(*l2, k)));
      out.Z_upper.push_back(graph.adopt(at(*l2, k)));
    }
    out.row_names.push_back(row_name(name, shape, static_cast<int>(k)));
  }
}

void Lowering::lower_bound(const Statement& s, int order) {
  Matrix shape;
  std::vector<Row> rows = relation_rows(*s.value, order, "a bound", shape);
  // Which variable is each row's middle? Only single state or control entries qualify.
  std::map<int, std::pair<bool, int>> variable_of;  // node id -> (is state, index)
  for (std::size_t i = 0; i < problem_.x.size(); ++i) variable_of[problem_.x[i].id()] = {true, static_cast<int>(i)};
  for (std::size_t i = 0; i < problem_.u.size(); ++i) variable_of[problem_.u[i].id()] = {false, static_cast<int>(i)};
  for (const Row& r : rows) {
    auto found = r.h.is_literal() ? variable_of.end() : variable_of.find(r.h.id());
    if (found == variable_of.end()) {
      diagnostics_.error(s.value->where, "a bound applies to states or controls (or their entries); use 'constraint' "
                                         "for an expression");
      return;
    }
    auto [is_state, index] = found->second;
    std::vector<ocp::Bound>& bounds = is_state ? problem_.state_bounds : problem_.control_bounds;
    std::map<int, std::size_t>& position = is_state ? state_bound_of_ : control_bound_of_;
    auto existing = position.find(index);
    if (existing == position.end()) {
      position[index] = bounds.size();
      bounds.push_back({index, problem_.graph->adopt(r.lower), problem_.graph->adopt(r.upper)});
      continue;
    }
    // A second bound may supply the side the first left open (bound u >= 0, then bound u <= 1).
    ocp::Bound& b = bounds[existing->second];
    bool lower_given = !r.lower.is_constant(-infinity), upper_given = !r.upper.is_constant(infinity);
    if ((lower_given && !b.lower.is_constant(-infinity)) || (upper_given && !b.upper.is_constant(infinity))) {
      const std::string& variable = problem_.graph->variable_name(static_cast<int>(problem_.graph->node(r.h.id()).value));
      diagnostics_.error(s.value->where, fmt::format("duplicate bound on {}", variable));
      return;
    }
    if (lower_given) b.lower = problem_.graph->adopt(r.lower);
    if (upper_given) b.upper = problem_.graph->adopt(r.upper);
  }
}

void Lowering::lower_loop(const Statement& s, int order, const std::string& suffix) {
  auto from = constant_integer(*s.from, order, "a loop bound", -max_size, max_size);
  auto to = constant_integer(*s.to, order, "a loop bound", -max_size, max_size);
  if (!from || !to) return;
  if (globals_.count(s.name)) {
    diagnostics_.error(s.name_where, fmt::format("loop variable '{}' hides a definition of the same name", s.name));
    return;
  }
  for (int j = *from; j <= *to && !diagnostics_.too_many(); ++j) {
    locals_.push_back({{s.name, Value::scalar(problem_.graph->constant(j))}});
    for (const Statement& inner : s.body) lower(inner, order, fmt::format("{}[{}]", suffix, j));
    locals_.pop_back();
  }
}

void Lowering::finish() {
  if (problem_.states.empty() && !diagnostics_.has_errors()) {
    diagnostics_.error(model_start_, "empty model: no state declared (a model needs 'state' and 'der' statements)");
    return;
  }
  for (std::size_t i = 0; i < problem_.states.size(); ++i) {
    const ocp::Symbol& state = problem_.states[i];
    if (der_of_[i] == nullptr) {
      diagnostics_.error(state.where, fmt::format("state '{}' has no ODE (add 'der {} = ...')", state.name, state.name));
      continue;
    }
    for (const Expr& e : ode_[i]) problem_.ode.push_back(problem_.graph->adopt(e));
  }
  for (const Statement& s : program_.statements) {
    if (s.kind != Statement::Kind::let) continue;
    const Declaration& d = globals_.at(s.name);
    if (d.statement != &s || !d.value.ok || d.state != Declaration::State::done) continue;
    std::vector<Expr> entries;
    for (const Expr& e : d.value.m.entries()) entries.push_back(problem_.graph->adopt(e));
    problem_.named.emplace_back(s.name, entries);
  }
}

}  // namespace ocpgen::model
