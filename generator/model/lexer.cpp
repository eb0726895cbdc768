#include "model/lexer.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace ocpgen::model {

namespace {

bool is_identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

class Lexer {
 public:
  Lexer(const std::string& file, const std::string& text, Diagnostics& diagnostics)
      : file_(file), text_(text), diagnostics_(diagnostics) {}

  std::vector<Token> run() {
    while (pos_ < text_.size() && !diagnostics_.too_many()) next();
    if (tokens_.empty() || tokens_.back().kind != TokenKind::newline) push(TokenKind::newline, here());
    push(TokenKind::end, here());
    return std::move(tokens_);
  }

 private:
  SourceLocation here() const { return {file_, line_, static_cast<int>(pos_ - line_start_) + 1}; }
  char peek(std::size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  void push(TokenKind kind, SourceLocation where, std::string text = "", double number = 0.0) {
    tokens_.push_back({kind, std::move(text), number, std::move(where)});
  }

  void next() {
    char c = peek();
    SourceLocation start = here();
    if (c == '\n') {
      ++pos_;
      // An unclosed bracket would swallow the rest of the file: a line that starts with a
      // statement keyword ends the statement anyway, so the parser reports it there and goes on.
      if (depth_ > 0 && next_line_starts_statement()) depth_ = 0;
      if (depth_ == 0 && !tokens_.empty() && tokens_.back().kind != TokenKind::newline)
        push(TokenKind::newline, start);
      ++line_;
      line_start_ = pos_;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      ++pos_;
    } else if (c == '#') {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) end = text_.size();
      std::string comment = text_.substr(pos_ + 1, end - pos_ - 1);
      pos_ = end;
      // A comment after a statement documents it (units): keep it on the statement's newline.
      if (depth_ == 0 && !tokens_.empty() && tokens_.back().kind != TokenKind::newline &&
          tokens_.back().where.line == start.line) {
        push(TokenKind::newline, start, trim(comment));
      }
    } else if (is_identifier_start(c)) {
      std::size_t begin = pos_;
      while (is_identifier_char(peek())) ++pos_;
      push(TokenKind::identifier, start, text_.substr(begin, pos_ - begin));
    } else if (is_digit(c) || (c == '.' && is_digit(peek(1)))) {
      number(start);
    } else if (c == '"') {
      string(start);
    } else {
      punctuation(start);
    }
  }

  bool next_line_starts_statement() const {
    static constexpr const char* starts[] = {"include", "const", "param", "state", "control", "let", "der", "cost",
                                             "terminal", "soft", "constraint", "bound", "for", "discretization"};
    std::size_t begin = pos_;
    while (begin < text_.size() && (text_[begin] == ' ' || text_[begin] == '\t')) ++begin;
    std::size_t end = begin;
    while (end < text_.size() && is_identifier_char(text_[end])) ++end;
    std::string_view word(text_.data() + begin, end - begin);
    for (const char* s : starts)
      if (word == s) return true;
    return false;
  }

  static std::string trim(const std::string& s) {
    std::size_t b = s.find_first_not_of(" \t\r");
    std::size_t e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
  }

  void number(const SourceLocation& start) {
    std::size_t begin = pos_;
    while (is_digit(peek())) ++pos_;
    if (peek() == '.' && is_digit(peek(1))) {  // "0..3" is 0, '..', 3
      ++pos_;
      while (is_digit(peek())) ++pos_;
    }
    if (peek() == 'e' || peek() == 'E') {
      std::size_t exponent = pos_ + 1;
      if (exponent < text_.size() && (text_[exponent] == '+' || text_[exponent] == '-')) ++exponent;
      if (exponent < text_.size() && is_digit(text_[exponent])) {
        pos_ = exponent;
        while (is_digit(peek())) ++pos_;
      }
    }
    std::string lexeme = text_.substr(begin, pos_ - begin);
    double value = std::strtod(lexeme.c_str(), nullptr);
    if (!std::isfinite(value))
      diagnostics_.error(start, fmt::format("number '{}' is not a finite double", lexeme));
    if (is_identifier_start(peek())) {
      std::size_t bad = pos_;
      while (is_identifier_char(peek())) ++pos_;
      diagnostics_.error(start, fmt::format("malformed number '{}{}'", lexeme, text_.substr(bad, pos_ - bad)));
    }
    push(TokenKind::number, start, lexeme, std::isfinite(value) ? value : 0.0);
  }

  void string(const SourceLocation& start) {
    std::size_t end = pos_ + 1;
    while (end < text_.size() && text_[end] != '"' && text_[end] != '\n') ++end;
    if (end >= text_.size() || text_[end] != '"') {
      diagnostics_.error(start, "unterminated string");
      pos_ = end;
      return;
    }
    push(TokenKind::string, start, text_.substr(pos_ + 1, end - pos_ - 1));
    pos_ = end + 1;
  }

  void punctuation(const SourceLocation& start) {
    struct Spelling {
      const char* text;
      TokenKind kind;
    };
    static constexpr Spelling spellings[] = {
        {"..", TokenKind::dotdot}, {".*", TokenKind::dot_star}, {"./", TokenKind::dot_slash},
        {"<=", TokenKind::less_equal}, {">=", TokenKind::greater_equal}, {"==", TokenKind::equal_equal},
        {"+", TokenKind::plus}, {"-", TokenKind::minus}, {"*", TokenKind::star}, {"/", TokenKind::slash},
        {"^", TokenKind::caret}, {"(", TokenKind::lparen}, {")", TokenKind::rparen},
        {"[", TokenKind::lbracket}, {"]", TokenKind::rbracket}, {"{", TokenKind::lbrace},
        {"}", TokenKind::rbrace}, {",", TokenKind::comma}, {";", TokenKind::semicolon},
        {":", TokenKind::colon}, {"=", TokenKind::assign}, {"<", TokenKind::less}, {">", TokenKind::greater},
    };
    for (const Spelling& s : spellings) {
      std::string_view spelling(s.text);
      if (text_.compare(pos_, spelling.size(), spelling) != 0) continue;
      pos_ += spelling.size();
      if (s.kind == TokenKind::lparen || s.kind == TokenKind::lbracket) ++depth_;
      if ((s.kind == TokenKind::rparen || s.kind == TokenKind::rbracket) && depth_ > 0) --depth_;
      push(s.kind, start, std::string(spelling));
      return;
    }
    auto byte = static_cast<unsigned char>(peek());
    diagnostics_.error(start, std::isprint(byte) ? fmt::format("unexpected character '{}'", peek())
                                                 : fmt::format("unexpected byte 0x{:02x}", byte));
    ++pos_;
  }

  const std::string& file_;
  const std::string& text_;
  Diagnostics& diagnostics_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
  int depth_ = 0;  // open ( and [: newlines inside them do not end a statement
};

}  // namespace

std::vector<Token> tokenize(const std::string& file, const std::string& text, Diagnostics& diagnostics) {
  return Lexer(file, text, diagnostics).run();
}

std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::identifier: return fmt::format("'{}'", token.text);
    case TokenKind::number: return fmt::format("number '{}'", token.text);
    case TokenKind::string: return fmt::format("string \"{}\"", token.text);
    case TokenKind::newline: return "end of line";
    case TokenKind::end: return "end of file";
    default: return fmt::format("'{}'", token.text);
  }
}

}  // namespace ocpgen::model
