// One test per kind of model error: each asserts the location and the message.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "model_text.hpp"

namespace ocpgen::model {
namespace {

using testing::load_text;
using testing::minimal_model;

// The model must fail, and its first error must be at line:column with this message.
void expect_first_error(const std::string& text, int line, int column, const std::string& message) {
  auto l = load_text(text);
  ASSERT_FALSE(l.problem) << "the model was accepted";
  ASSERT_TRUE(l.diagnostics.has_errors());
  const Diagnostic& first = l.diagnostics.all().front();
  EXPECT_EQ(first.where.file, "test.ocp");
  EXPECT_EQ(first.where.line, line) << l.report;
  EXPECT_EQ(first.where.column, column) << l.report;
  EXPECT_EQ(first.message, message) << l.report;
}

std::string with_model(const std::string& extra) { return std::string(minimal_model) + extra; }  // extra starts at line 4

TEST(Errors, RenderedLikeACompilerWithLineAndCaret) {
  auto l = load_text(with_model("let alpha = 1\nlet y =  alpah + x\n"));
  EXPECT_EQ(l.report,
            "test.ocp:5:10: error: unknown symbol 'alpah' (did you mean 'alpha'?)\n"
            "  let y =  alpah + x\n"
            "           ^\n");
}

TEST(Errors, SyntaxError) { expect_first_error(with_model("let a = 1 +* 2\n"), 4, 12, "expected an expression, found '*'"); }

TEST(Errors, SyntaxErrorMissingClosingParenthesis) {
  expect_first_error(with_model("let a = (1 + 2\nlet b = 3\n"), 4, 15, "expected ')', found end of line");
}

TEST(Errors, UnknownStatement) {
  expect_first_error(with_model("minimize x\n"), 4, 1,
                     "expected a statement (const, param, state, control, let, der, cost, constraint, bound, for, "
                     "discretization, include), found 'minimize'");
}

TEST(Errors, MisspeltKeywordWithSuggestion) {
  expect_first_error(with_model("constrant c: x <= 1\n"), 4, 1,
                     "expected a statement (const, param, state, control, let, der, cost, constraint, bound, for, "
                     "discretization, include), found 'constrant' (did you mean 'constraint'?)");
  expect_first_error(with_model("terminal cots c = x weight 1\n"), 4, 10,
                     "expected a statement (const, param, state, control, let, der, cost, constraint, bound, for, "
                     "discretization, include), found 'cots' (did you mean 'cost'?)");
}

TEST(Errors, BuiltInNamesCannotBeRedefinedByAnyKindOfStatement) {
  // Found by the fuzzer: a let or param named pi reached the lowering without a declaration.
  struct Case {
    const char* statement;
    int column;
    const char* name;
  };
  for (const Case& c : {Case{"let pi = 1", 5, "pi"}, Case{"param pi = 1", 7, "pi"}, Case{"const dt = 1", 7, "dt"},
                        Case{"state dt", 7, "dt"}, Case{"control pi", 9, "pi"}})
    expect_first_error(with_model(std::string(c.statement) + "\n"), 4, c.column,
                       fmt::format("'{}' is built in and cannot be redefined", c.name));
}

TEST(Errors, UnknownSymbolWithSuggestion) {
  expect_first_error(with_model("cost c = xx weight 1\n"), 4, 10, "unknown symbol 'xx' (did you mean 'x'?)");
}

TEST(Errors, UnknownFunctionWithSuggestion) {
  expect_first_error(with_model("let a = nrom(x)\n"), 4, 9, "unknown function 'nrom' (did you mean 'norm'?)");
}

TEST(Errors, DuplicateName) {
  auto l = load_text(with_model("param x = 1\n"));
  ASSERT_FALSE(l.problem);
  EXPECT_EQ(l.diagnostics.all()[0].message, "duplicate definition of 'x'");
  EXPECT_EQ(l.diagnostics.all()[0].where.line, 4);
  EXPECT_EQ(l.diagnostics.all()[0].where.column, 7);
  // and a note pointing at the first definition
  ASSERT_GE(l.diagnostics.all().size(), 2u);
  EXPECT_EQ(l.diagnostics.all()[1].severity, Severity::note);
  EXPECT_EQ(l.diagnostics.all()[1].where.line, 1);
}

TEST(Errors, DimensionMismatchNamesBothShapes) {
  expect_first_error(with_model("let a = [1, 2, 3] + [1, 2]\n"), 4, 19, "dimension mismatch in '+': 3x1 and 2x1");
}

TEST(Errors, DimensionMismatchInProduct) {
  expect_first_error(with_model("let a = [1, 2, 3] * [1, 2, 3]\n"), 4, 19,
                     "dimension mismatch in '*': 3x1 and 3x1 (inner dimensions 1 and 3; use .* for an entrywise product)");
}

TEST(Errors, DimensionMismatchInOde) {
  expect_first_error("state x[2]\ncontrol u\nder x = [u, u, u]\n", 3, 9,
                     "dimension mismatch in 'der x': the state is 2x1, the right-hand side is 3x1");
}

TEST(Errors, StateWithoutOde) {
  expect_first_error("state x\nstate y\ncontrol u\nder x = u\n", 2, 7, "state 'y' has no ODE (add 'der y = ...')");
}

TEST(Errors, StateWithTwoOdes) {
  expect_first_error(with_model("der x = 2 * u\n"), 4, 5, "second ODE for state 'x'");
}

TEST(Errors, UseBeforeDefinition) {
  auto l = load_text(with_model("const a = b + 1\nconst b = 2\n"));
  ASSERT_FALSE(l.problem);
  EXPECT_EQ(l.diagnostics.all()[0].message, "constant 'b' is used before its definition");
  EXPECT_EQ(l.diagnostics.all()[0].where.line, 4);
  EXPECT_EQ(l.diagnostics.all()[0].where.column, 11);
  EXPECT_EQ(l.diagnostics.all()[1].message, "'b' is defined here");
}

TEST(Errors, CycleAmongLets) {
  expect_first_error(with_model("let a = b + x\nlet b = c\nlet c = 2 * a\n"), 6, 13,
                     "cycle among let definitions: a -> b -> c -> a");
}

TEST(Errors, NonFiniteConstant) {
  expect_first_error(with_model("const big = 1e400\n"), 4, 13, "number '1e400' is not a finite double");
}

TEST(Errors, NonFiniteConstantFromArithmetic) {
  expect_first_error(with_model("const big = 1e300 * 1e300\n"), 4, 19,
                     "expression evaluates to a non-finite constant (inf)");
}

TEST(Errors, DivisionByConstantZero) {
  expect_first_error(with_model("const z = 1 - 1\nlet a = x / z\n"), 5, 11, "division by a constant zero");
}

TEST(Errors, EmptyModel) {
  expect_first_error("# nothing but a comment\n", 1, 1,
                     "empty model: no state declared (a model needs 'state' and 'der' statements)");
}

TEST(Errors, ConstantThatIsNotConstant) {
  expect_first_error(with_model("const c = 2 * x\n"), 4, 13,
                     "the value of constant 'c' is not constant (use 'let' for an expression of states, controls or "
                     "parameters)");
}

TEST(Errors, BoundOfAnExpression) {
  expect_first_error(with_model("bound 0 <= x + u <= 1\n"), 4, 9,
                     "a bound applies to states or controls (or their entries); use 'constraint' for an expression");
}

TEST(Errors, WeightDependingOnStates) {
  expect_first_error(with_model("cost c = u weight x\n"), 4, 19,
                     "the weight of cost 'c' must depend on parameters only, but depends on states");
}

TEST(Errors, TerminalCostOnControls) {
  expect_first_error(with_model("terminal cost c = u weight 1\n"), 4, 19, "terminal cost 'c' depends on controls");
}

TEST(Errors, SoftConstraintWithoutWeight) {
  expect_first_error(with_model("soft constraint c: x <= 1\n"), 4, 1, "soft constraint 'c' needs a slack weight (l1 or l2)");
}

TEST(Errors, IndexOutOfRange) {
  expect_first_error("state x[2]\ncontrol u\nder x = [u, x[2]]\n", 3, 15, "an index must be an integer in 0..1, found 2");
}

TEST(Errors, SeveralErrorsInOneRun) {
  auto l = load_text("state x\nstate y\ncontrol u\nder x = uu\nlet a = [1, 2] + [1, 2, 3]\nconst c = 1 / 0\n");
  ASSERT_FALSE(l.problem);
  std::vector<std::string> messages;
  for (const Diagnostic& d : l.diagnostics.all())
    if (d.severity == Severity::error) messages.push_back(d.message);
  ASSERT_EQ(messages.size(), 4u) << l.report;
  // In line order, though the missing ODE (line 2) is found last.
  EXPECT_EQ(messages[0], "state 'y' has no ODE (add 'der y = ...')");
  EXPECT_EQ(messages[1], "unknown symbol 'uu' (did you mean 'u'?)");
  EXPECT_EQ(messages[2], "dimension mismatch in '+': 2x1 and 3x1");
  EXPECT_EQ(messages[3], "division by a constant zero");
}

TEST(Errors, SeveralSyntaxErrorsInOneRun) {
  auto l = load_text("state x\nlet a = )\nlet b = 1 2\nlet c = [1, 2; 3]\n");
  EXPECT_EQ(l.diagnostics.error_count(), 3) << l.report;
}

TEST(Errors, ASyntaxErrorDoesNotHideSemanticErrorsOfOtherStatements) {
  // Line 4 is broken; lines 5 and 7 have semantic errors; line 6 uses the broken 'a', which is not
  // reported again as unknown.
  auto l = load_text(with_model("let a = (1 +\nlet b = zz\nlet c = a + 1\nconst d = 1 / 0\n"));
  ASSERT_FALSE(l.problem);
  std::vector<std::string> located;
  for (const Diagnostic& d : l.diagnostics.all())
    located.push_back(fmt::format("{}:{}: {}", d.where.line, d.where.column, d.message));
  EXPECT_EQ(located, (std::vector<std::string>{"4:13: expected an expression, found end of line",
                                               "5:9: unknown symbol 'zz'", "7:13: division by a constant zero"}))
      << l.report;
}

}  // namespace
}  // namespace ocpgen::model
