// Statements: declarations, discretization, ODE, costs and loops (constraints and bounds are in
// lower_constraints.cpp).
#include <fmt/format.h>

#include "model/lowering.hpp"
#include "model/parser.hpp"

namespace ocpgen::model {

using expr::Expr;
using expr::Matrix;

namespace {

bool declares_name(Statement::Kind k) {
  return k == Statement::Kind::constant || k == Statement::Kind::parameter || k == Statement::Kind::state ||
         k == Statement::Kind::control || k == Statement::Kind::let;
}

ocp::Problem make_problem(std::string name) {
  ocp::Problem problem;
  problem.name = std::move(name);
  problem.graph = std::make_shared<expr::Graph>();
  problem.graph->set_node_limit(max_graph_nodes);
  return problem;
}

}  // namespace

Lowering::Lowering(const Program& program, Diagnostics& diagnostics, std::string name, SourceLocation model_start)
    : program_(program), diagnostics_(diagnostics), model_start_(std::move(model_start)),
      problem_(make_problem(std::move(name))), ops_(diagnostics) {}

std::optional<ocp::Problem> Lowering::run() {
  try {
    lower_all();
  } catch (const expr::LimitExceeded& e) {
    diagnostics_.error(current_, fmt::format("{} (see Limits in docs/language.md)", e.what()));
  } catch (const LimitReached&) {  // reported where it was reached
  }
  if (diagnostics_.has_errors()) return std::nullopt;
  return std::move(problem_);
}

void Lowering::lower_all() {
  const std::vector<Statement>& statements = program_.statements;
  for (std::size_t i = 0; i < statements.size(); ++i) declare(statements[i], static_cast<int>(i));
  check_derived_parameter_names();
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
    current_ = statements[i].where;
    discretize(statements[i], static_cast<int>(i));
  }
  if (discretization == nullptr) dt_ = problem_.discretization.dt();
  for (std::size_t i = 0; i < statements.size() && !diagnostics_.too_many(); ++i) {
    current_ = statements[i].where;
    lower(statements[i], static_cast<int>(i), "");
  }
  current_ = model_start_;
  finish();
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

Lowering::Declaration* Lowering::declaration_of(const Statement& s) {
  auto found = globals_.find(s.name);
  return found != globals_.end() && found->second.statement == &s ? &found->second : nullptr;
}

// Parameter p gives the generated code the names p_block (Solver's type of its block), p_offset and
// p_size (NodeData's constants): another parameter cannot be called any of them.
void Lowering::check_derived_parameter_names() {
  struct Derived {
    std::string suffix, what;
  };
  const Derived derived[] = {{"_block", "the generated type of parameter '{}' (Solver::{})"},
                             {"_offset", "the offset of parameter '{}' in the generated NodeData (NodeData::{})"},
                             {"_size", "the size of parameter '{}' in the generated NodeData (NodeData::{})"}};
  for (const auto& [name, d] : globals_) {
    if (d.statement->kind != Statement::Kind::parameter) continue;
    for (const Derived& k : derived) {
      if (name.size() <= k.suffix.size() || name.compare(name.size() - k.suffix.size(), k.suffix.size(), k.suffix) != 0)
        continue;
      auto stem = globals_.find(name.substr(0, name.size() - k.suffix.size()));
      if (stem == globals_.end() || stem->second.statement->kind != Statement::Kind::parameter) continue;
      diagnostics_.error(d.statement->name_where, fmt::format("'{}' is {}, so it cannot name another parameter", name,
                                                              fmt::format(fmt::runtime(k.what), stem->first, name)));
      diagnostics_.note(stem->second.statement->name_where, fmt::format("parameter '{}' is here", stem->first));
    }
  }
}

void Lowering::create_variables() {
  for (std::size_t i = 0; i < program_.statements.size(); ++i) {
    const Statement& s = program_.statements[i];
    if (s.kind != Statement::Kind::state && s.kind != Statement::Kind::control && s.kind != Statement::Kind::parameter)
      continue;
    Declaration* declared = declaration_of(s);
    if (declared == nullptr) continue;  // a duplicate or a built-in name, already reported
    Declaration& d = *declared;
    int order = static_cast<int>(i);
    current_ = s.where;
    int rows = 1, cols = 1;
    bool sized = true;
    if (!s.dims.empty()) {
      auto r = constant_integer(s.dims[0], order, "a size", 1, max_size);
      auto c = s.dims.size() > 1 ? constant_integer(s.dims[1], order, "a size", 1, max_size) : std::optional<int>(1);
      sized = r && c;
      rows = r.value_or(1);
      cols = c.value_or(1);
      if (sized && static_cast<long>(rows) * cols > max_size) {
        diagnostics_.error(s.dims[0].where, fmt::format("'{}' would have {} x {} = {} entries, more than the limit of {}",
                                                        s.name, rows, cols, static_cast<long>(rows) * cols, max_size));
        sized = false;
      }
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
        if (Declaration* d = declaration_of(s)) force(*d, s.name_where);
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
  Declaration* declared = declaration_of(s);
  if (declared == nullptr || !declared->value.ok) return;
  Declaration& d = *declared;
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
    if (found == globals_.end() && program_.unparsed_names.count(s.name)) {
      // the state's declaration had a syntax error, reported already
    } else if (found == globals_.end()) {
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
  reserve_rows(static_cast<std::size_t>(r.m.size()), s.where);
  ocp::LeastSquares& cost = s.terminal ? problem_.terminal_cost : problem_.stage_cost;
  for (int k = 0; k < r.m.size(); ++k) {
    cost.residual.push_back(problem_.graph->adopt(r.m[k]));
    cost.weight.push_back(problem_.graph->adopt(w.m[w.is_scalar() ? 0 : k]));
    cost.row_names.push_back(row_name(name, r.m, k));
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
    if (++unrolled_ > max_unrolled) {
      diagnostics_.error(s.where, fmt::format("loops unroll to more than {} bodies in all (see Limits in "
                                              "docs/language.md)", max_unrolled));
      throw LimitReached{};
    }
    locals_.push_back({{s.name, Value::scalar(problem_.graph->constant(j))}});
    for (const Statement& inner : s.body) lower(inner, order, fmt::format("{}[{}]", suffix, j));
    locals_.pop_back();
  }
}

void Lowering::reserve_rows(std::size_t count, const SourceLocation& where) {
  rows_ += count;
  if (rows_ <= max_rows) return;
  diagnostics_.error(where, fmt::format("more than {} cost and constraint rows and bounds in all (see Limits in "
                                        "docs/language.md)", max_rows));
  throw LimitReached{};
}

void Lowering::finish() {
  if (problem_.states.empty() && !diagnostics_.has_errors()) {
    diagnostics_.error(model_start_, "empty model: no state declared (a model needs 'state' and 'der' statements)");
    return;
  }
  for (std::size_t i = 0; i < problem_.states.size(); ++i) {
    const ocp::Symbol& state = problem_.states[i];
    if (der_of_[i] == nullptr) {
      if (program_.complete)  // else the `der` may be among the statements dropped for a syntax error
        diagnostics_.error(state.where, fmt::format("state '{}' has no ODE (add 'der {} = ...')", state.name, state.name));
      continue;
    }
    for (const Expr& e : ode_[i]) problem_.ode.push_back(problem_.graph->adopt(e));
  }
  for (const Statement& s : program_.statements) {
    if (s.kind != Statement::Kind::let) continue;
    const Declaration* d = declaration_of(s);
    if (d == nullptr || !d->value.ok || d->state != Declaration::State::done) continue;
    std::vector<Expr> entries;
    for (const Expr& e : d->value.m.entries()) entries.push_back(problem_.graph->adopt(e));
    problem_.named.emplace_back(s.name, entries);
  }
}

}  // namespace ocpgen::model
