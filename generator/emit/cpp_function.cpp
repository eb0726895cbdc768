#include "emit/cpp_function.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "expr/evaluator.hpp"
#include "expr/op_table.hpp"

namespace ocpgen::emit {
namespace {

using expr::Expr;
using expr::Graph;

const expr::Graph* graph_of(const CppFunction& f) {
  for (const CppOutput& o : f.outputs)
    for (const Expr& e : o.entries)
      if (!e.is_literal()) return e.graph();
  return nullptr;
}

std::string join_ints(const std::vector<int>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s;
}

}  // namespace

const char* cpp_scalar(ocp::Precision precision) { return precision == ocp::Precision::float_ ? "float" : "double"; }

std::string cpp_number(double value, ocp::Precision precision) {
  const bool single = precision == ocp::Precision::float_;
  if (single) value = static_cast<float>(value);  // beyond float's range: infinity, as the compiler would
  const std::string limits = fmt::format("std::numeric_limits<{}>::", cpp_scalar(precision));
  if (std::isnan(value)) return limits + "quiet_NaN()";
  if (std::isinf(value)) return value > 0 ? limits + "infinity()" : "(-" + limits + "infinity())";
  std::string s = single ? fmt::format("{:.9g}", static_cast<float>(value)) : fmt::format("{:.17g}", value);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  if (single) s += "f";
  return value < 0 || std::signbit(value) ? "(" + s + ")" : s;
}

std::string cpp_identifier(const std::string& name) {
  std::string s;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (ok) s += c;
    else if (!s.empty() && s.back() != '_') s += '_';
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  if (s.empty() || (s[0] >= '0' && s[0] <= '9')) s = "v" + s;
  return s;
}

CppOutput dense_output(std::string name, const expr::Matrix& m, std::string comment) {
  return {std::move(name), m.entries(), std::move(comment)};
}

CppOutput nonzeros_output(std::string name, const ad::SparseMatrix& m, std::string comment) {
  return {std::move(name), m.values, std::move(comment)};
}

std::string emit_sparsity(const std::string& name, const ad::Sparsity& pattern, const std::string& indent) {
  return fmt::format("{0}// {1}: {2} x {3}, {4} structural nonzeros, compressed columns\n"
                     "{0}static constexpr std::array<int, {5}> {1}_col_start = {{{6}}};\n"
                     "{0}static constexpr std::array<int, {4}> {1}_row = {{{7}}};\n",
                     indent, name, pattern.rows, pattern.cols, pattern.nnz(), pattern.col_start.size(),
                     join_ints(pattern.col_start), join_ints(pattern.row));
}

namespace {

// Each input entry's spelling in the body (in[i]); every entry must be a variable of g.
std::map<int, std::string> input_spellings(const CppFunction& f, const Graph* g) {
  std::map<int, std::string> spelling;
  if (!g) return spelling;
  for (const CppInput& in : f.inputs)
    for (std::size_t i = 0; i < in.symbols.size(); ++i) {
      const Expr& v = in.symbols[i];
      if (v.is_literal() || !v.is_variable() || v.graph() != g) throw std::invalid_argument(f.name + ": input " + in.name + " holds a non-variable");
      spelling.try_emplace(v.id(), fmt::format("{}[{}]", in.name, i));
    }
  return spelling;
}

// The parameter list; with the inputs the body reads, the unread inputs and the empty outputs are
// marked [[maybe_unused]] (a definition's), without them none is (a declaration's).
std::string parameter_list(const CppFunction& f, const std::set<std::string>* used_inputs) {
  const char* scalar = cpp_scalar(f.precision);
  std::string params;
  for (const CppInput& in : f.inputs)
    params += fmt::format("{}{}const {}* {}", params.empty() ? "" : ", ",
                          used_inputs && !used_inputs->count(in.name) ? "[[maybe_unused]] " : "", scalar, in.name);
  for (const CppOutput& o : f.outputs)
    params += fmt::format("{}{}{}* {}", params.empty() ? "" : ", ", used_inputs && o.entries.empty() ? "[[maybe_unused]] " : "",
                          scalar, o.name);
  return params;
}

}  // namespace

std::string emit_function(const CppFunction& f) {
  const Graph* g = graph_of(f);
  std::map<int, std::string> spelling = input_spellings(f, g);  // node id -> how the body refers to it
  std::set<std::string> used_inputs;
  std::vector<Expr> all;
  for (const CppOutput& o : f.outputs) all.insert(all.end(), o.entries.begin(), o.entries.end());
  std::string body;
  const char* scalar = cpp_scalar(f.precision);
  std::set<std::string> taken;
  for (const CppInput& in : f.inputs) taken.insert(in.name);
  for (const CppOutput& o : f.outputs) taken.insert(o.name);
  int temporaries = 0;
  for (int id : expr::reachable_nodes(all)) {
    const expr::Node& n = g->node(id);
    if (n.op == expr::Op::variable) {
      if (!spelling.count(id)) throw std::invalid_argument(f.name + ": no input provides variable " + g->variable_name(static_cast<int>(n.value)));
      const std::string& s = spelling[id];
      used_inputs.insert(s.substr(0, s.find('[')));
      continue;
    }
    if (n.op == expr::Op::constant) {
      spelling[id] = cpp_number(n.value, f.precision);
      continue;
    }
    const std::string* hint = g->name_of(id);
    std::string name = hint ? "t_" + cpp_identifier(*hint) : fmt::format("t{}", temporaries);
    if (hint && taken.count(name)) name += fmt::format("_{}", temporaries);
    ++temporaries;
    taken.insert(name);
    const auto& info = expr::op_info(n.op);
    std::string a[3];
    for (int i = 0; i < info.arity; ++i) a[i] = spelling.at(n.args[i]);
    // {3} and {4} in a spelling are the literals one and zero of the scalar (comparisons' results).
    const std::string spelt = fmt::format(fmt::runtime(info.cpp), a[0], a[1], a[2], cpp_number(1.0, f.precision), cpp_number(0.0, f.precision));
    body += fmt::format("{}  const {} {} = {};\n", f.indent, scalar, name, spelt);
    spelling[id] = name;
  }
  for (const CppOutput& o : f.outputs) {
    if (!o.comment.empty()) body += fmt::format("{}  // {}\n", f.indent, o.comment);
    for (std::size_t k = 0; k < o.entries.size(); ++k) {
      const Expr& e = o.entries[k];
      body += fmt::format("{}  {}[{}] = {};\n", f.indent, o.name, k, e.is_literal() ? cpp_number(e.constant_value(), f.precision) : spelling.at(e.id()));
    }
  }
  std::string text;
  if (!f.comment.empty()) text += fmt::format("{}// {}\n", f.indent, f.comment);
  text += fmt::format("{0}{1}{2}void {3}({4}) noexcept {{\n{5}{0}}}\n", f.indent, f.qualifiers, f.qualifiers.empty() ? "" : " ", f.name,
                      parameter_list(f, &used_inputs), body);
  return text;
}

std::string emit_declaration(const CppFunction& f) {
  std::string text;
  if (!f.comment.empty()) text += fmt::format("{}// {}\n", f.indent, f.comment);
  text += fmt::format("{}{}{}void {}({}) noexcept;\n", f.indent, f.qualifiers, f.qualifiers.empty() ? "" : " ", f.name,
                      parameter_list(f, nullptr));
  return text;
}

}  // namespace ocpgen::emit
