#include "emit/solver_emitter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string_view>

#include "emit/cpp_function.hpp"
#include "emit/names.hpp"
#include "emit/template_renderer.hpp"

namespace ocpgen::emit {
namespace {

// Names of the generated solver's own members (ocpgen::RtiSolver's and solver.hpp.mustache's): a
// parameter accessor with one of these names would hide them. The model file's names are kept as
// they are, so such a model is refused.
constexpr std::array<std::string_view, 24> reserved_names = {
    "parameters", "set_state_guess", "set_control_guess", "state", "control", "multipliers",
    "constraint_values", "terminal_constraint_values", "qp", "options", "qp_options", "stats",
    "preparation", "feedback", "shift", "sqp", "kkt_residual", "initialize", "initialized",
    "default_control", "Base", "nlp", "sqp_options", "sqp_stats"};

void refuse_reserved(const ocp::Parameter& p) {
  if (std::find(reserved_names.begin(), reserved_names.end(), p.name) == reserved_names.end()) return;
  throw std::runtime_error(fmt::format("{}:{}:{}: error: parameter name '{}' is taken by the generated solver's API",
                                       p.where.file, p.where.line, p.where.column, p.name));
}

TemplateData symbol_data(const ocp::Symbol& s) {
  TemplateData d;
  d.set("symbol", s.name);
  d.set("offset", std::to_string(s.offset));
  d.set("size", std::to_string(s.size()));
  d.set("shape", symbol_shape(s));
  if (s.comment.empty()) {
    d.set("comment", false);
  } else {
    d.set("comment", s.comment);
  }
  return d;
}

TemplateData parameter_data(const ocp::Parameter& p, const std::string& real) {
  refuse_reserved(p);
  TemplateData d = symbol_data(p);
  const bool scalar = p.size() == 1;
  const std::string array = fmt::format("std::array<{}, {}>", real, p.size());
  d.set("value_type", scalar ? real : "const " + array + "&");
  d.set("return_type", scalar ? real : array);
  d.set("wrap", scalar ? "{value}" : "value");
  d.set("unwrap", scalar ? "[0]" : "");
  return d;
}

template <class Item, class Make>
TemplateData list_of(const std::vector<Item>& items, Make make) {
  TemplateData list{TemplateData::type::list};
  for (const Item& item : items) list.push_back(make(item));
  return list;
}

}  // namespace

std::vector<GeneratedFile> emit_solver(const ocp::Problem& problem) {
  TemplateData data;
  data.set("name", problem.name);
  data.set("N", std::to_string(problem.discretization.N));
  data.set("states", list_of(problem.states, symbol_data));
  data.set("controls", list_of(problem.controls, symbol_data));
  const std::string real = cpp_scalar(problem.precision);
  data.set("scalar", real);
  data.set("parameters", list_of(problem.parameters, [&](const ocp::Parameter& p) { return parameter_data(p, real); }));
  return {{problem.name + "_solver.hpp", render_template("solver.hpp", data)},
          {problem.name + "_solver.cpp", render_template("solver.cpp", data)},
          {problem.name + "_solver_feedback.cpp", render_template("solver_feedback.cpp", data)},
          {problem.name + "_solver_preparation.cpp", render_template("solver_preparation.cpp", data)},
          {problem.name + "_solver_sqp.cpp", render_template("solver_sqp.cpp", data)},
          {problem.name + "_solver_sqp_curvature.cpp", render_template("solver_sqp_curvature.cpp", data)},
          {problem.name + "_solver_qp.cpp", render_template("solver_qp.cpp", data)},
          {problem.name + "_solver_qp_setup.cpp", render_template("solver_qp_setup.cpp", data)},
          {problem.name + "_solver_qp_newton.cpp", render_template("solver_qp_newton.cpp", data)}};
}

}  // namespace ocpgen::emit
