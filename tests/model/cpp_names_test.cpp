// Model names become C++ identifiers in generated code: every C++20 keyword, the standard macros,
// reserved spellings and every public name of the generated solver are refused at the name, with
// file:line:col and the line. The solver's names are read from the runtime and template headers
// themselves, so a member added there is checked without editing this test.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "model/cpp_names.hpp"
#include "model/parser.hpp"
#include "model_text.hpp"

namespace ocpgen::model {
namespace {

using testing::load_text;

// C++20 [lex.key] table 5 and the alternative tokens of [lex.digraph] table 6.
const char* const standard_keywords =
    "alignas alignof asm auto bool break case catch char char8_t char16_t char32_t class concept const "
    "consteval constexpr constinit const_cast continue co_await co_return co_yield decltype default delete do "
    "double dynamic_cast else enum explicit export extern false float for friend goto if inline int long "
    "mutable namespace new noexcept nullptr operator private protected public register reinterpret_cast "
    "requires return short signed sizeof static static_assert static_cast struct switch template this "
    "thread_local throw true try typedef typeid typename union unsigned using virtual void volatile wchar_t "
    "while and and_eq bitand bitor compl not not_eq or or_eq xor xor_eq";

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string read(const std::string& relative) {
  std::ifstream in(std::string(OCPGEN_SOURCE_DIR) + "/" + relative);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The names a C++ class body (or namespace) declares at its own level: an identifier followed by
// '(', '=' or '{' outside any body, parentheses or template arguments, not after '.', '->' or
// '::', and the names after 'struct' / 'class'. Enough for the plain declarations of these headers.
std::set<std::string> declared_names(const std::string& code) {
  std::set<std::string> names;
  int braces = 0, parens = 0, angles = 0;
  std::string previous, identifier;
  for (std::size_t i = 0; i < code.size(); ++i) {
    char c = code[i];
    if (c == '/' && i + 1 < code.size() && code[i + 1] == '/') {
      i = code.find('\n', i);
      if (i == std::string::npos) break;
      continue;
    }
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      identifier += c;
      continue;
    }
    if (!identifier.empty()) {
      if (braces == 0 && (previous == "struct" || previous == "class")) names.insert(identifier);
      previous = identifier;
      identifier.clear();
    }
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    bool top = braces == 0 && parens == 0 && angles == 0;
    bool qualified = previous == "." || previous == "::" || previous == "->" || previous == "return" ||
                     previous == "noexcept" || previous == "const" || previous == "override";
    if (top && (c == '(' || c == '=' || c == '{') && !qualified && !previous.empty() &&
        (std::isalpha(static_cast<unsigned char>(previous[0])) || previous[0] == '_') && previous != "operator")
      names.insert(previous);
    braces += c == '{' ? 1 : c == '}' ? -1 : 0;
    parens += c == '(' ? 1 : c == ')' ? -1 : 0;
    if (c == '<' && parens == 0) ++angles;
    if (c == '>' && angles > 0 && parens == 0) --angles;
    bool two = i + 1 < code.size() && ((c == ':' && code[i + 1] == ':') || (c == '-' && code[i + 1] == '>'));
    previous = two ? std::string{c, code[i + 1]} : std::string(1, c);
    i += two ? 1 : 0;
  }
  return names;
}

std::string between(const std::string& text, const std::string& from, const std::string& to) {
  std::size_t begin = text.find(from);
  EXPECT_NE(begin, std::string::npos) << from;
  std::size_t end = text.find(to, begin);
  return text.substr(begin + from.size(), end == std::string::npos ? std::string::npos : end - begin - from.size());
}

// A template's C++ after `namespace <%name%> {`, with a model symbol's tag spelled SYMBOL and
// every other value tag T.
std::string template_code(const std::string& path, const std::set<std::string>& symbol_tags) {
  std::string text = read(path);
  text = text.substr(text.find("namespace <%name%> {") + 20);
  std::string plain;
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, 2, "<%") != 0) {
      plain += text[i++];
      continue;
    }
    std::size_t end = text.find("%>", i);
    std::string tag = text.substr(i + 2, end - i - 2);
    if (symbol_tags.count(tag)) plain += "SYMBOL";
    else if (tag[0] != '#' && tag[0] != '/' && tag[0] != '^') plain += "T";
    i = end + 2;
  }
  return plain;
}

// The public names of ocpgen::RtiSolver and RtiWithSqp, of what solver.hpp.mustache declares and of the types
// model.hpp.mustache declares beside Model (a model symbol spelled SYMBOL).
std::set<std::string> generated_solver_names() {
  std::set<std::string> names = declared_names(between(read("runtime/include/ocpgen/rti/rti_solver.hpp"), " public:", " private:"));
  for (const std::string& n : declared_names(between(read("runtime/include/ocpgen/rti/rti_with_sqp.hpp"), " public:", " private:")))
    names.insert(n);  // sqp, sqp_options, sqp_stats
  const std::string solver = template_code("templates/solver.hpp.mustache", {"symbol"});
  for (const std::string& n : declared_names(solver)) names.insert(n);  // StateIndex, ControlIndex, Solver
  for (const std::string& n : declared_names(between(solver, " public:", "\n};"))) names.insert(n);
  // Model, SoftRowIndex, NodeData, ...; inside NodeData a parameter's name is the tag `name`.
  const std::string model = template_code("templates/model.hpp.mustache", {"name", "key"});
  for (const std::string& n : declared_names(model)) names.insert(n);
  for (const std::string& n : declared_names(between(model, "struct NodeData {", "\n};"))) names.insert(n);
  return names;
}

