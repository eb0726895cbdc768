#include <gtest/gtest.h>

#include "model/lexer.hpp"
#include "model/parser.hpp"

namespace ocpgen::model {
namespace {

Program parse(const std::string& text, Diagnostics& diagnostics) {
  SourceFiles files;
  files.add("t.ocp", text);
  return parse_text("t.ocp", files, diagnostics);
}

TEST(Lexer, NewlinesInsideBracketsDoNotEndAStatement) {
  Diagnostics d;
  std::vector<Token> tokens = tokenize("t", "a = [1,\n 2]\nb", d);
  int newlines = 0;
  for (const Token& t : tokens) newlines += t.kind == TokenKind::newline;
  EXPECT_EQ(newlines, 2);  // after ']' and after 'b'
  EXPECT_FALSE(d.has_errors());
}

TEST(Lexer, RangeIsNotADecimalPoint) {
  Diagnostics d;
  std::vector<Token> tokens = tokenize("t", "0..3", d);
  ASSERT_GE(tokens.size(), 3u);
  EXPECT_EQ(tokens[0].kind, TokenKind::number);
  EXPECT_EQ(tokens[1].kind, TokenKind::dotdot);
  EXPECT_EQ(tokens[2].number, 3.0);
}

TEST(Lexer, TrailingCommentBecomesTheStatementsComment) {
  Diagnostics d;
  Program p = parse("state v[3]   # m/s, velocity\n# a line of its own\nstate w\n", d);
  ASSERT_EQ(p.statements.size(), 2u);
  EXPECT_EQ(p.statements[0].comment, "m/s, velocity");
  EXPECT_EQ(p.statements[1].comment, "");
}

TEST(Lexer, LocationsAreOneBasedLineAndColumn) {
  Diagnostics d;
  std::vector<Token> tokens = tokenize("t", "a\n  bc", d);
  EXPECT_EQ(tokens[2].text, "bc");
  EXPECT_EQ(tokens[2].where.line, 2);
  EXPECT_EQ(tokens[2].where.column, 3);
}

TEST(Parser, PowerBindsTighterThanUnaryMinusAndIsRightAssociative) {
  Diagnostics d;
  Program p = parse("let a = -x^2^3\n", d);
  ASSERT_FALSE(d.has_errors());
  const Node& value = *p.statements[0].value;
  ASSERT_EQ(value.kind, Node::Kind::unary);
  const Node& power = value.args[0];
  ASSERT_EQ(power.text, "^");
  EXPECT_EQ(power.args[0].text, "x");
  EXPECT_EQ(power.args[1].text, "^");  // x^(2^3)
}

TEST(Parser, ProductsBindTighterThanSums) {
  Diagnostics d;
  Program p = parse("let a = 1 + 2 * 3 - 4\n", d);
  const Node& value = *p.statements[0].value;
  EXPECT_EQ(value.text, "-");
  EXPECT_EQ(value.args[0].text, "+");
  EXPECT_EQ(value.args[0].args[1].text, "*");
}

TEST(Parser, BracketsMakeColumnsOrStacks) {
  Diagnostics d;
  Program p = parse("let a = [x, y]\nlet b = [x; y]\n", d);
  EXPECT_EQ(p.statements[0].value->kind, Node::Kind::columns);
  EXPECT_EQ(p.statements[1].value->kind, Node::Kind::stack);
}

TEST(Parser, ConstraintWithOptions) {
  Diagnostics d;
  Program p = parse("terminal soft constraint c: 0 <= x <= 1 backoff 0.1 l1 2 l2 3 when f\n", d);
  ASSERT_FALSE(d.has_errors()) << d.all().front().message;
  const Statement& s = p.statements[0];
  EXPECT_EQ(s.kind, Statement::Kind::constraint);
  EXPECT_TRUE(s.terminal);
  EXPECT_TRUE(s.soft);
  EXPECT_EQ(s.value->kind, Node::Kind::relation);
  EXPECT_EQ(s.value->ops.size(), 2u);
  EXPECT_TRUE(s.backoff && s.l1 && s.l2 && s.when);
}

TEST(Parser, LoopAndDiscretizationBlocks) {
  Diagnostics d;
  Program p = parse("for j in 0 .. 2 {\n let a = j\n cost c = a weight 1\n}\n"
                    "discretization {\n horizon = 2\n integrator = rk4\n}\n", d);
  ASSERT_FALSE(d.has_errors());
  ASSERT_EQ(p.statements.size(), 2u);
  EXPECT_EQ(p.statements[0].body.size(), 2u);
  EXPECT_EQ(p.statements[1].settings.size(), 2u);
  EXPECT_EQ(p.statements[1].settings[1].second.text, "rk4");
}

TEST(Parser, IndexWithColon) {
  Diagnostics d;
  Program p = parse("let c = M[:, 2]\n", d);
  const Node& index = *p.statements[0].value;
  ASSERT_EQ(index.kind, Node::Kind::index);
  EXPECT_EQ(index.args[1].kind, Node::Kind::colon);
  EXPECT_EQ(index.args[2].value, 2.0);
}

TEST(Parser, ResumesAfterASyntaxErrorAndReportsTheNext) {
  Diagnostics d;
  Program p = parse("let a = (1 +\nlet b = 2\nlet c = * 3\nlet e = 4\n", d);
  EXPECT_EQ(d.error_count(), 2);
  // b and e still parse
  ASSERT_EQ(p.statements.size(), 2u);
  EXPECT_EQ(p.statements[0].name, "b");
  EXPECT_EQ(p.statements[1].name, "e");
}

TEST(Parser, ReservedWordsCannotNameSymbols) {
  Diagnostics d;
  parse("state weight\n", d);
  ASSERT_EQ(d.error_count(), 1);
  EXPECT_EQ(d.all()[0].message, "'weight' is a reserved word and cannot name a symbol");
  EXPECT_EQ(d.all()[0].where.column, 7);
}

}  // namespace
}  // namespace ocpgen::model
