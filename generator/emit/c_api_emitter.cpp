#include "emit/c_api_emitter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <utility>

#include "emit/cpp_function.hpp"
#include "emit/names.hpp"
#include "emit/template_renderer.hpp"

namespace ocpgen::emit {
namespace {

// ocpgen::Status, value and name (runtime/include/ocpgen/status.hpp; the generated C++ asserts
// that each value matches).
const std::vector<std::pair<int, std::string>>& statuses() {
  static const std::vector<std::pair<int, std::string>> all = {
      {0, "success"}, {1, "max_iterations"}, {2, "infeasible"},
      {3, "numerical_failure"}, {4, "nonfinite_input"}, {5, "deadline"}};
  return all;
}

TemplateData parameter_data(const ocp::Parameter& p, const std::string& real) {
  TemplateData d;
  const bool scalar = p.size() == 1;
  d.set("symbol", p.name);
  d.set("shape", symbol_shape(p));
  if (p.comment.empty()) {
    d.set("comment", false);
  } else {
    d.set("comment", p.comment);
  }
  d.set("c_value", scalar ? real + " value" : fmt::format("const {} value[{}]", real, p.size()));
  d.set("cpp_value", scalar ? std::string("value") : fmt::format("array_of<{}>(value)", p.size()));
  return d;
}

TemplateData status_list() {
  TemplateData list{TemplateData::type::list};
  for (const auto& [value, name] : statuses()) {
    TemplateData d;
    d.set("value", std::to_string(value));
    d.set("lower", name);
    d.set("upper", upper_case(name));
    list.push_back(d);
  }
  return list;
}

}  // namespace

long long solver_size_bound(const ocp::Problem& problem) {
  // Fitted to the runtime's layout with the widest padding (AVX-512, 64-byte rows): per node,
  // 0.8 m^2 + 7.5 m + np numbers for a stage of width m (QP data and interior-point workspace),
  // measured on the aircraft (m = 57: 516,608 B) and the cart-pole (m = 19: 147,712 B); plus the
  // collocation matrix and its LU (the integrator's largest part, held once), 25 % to spare and
  // 16 KB for the fixed parts; rounded up to 4 KB. The generated C++ asserts the bound at compile
  // time, so a model the fit misses fails to build rather than overrun its memory.
  const long long scalar = problem.precision == ocp::Precision::float_ ? 4 : 8;
  const long long nodes = problem.discretization.N + 1;
  const auto& soft = problem.stage_constraints.soft;
  const long long m = static_cast<long long>(problem.x.size() + problem.u.size() + problem.stage_constraints.h.size()) +
                      2 * static_cast<long long>(std::count(soft.begin(), soft.end(), true));
  const long long np = static_cast<long long>(problem.p.size());
  const long long collocation = static_cast<long long>(problem.x.size()) * problem.discretization.stages;
  const long long numbers = nodes * (8 * m * m / 10 + 15 * m / 2 + np) + 2 * collocation * collocation;
  const long long bytes = scalar * numbers * 5 / 4 + 16384;
  return (bytes + 4095) / 4096 * 4096;
}

std::vector<GeneratedFile> emit_c_api(const ocp::Problem& problem) {
  TemplateData data;
  data.set("name", problem.name);
  data.set("NAME", upper_case(problem.name));
  data.set("nx", std::to_string(problem.x.size()));
  data.set("nu", std::to_string(problem.u.size()));
  data.set("np", std::to_string(problem.p.size()));
  data.set("N", std::to_string(problem.discretization.N));
  data.set("size_bound", std::to_string(solver_size_bound(problem)));
  data.set("alignment", "64");  // Eigen's largest (AVX-512); a smaller target needs less
  data.set("statuses", status_list());
  data.set("status_count", std::to_string(statuses().size()));
  const std::string real = cpp_scalar(problem.precision);
  data.set("scalar", real);
  TemplateData params{TemplateData::type::list};
  for (const ocp::Parameter& p : problem.parameters) params.push_back(parameter_data(p, real));
  data.set("parameters", params);
  return {{problem.name + "_c_api.h", render_template("c_api.h", data)},
          {problem.name + "_c_api.cpp", render_template("c_api.cpp", data)}};
}

}  // namespace ocpgen::emit
