#pragma once
// Tokens of the model language (docs/language.md). A statement ends at a newline, except inside
// ( ) and [ ], so long vectors and calls continue over lines; braces do not join lines.
#include <string>
#include <vector>

#include "model/diagnostics.hpp"

namespace ocpgen::model {

enum class TokenKind {
  identifier, number, string, newline, end,
  plus, minus, star, slash, caret, dot_star, dot_slash,
  lparen, rparen, lbracket, rbracket, lbrace, rbrace,
  comma, semicolon, colon, assign, dotdot,
  less, less_equal, greater, greater_equal, equal_equal,
};

struct Token {
  TokenKind kind = TokenKind::end;
  std::string text;     // identifier or string contents; a newline's trailing comment (without '#')
  double number = 0.0;  // numbers only
  SourceLocation where;
};

// The tokens of one file, ending with `end`. Bad characters and malformed numbers are reported and
// skipped, so the parser still sees the rest.
std::vector<Token> tokenize(const std::string& file, const std::string& text, Diagnostics& diagnostics);

std::string describe(const Token& token);  // for "expected X, found Y" messages

}  // namespace ocpgen::model
