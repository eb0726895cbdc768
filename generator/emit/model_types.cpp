#include "emit/model_types.hpp"

#include "emit/cpp_function.hpp"
#include "emit/names.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <stdexcept>

namespace ocpgen::emit {
namespace {

std::string join_ints(const std::vector<int>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s;
}

TemplateData constant(const std::string& type, const std::string& key, const std::string& value) {
  TemplateData d;
  d.set("type", type);
  d.set("key", key);
  d.set("value", value);
  return d;
}

// For each constraint statement with soft rows, in row order: the slack indices (positions in
// idxsh) of its rows. A statement's rows are contiguous unless a loop interleaves it with another.
std::vector<std::pair<std::string, std::vector<int>>> soft_rows_by_statement(const ocp::ConstraintRows& rows) {
  if (rows.row_statements.size() != rows.h.size())
    throw std::invalid_argument("emit_model: every constraint row needs the statement it comes from");
  std::vector<std::pair<std::string, std::vector<int>>> groups;
  int slack = 0;
  for (std::size_t i = 0; i < rows.h.size(); ++i) {
    if (!rows.soft[i]) continue;
    const std::string& name = rows.row_statements[i];
    auto found = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == name; });
    if (found == groups.end()) found = groups.insert(groups.end(), {name, {}});
    found->second.push_back(slack++);
  }
  return groups;
}

// One statement's rows: `name = first` and `name_count = n` when they are contiguous, an array of
// the slack indices `name` (and `name_count`) when a loop interleaves them with another's.
TemplateData soft_row_constants(const ocp::ConstraintRows& rows) {
  TemplateData list{TemplateData::type::list};
  std::set<std::string> keys;
  const auto add = [&](const std::string& type, const std::string& key, const std::string& value) {
    if (!keys.insert(key).second)
      throw std::invalid_argument(fmt::format("emit_model: the soft-row index '{}' is named twice (rename a constraint)", key));
    list.push_back(constant(type, key, value));
  };
  for (const auto& [name, slacks] : soft_rows_by_statement(rows)) {
    const bool contiguous = slacks.back() - slacks.front() + 1 == static_cast<int>(slacks.size());
    if (contiguous) add("int", name, std::to_string(slacks.front()));
    else add(fmt::format("std::array<int, {}>", slacks.size()), name, fmt::format("{{{}}}", join_ints(slacks)));
    if (slacks.size() > 1 || !contiguous) add("int", name + "_count", std::to_string(slacks.size()));
  }
  return list;
}

TemplateData parameter_members(const ocp::Problem& problem) {
  TemplateData list{TemplateData::type::list};
  for (const ocp::Parameter& par : problem.parameters) {
    const bool scalar = par.size() == 1;
    TemplateData d;
    d.set("name", par.name);
    const std::string real = cpp_scalar(problem.precision);
    d.set("type", scalar ? real : fmt::format("std::array<{}, {}>", real, par.size()));
    d.set("offset", std::to_string(par.offset));
    d.set("size", std::to_string(par.size()));
    d.set("scalar", scalar);
    d.set("shape", symbol_shape(par));
    if (par.comment.empty()) d.set("comment", false);
    else d.set("comment", par.comment);
    list.push_back(d);
  }
  return list;
}

}  // namespace

void add_model_types(TemplateData& data, const ocp::Problem& problem) {
  data.set("soft_rows", soft_row_constants(problem.stage_constraints));
  data.set("terminal_soft_rows", soft_row_constants(problem.terminal_constraints));
  data.set("parameters", parameter_members(problem));
}

}  // namespace ocpgen::emit
