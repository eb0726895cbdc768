// Every built-in function of the model language (the table in generator/expr/op_table.cpp):
// called on constants, each gives the value its definition says; shapes and argument counts are
// checked with the messages the language documents; docs/language.md lists every one.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "expr/op_table.hpp"
#include "model/values.hpp"

namespace ocpgen::model {
namespace {

using expr::Expr;
using expr::Matrix;

// A matrix of constants, column-major.
Value constants(int rows, int cols, const std::vector<double>& entries) {
  Matrix m(rows, cols);
  for (int k = 0; k < rows * cols; ++k) m[k] = Expr(entries[static_cast<std::size_t>(k)]);
  return {m, true};
}
Value column(const std::vector<double>& entries) { return constants(static_cast<int>(entries.size()), 1, entries); }
Value scalar(double v) { return column({v}); }

struct Case {
  std::string name;
  std::vector<Value> args;
  Value expected;
};

std::vector<Case> cases() {
  const double quarter_pi = std::numbers::pi / 4;
  return {
      {"sqrt", {scalar(4)}, scalar(2)}, {"exp", {scalar(0)}, scalar(1)}, {"log", {column({1, std::exp(2.0)})}, column({0, 2})},
      {"sin", {scalar(0)}, scalar(0)}, {"cos", {scalar(0)}, scalar(1)}, {"tan", {scalar(0)}, scalar(0)},
      {"atan", {scalar(1)}, scalar(quarter_pi)}, {"tanh", {scalar(0)}, scalar(0)}, {"abs", {column({-2, 3})}, column({2, 3})},
      {"square", {scalar(3)}, scalar(9)}, {"atan2", {scalar(1), scalar(1)}, scalar(quarter_pi)},
      {"min", {column({1, 5}), scalar(2)}, column({1, 2})}, {"max", {column({1, 5}), scalar(2)}, column({2, 5})},
      {"sat", {column({-1, 0.5, 5}), scalar(0), scalar(1)}, column({0, 0.5, 1})},
      {"smooth_sat", {scalar(0.5), scalar(0), scalar(1)}, scalar(0.5)},
      {"select", {column({0, 1}), scalar(1), scalar(2)}, column({2, 1})},
      {"dot", {column({1, 2}), column({3, 4})}, scalar(11)},
      {"cross", {column({1, 0, 0}), column({0, 1, 0})}, column({0, 0, 1})},
      {"norm", {column({3, 4})}, scalar(5)}, {"squared_norm", {column({3, 4})}, scalar(25)},
      {"normalize", {column({3, 4})}, column({0.6, 0.8})}, {"transpose", {column({1, 2})}, constants(1, 2, {1, 2})},
      {"skew", {column({1, 2, 3})}, constants(3, 3, {0, 3, -2, -3, 0, 1, 2, -1, 0})},
      {"sum", {column({1, 2, 3})}, scalar(6)}, {"diag", {column({1, 2})}, constants(2, 2, {1, 0, 0, 2})},
      {"eye", {scalar(2)}, constants(2, 2, {1, 0, 0, 1})}, {"zeros", {scalar(2)}, column({0, 0})},
      {"ones", {scalar(1), scalar(2)}, constants(1, 2, {1, 1})},
  };
}

Value call(const std::string& name, const std::vector<Value>& values, Diagnostics& d) {
  Operations ops(d);
  std::vector<Argument> args;
  for (const Value& v : values) args.push_back({v, {"test.ocp", 1, static_cast<int>(args.size()) + 1}});
  return ops.call(name, args, {"test.ocp", 1, 1});
}

TEST(Builtins, EachGivesItsValueOnConstants) {
  for (const Case& c : cases()) {
    Diagnostics d;
    const Value v = call(c.name, c.args, d);
    ASSERT_TRUE(v.ok) << c.name << ": " << (d.all().empty() ? "" : d.all().front().message);
    ASSERT_EQ(v.shape(), c.expected.shape()) << c.name;
    for (int k = 0; k < v.m.size(); ++k) {
      ASSERT_TRUE(v.m[k].is_constant()) << c.name;
      EXPECT_NEAR(v.m[k].constant_value(), c.expected.m[k].constant_value(), 1e-15) << c.name << " entry " << k;
    }
  }
}

TEST(Builtins, TheTableHasEveryCaseAndNothingElse) {
  std::vector<std::string> tested;
  for (const Case& c : cases()) tested.push_back(c.name);
  EXPECT_EQ(tested, expr::builtin_names());
  for (const std::string& name : expr::builtin_names()) EXPECT_NE(expr::builtin_info(name), nullptr) << name;
  EXPECT_EQ(expr::builtin_info("sqr"), nullptr);
}

std::string first_error(const std::string& name, const std::vector<Value>& args) {
  Diagnostics d;
  const Value v = call(name, args, d);
  EXPECT_FALSE(v.ok) << name;
  return d.all().empty() ? "" : d.all().front().message;
}

TEST(Builtins, ArgumentsAreCheckedAgainstTheTable) {
  EXPECT_EQ(first_error("sqrt", {scalar(1), scalar(2)}), "'sqrt' takes 1 argument, found 2");
  EXPECT_EQ(first_error("atan2", {scalar(1)}), "'atan2' takes 2 arguments, found 1");
  EXPECT_EQ(first_error("log", {column({1, 0})}), "log of a constant zero");
  EXPECT_EQ(first_error("min", {column({1, 2}), column({1, 2, 3})}), "dimension mismatch in 'min': 2x1 and 3x1");
  EXPECT_EQ(first_error("cross", {column({1, 2}), column({1, 2, 3})}), "dimension mismatch in 'cross': expected a 3x1 vector, found 2x1");
  EXPECT_EQ(first_error("dot", {column({1, 2}), column({1, 2, 3})}), "dimension mismatch in 'dot': 2x1 and 3x1");
  EXPECT_EQ(first_error("diag", {constants(1, 2, {1, 2})}), "dimension mismatch in 'diag': expected a column vector, found 1x2");
  EXPECT_EQ(first_error("eye", {scalar(1.5)}), "'eye' needs constant positive integer sizes");
  EXPECT_EQ(first_error("eye", {scalar(1), scalar(2)}), "'eye' takes one size");
  EXPECT_EQ(first_error("zeros", {}), "'zeros' takes one or two sizes");
  EXPECT_EQ(first_error("sqr", {scalar(1)}), "unknown function 'sqr' (did you mean 'sqrt'?)");
}

TEST(Builtins, TheLanguageReferenceListsEveryOne) {
  std::ifstream in(std::string(OCPGEN_SOURCE_DIR) + "/docs/language.md");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::size_t begin = doc.find("- **Functions**");
  ASSERT_NE(begin, std::string::npos);
  const std::string functions = doc.substr(begin, doc.find("\n- **", begin + 1) - begin);
  for (const std::string& name : expr::builtin_names()) {
    const bool listed = functions.find("`" + name + " ") != std::string::npos || functions.find(" " + name + " ") != std::string::npos ||
                        functions.find("`" + name + "(") != std::string::npos || functions.find(" " + name + "`") != std::string::npos ||
                        functions.find(" " + name + "(") != std::string::npos;
    EXPECT_TRUE(listed) << name << " is not in docs/language.md's list of functions";
  }
}

}  // namespace
}  // namespace ocpgen::model