// `name` declared by each kind of statement is refused at the name with `reason` in the message.
void expect_refused_everywhere(const std::string& name, const std::string& reason) {
  const std::vector<std::pair<std::string, int>> statements = {
      {"param " + name + " = 1", 7}, {"state " + name, 7}, {"control " + name, 9}, {"let " + name + " = x", 5},
      {"const " + name + " = 1", 7}, {"cost " + name + " = x weight 1", 6},
      {"constraint " + name + ": x <= 1", 12}};
  for (const auto& [statement, column] : statements) {
    auto l = load_text("state x\ncontrol u\nder x = u\n" + statement + "\n");
    ASSERT_FALSE(l.problem) << statement;
    const Diagnostic& first = l.diagnostics.all().front();
    EXPECT_EQ(first.where.line, 4) << statement << "\n" << l.report;
    EXPECT_EQ(first.where.column, column) << statement << "\n" << l.report;
    EXPECT_NE(first.message.find(fmt::format("'{}' {}", name, reason)), std::string::npos) << l.report;
    EXPECT_NE(l.report.find("test.ocp:4:" + std::to_string(column) + ": error: "), std::string::npos) << l.report;
    EXPECT_NE(l.report.find("\n  " + statement + "\n"), std::string::npos) << l.report;
  }
}

TEST(CppNames, EveryKeywordIsRefusedAsEveryKindOfName) {
  for (const std::string& keyword : words(standard_keywords)) {
    // Keywords the model language itself reserves get its own message.
    if (is_reserved(keyword)) continue;
    expect_refused_everywhere(keyword, "is a C++ keyword");
  }
}

TEST(CppNames, EveryPublicNameOfTheGeneratedSolverIsRefused) {
  std::set<std::string> names = generated_solver_names();
  // The parse found the API: a few names every version of it has.
  for (const char* known : {"N", "nx", "dims", "QpSolution", "kkt_residual", "preparation", "feedback", "State",
                            "Solver", "StateIndex", "SYMBOL_block", "Model", "NodeData", "SoftRowIndex",
                            "to_parameters", "from_parameters", "SYMBOL_offset",
                            "set_SYMBOL", "set_SYMBOL_all", "set_state_guess"})
    EXPECT_TRUE(names.count(known)) << known << " not found in the headers";
  for (const std::string& name : names) {
    if (name.find("SYMBOL") != std::string::npos) continue;  // a model symbol's own accessors
    if (is_reserved(name)) {  // the model language's own words (state, control) are refused anyway
      EXPECT_FALSE(load_text("state x\ncontrol u\nder x = u\nparam " + name + " = 1\n").problem) << name;
      continue;
    }
    expect_refused_everywhere(name, "is taken by the generated solver's API");
    // A parameter whose setter would be this name (param state_guess -> set_state_guess).
    if (name.rfind("set_", 0) == 0) {
      auto l = load_text(fmt::format("state x\ncontrol u\nder x = u\nparam {} = 1\n", name.substr(4)));
      EXPECT_FALSE(l.problem) << name;
      EXPECT_NE(l.report.find("which is taken by the generated solver's API"), std::string::npos) << l.report;
    }
  }
}

TEST(CppNames, MacrosAndReservedSpellingsAreRefused) {
  for (const char* macro : {"assert", "errno", "NULL", "EOF", "stdin", "stderr", "INFINITY", "NAN", "HUGE_VAL",
                            "INT_MAX", "UINT64_C", "DBL_EPSILON", "M_PI", "EIGEN_ASSERT", "linux", "offsetof"})
    expect_refused_everywhere(macro, "is a standard C/C++ macro");
  for (const char* reserved : {"a__b", "__x", "_Wind"})
    expect_refused_everywhere(reserved, "is reserved in C++");
}

TEST(CppNames, OrdinaryNamesPass) {
  for (const char* name : {"alpha", "wind", "Nmax", "state1", "x_ref", "_wind", "feedback_gain", "Integer"})
    EXPECT_FALSE(cpp_name_clash(name, true)) << name;
}

TEST(CppNames, AParameterAndAnotherOnesBlockAliasClash) {
  auto l = load_text("state x\ncontrol u\nder x = u\nparam wind = 1\nparam wind_block = 2\n");
  ASSERT_FALSE(l.problem);
  EXPECT_EQ(l.diagnostics.all().front().where.line, 5) << l.report;
  EXPECT_NE(l.report.find("'wind_block' is the generated type of parameter 'wind'"), std::string::npos) << l.report;
}

TEST(CppNames, AParameterAndAnotherOnesNodeDataConstantsClash) {
  for (const char* suffix : {"_offset", "_size"}) {
    auto l = load_text(fmt::format("state x\ncontrol u\nder x = u\nparam wind = 1\nparam wind{} = 2\n", suffix));
    ASSERT_FALSE(l.problem) << suffix;
    EXPECT_EQ(l.diagnostics.all().front().where.line, 5) << l.report;
    EXPECT_NE(l.report.find(fmt::format("'wind{}' is the {} of parameter 'wind' in the generated NodeData", suffix,
                                        suffix + 1)),
              std::string::npos) << l.report;
  }
}

TEST(CppNames, TheModelNameIsChecked) {
  auto l = load_text("state x\ncontrol u\nder x = u\n", "class.ocp");
  ASSERT_FALSE(l.problem);
  EXPECT_NE(l.report.find("the model's name 'class' (its namespace in the generated code) is a C++ keyword"),
            std::string::npos) << l.report;
}

}  // namespace
}  // namespace ocpgen::model
