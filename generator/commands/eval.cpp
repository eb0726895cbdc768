// `ocpgen eval`: the ODE right-hand side and named expressions at one point, as JSON.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <map>
#include <optional>

#include "commands/commands.hpp"
#include "expr/evaluator.hpp"
#include "model/diagnostics.hpp"

namespace ocpgen::cli {

namespace {

struct UsageError {
  std::string message;
};

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

double number(const std::string& text, const std::string& what) {
  std::size_t b = text.find_first_not_of(' '), e = text.find_last_not_of(' ');
  std::string trimmed = b == std::string::npos ? "" : text.substr(b, e - b + 1);
  double value = 0.0;
  auto [end, error] = std::from_chars(trimmed.data(), trimmed.data() + trimmed.size(), value);
  if (trimmed.empty() || error != std::errc() || end != trimmed.data() + trimmed.size() || !std::isfinite(value))
    throw UsageError{fmt::format("{}: '{}' is not a number", what, trimmed)};
  return value;
}

std::vector<double> numbers(const std::string& list, std::size_t expected, const std::string& what) {
  if (list.empty()) {
    if (expected == 0) return {};
    throw UsageError{fmt::format("{} needs {} values", what, expected)};
  }
  std::vector<double> values;
  for (const std::string& part : split(list, ',')) values.push_back(number(part, what));
  if (values.size() != expected)
    throw UsageError{fmt::format("{} needs {} values, found {}", what, expected, values.size())};
  return values;
}

std::string json_number(double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : "null"; }

std::string json_values(const std::vector<double>& v, std::size_t begin, std::size_t count) {
  if (count == 1) return json_number(v[begin]);
  std::string out = "[";
  for (std::size_t i = 0; i < count; ++i) out += (i ? ", " : "") + json_number(v[begin + i]);
  return out + "]";
}

// Parameter values: the defaults, overridden by --param name=v1,v2,... (a token with '=' starts
// the next parameter, so "wind=1,2,3,Qbeta=5" sets two).
std::vector<double> parameter_values(const ocp::Problem& problem, const std::vector<std::string>& args) {
  std::vector<double> p;
  std::map<std::string, const ocp::Parameter*> by_name;
  for (const ocp::Parameter& q : problem.parameters) {
    p.insert(p.end(), q.default_value.begin(), q.default_value.end());
    by_name[q.name] = &q;
  }
  std::vector<std::pair<std::string, std::string>> assignments;
  for (const std::string& arg : args) {
    for (const std::string& token : split(arg, ',')) {
      std::size_t eq = token.find('=');
      if (eq != std::string::npos) assignments.emplace_back(token.substr(0, eq), token.substr(eq + 1));
      else if (!assignments.empty()) assignments.back().second += "," + token;
      else throw UsageError{fmt::format("--param: expected name=value, found '{}'", token)};
    }
  }
  for (const auto& [name, list] : assignments) {
    auto found = by_name.find(name);
    if (found == by_name.end()) {
      std::vector<std::string> names;
      for (const auto& entry : by_name) names.push_back(entry.first);
      std::string hint = model::closest_name(name, names);
      throw UsageError{fmt::format("--param: unknown parameter '{}'{}", name,
                                   hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint))};
    }
    const ocp::Parameter& q = *found->second;
    std::vector<double> values = numbers(list, static_cast<std::size_t>(q.size()), "--param " + name);
    std::copy(values.begin(), values.end(), p.begin() + q.offset);
  }
  return p;
}

// The entries of one --print name: a let, else a state, control or parameter of that name.
std::vector<expr::Expr> printed_entries(const ocp::Problem& problem, const std::string& name) {
  std::vector<std::string> known;
  for (const auto& [let, e] : problem.named) {
    if (let == name) return e;
    known.push_back(let);
  }
  auto find = [&](const auto& symbols, const std::vector<expr::Expr>& flat) -> std::optional<std::vector<expr::Expr>> {
    for (const auto& s : symbols) {
      known.push_back(s.name);
      if (s.name == name) return std::vector<expr::Expr>(flat.begin() + s.offset, flat.begin() + s.offset + s.size());
    }
    return std::nullopt;
  };
  if (auto e = find(problem.states, problem.x)) return *e;
  if (auto e = find(problem.controls, problem.u)) return *e;
  if (auto e = find(problem.parameters, problem.p)) return *e;
  std::string hint = model::closest_name(name, known);
  throw UsageError{fmt::format("--print: unknown name '{}'{}", name,
                               hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint))};
}

// The point's values in the order of the inputs: states, controls (zero if not given), parameters.
std::vector<double> point_values(const ocp::Problem& problem, const EvalOptions& options) {
  std::vector<double> values = numbers(options.state, problem.x.size(), "--state");
  std::vector<double> u = options.control.empty() ? std::vector<double>(problem.u.size(), 0.0)
                                                  : numbers(options.control, problem.u.size(), "--control");
  std::vector<double> p = parameter_values(problem, options.params);
  values.insert(values.end(), u.begin(), u.end());
  values.insert(values.end(), p.begin(), p.end());
  return values;
}

// {"ode": {state: value}, "print": {name: value}} from the evaluated outputs (the ODE first).
std::string eval_json(const ocp::Problem& problem, const std::vector<double>& result,
                      const std::vector<std::pair<std::string, std::size_t>>& printed) {
  std::string json = "{\n  \"ode\": {";
  for (std::size_t i = 0; i < problem.states.size(); ++i) {
    const ocp::Symbol& s = problem.states[i];
    json += fmt::format("{}\n    \"{}\": {}", i ? "," : "", s.name,
                        json_values(result, static_cast<std::size_t>(s.offset), static_cast<std::size_t>(s.size())));
  }
  json += "\n  },\n  \"print\": {";
  std::size_t at = problem.ode.size();
  for (std::size_t i = 0; i < printed.size(); ++i) {
    json += fmt::format("{}\n    \"{}\": {}", i ? "," : "", printed[i].first, json_values(result, at, printed[i].second));
    at += printed[i].second;
  }
  return json + (printed.empty() ? "}\n}\n" : "\n  }\n}\n");
}

}  // namespace

int run_eval(const EvalOptions& options) {
  std::optional<ocp::Problem> problem = load_or_report(options.model);
  if (!problem) return exit_model_error;
  std::vector<expr::Expr> inputs = problem->x;
  inputs.insert(inputs.end(), problem->u.begin(), problem->u.end());
  inputs.insert(inputs.end(), problem->p.begin(), problem->p.end());
  std::vector<expr::Expr> outputs = problem->ode;
  std::vector<std::pair<std::string, std::size_t>> printed;  // name, entry count
  try {
    std::vector<double> values = point_values(*problem, options);
    for (const std::string& arg : options.print) {
      for (const std::string& name : split(arg, ',')) {
        std::vector<expr::Expr> entries = printed_entries(*problem, name);
        printed.emplace_back(name, entries.size());
        outputs.insert(outputs.end(), entries.begin(), entries.end());
      }
    }
    fmt::print("{}", eval_json(*problem, expr::Evaluator(outputs, inputs)(values), printed));
  } catch (const UsageError& e) {
    fmt::print(stderr, "ocpgen eval: {}\n", e.message);
    return exit_usage;
  }
  return exit_ok;
}

}  // namespace ocpgen::cli
