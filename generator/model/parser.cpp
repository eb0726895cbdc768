#include "model/parser.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <stdexcept>

#include "model/cpp_names.hpp"
#include "model/lexer.hpp"

namespace ocpgen::model {

bool is_reserved(const std::string& word) {
  static const std::array<const char*, 20> words = {
      "include", "const", "param", "state", "control", "let", "der", "cost", "terminal", "soft",
      "constraint", "bound", "for", "in", "discretization", "weight", "backoff", "l1", "l2", "when"};
  return std::any_of(words.begin(), words.end(), [&](const char* w) { return word == w; });
}

namespace {

struct SyntaxError {};  // thrown after the error is reported; the statement loop resynchronises

// Text given directly (not read from a file) is held to the same size limit; a NUL byte means a
// binary file, which would otherwise give one error per garbage byte.
bool acceptable_text(const std::string& path, const std::string& text, Diagnostics& diagnostics) {
  if (text.size() > max_file_bytes) {
    diagnostics.error({path, 0, 0}, fmt::format("the model is {} bytes, more than the limit of {}", text.size(),
                                                max_file_bytes));
    return false;
  }
  std::size_t nul = text.find('\0');
  if (nul == std::string::npos) return true;
  std::size_t line_start = text.rfind('\n', nul);
  line_start = line_start == std::string::npos ? 0 : line_start + 1;
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n'));
  diagnostics.error({path, line, static_cast<int>(nul - line_start) + 1},
                    "NUL byte in the model (a binary file?): a model file is text");
  return false;
}

// The words that start a statement, for "did you mean" on a misspelt one.
const std::vector<std::string> statement_words = {"include", "const", "param", "state", "control",
                                                  "let", "der", "cost", "terminal", "soft",
                                                  "constraint", "bound", "for", "discretization"};

class Parser {
 public:
  Parser(std::vector<Token> tokens, SourceFiles& files, Diagnostics& diagnostics,
         std::vector<std::string>& include_stack)
      : tokens_(std::move(tokens)), files_(files), diagnostics_(diagnostics), include_stack_(include_stack) {}

  std::vector<Statement> statements(bool in_block) {
    std::vector<Statement> out;
    while (!diagnostics_.too_many()) {
      if (at(TokenKind::newline)) {
        ++pos_;
        continue;
      }
      if (at(TokenKind::end)) {
        if (in_block) error(peek(), "expected '}' before end of file");
        break;
      }
      if (in_block && at(TokenKind::rbrace)) break;
      statement_name_.clear();
      try {
        statement(out);
      } catch (const SyntaxError&) {
        if (!statement_name_.empty()) unparsed_.insert(statement_name_);
        synchronise();
      }
    }
    return out;
  }

 private:
  const Token& peek(std::size_t ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  bool at(TokenKind kind) const { return peek().kind == kind; }
  bool at_word(const char* word) const { return at(TokenKind::identifier) && peek().text == word; }
  const Token& take() {
    const Token& t = peek();
    if (pos_ + 1 < tokens_.size()) ++pos_;
    return t;
  }
  [[noreturn]] void error(const Token& at, const std::string& message) {
    diagnostics_.error(at.where, message);
    throw SyntaxError{};
  }
  const Token& expect(TokenKind kind, const char* what) {
    if (!at(kind)) error(peek(), fmt::format("expected {}, found {}", what, describe(peek())));
    return take();
  }
  void expect_word(const char* word) {
    if (!at_word(word)) error(peek(), fmt::format("expected '{}', found {}", word, describe(peek())));
    take();
  }
  // Skips the rest of a bad statement: to the end of its line (a '{' block is skipped whole).
  void synchronise() {
    const std::size_t start = pos_;
    int braces = 0;
    while (!at(TokenKind::end)) {
      if (at(TokenKind::lbrace)) ++braces;
      if (at(TokenKind::rbrace)) {
        if (braces == 0) {
          if (pos_ == start) take();  // a stray '}' at top level: skip it, or we would stop here forever
          return;
        }
        --braces;
      }
      if (at(TokenKind::newline) && braces == 0) {
        take();
        return;
      }
      take();
    }
  }
  // The end of a statement: a newline (its comment is the statement's), or a '}' / end of file.
  std::string end_of_statement() {
    if (at(TokenKind::newline)) return take().text;
    if (at(TokenKind::rbrace) || at(TokenKind::end)) return "";
    error(peek(), fmt::format("expected end of line, found {}", describe(peek())));
  }
  const Token& declared_name() {
    const Token& name = expect(TokenKind::identifier, "a name");
    if (is_reserved(name.text)) {
      diagnostics_.error(name.where, fmt::format("'{}' is a reserved word and cannot name a symbol", name.text));
      throw SyntaxError{};
    }
    return name;
  }

  void statement(std::vector<Statement>& out) {
    const Token& first = peek();
    if (!at(TokenKind::identifier)) error(first, fmt::format("expected a statement, found {}", describe(first)));
    const std::string word = first.text;
    if (word == "include") return include(out);
    if (word == "for") return loop(out);
    if (word == "discretization") return discretization(out);
    Statement s;
    s.where = first.where;
    if (word == "const" || word == "let" || word == "der") {
      definition(s, word);
    } else if (word == "param" || word == "state" || word == "control") {
      declaration(s, word);
    } else if (word == "bound") {
      take();
      s.kind = Statement::Kind::bound;
      s.value = expression();
    } else {
      cost_or_constraint(s);
    }
    s.comment = end_of_statement();
    out.push_back(std::move(s));
  }
  // const, let and der: a name (der's names a state), '=' and the value.
  void definition(Statement& s, const std::string& word) {
    take();
    s.kind = word == "const" ? Statement::Kind::constant
             : word == "let" ? Statement::Kind::let
                             : Statement::Kind::der;
    named(s, word != "der");
    expect(TokenKind::assign, "'='");
    s.value = expression();
  }
  // param, state and control: a name, optional dimensions and, for a parameter, its default.
  void declaration(Statement& s, const std::string& word) {
    take();
    s.kind = word == "param" ? Statement::Kind::parameter
             : word == "state" ? Statement::Kind::state
                               : Statement::Kind::control;
    named(s, true);
    if (at(TokenKind::lbracket)) dims(s);
    if (s.kind == Statement::Kind::parameter) {
      expect(TokenKind::assign, "'=' and the parameter's default");
      s.value = expression();
    }
  }
  // [terminal] [soft] cost or constraint; any other word is reported here, with a "did you mean".
  void cost_or_constraint(Statement& s) {
    if (at_word("terminal")) {
      take();
      s.terminal = true;
    }
    if (at_word("soft")) {
      take();
      s.soft = true;
    }
    if (at_word("cost") && !s.soft) {
      take();
      s.kind = Statement::Kind::cost;
      named(s, true);
      expect(TokenKind::assign, "'='");
      s.value = expression();
      expect_word("weight");
      s.weight = expression();
    } else if (at_word("constraint")) {
      take();
      s.kind = Statement::Kind::constraint;
      named(s, true);
      expect(TokenKind::colon, "':'");
      s.value = expression();
      constraint_options(s);
    } else {
      std::string hint = at(TokenKind::identifier) ? closest_name(peek().text, statement_words) : "";
      error(peek(), fmt::format("expected a statement (const, param, state, control, let, der, cost, "
                                "constraint, bound, for, discretization, include), found {}{}",
                                describe(peek()), hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
    }
  }

  void named(Statement& s, bool declares) {
    const Token& name = declares ? declared_name() : expect(TokenKind::identifier, "a state name");
    if (std::optional<std::string> clash = declares ? cpp_name_clash(name.text, s.kind == Statement::Kind::parameter)
                                                    : std::nullopt) {
      // Reported without stopping the statement: the rest of it is still checked.
      diagnostics_.error(name.where, fmt::format("'{}' {}, so it cannot name a symbol in the generated C++ code",
                                                 name.text, *clash));
    }
    s.name = name.text;
    s.name_where = name.where;
    statement_name_ = name.text;
  }

  void dims(Statement& s) {
    take();
    s.dims.push_back(expression());
    if (at(TokenKind::comma)) {
      take();
      s.dims.push_back(expression());
    }
    expect(TokenKind::rbracket, "']'");
  }

  void constraint_options(Statement& s) {
    while (at(TokenKind::identifier)) {
      const Token& option = peek();
      std::optional<Node>* slot = option.text == "backoff" ? &s.backoff
                                  : option.text == "l1"    ? &s.l1
                                  : option.text == "l2"    ? &s.l2
                                  : option.text == "when"  ? &s.when
                                                           : nullptr;
      if (slot == nullptr) error(option, fmt::format("expected backoff, l1, l2 or when, found {}", describe(option)));
      if (slot->has_value()) error(option, fmt::format("'{}' given twice", option.text));
      take();
      *slot = expression();
    }
  }

  void loop(std::vector<Statement>& out) {
    Statement s;
    s.kind = Statement::Kind::loop;
    s.where = take().where;
    named(s, true);
    expect_word("in");
    s.from = expression();
    expect(TokenKind::dotdot, "'..'");
    s.to = expression();
    // Loops in loops recurse here (and in every later pass): bounded like expressions.
    if (loops_ >= max_nesting) error(peek(), fmt::format("loops nested deeper than {} levels", max_nesting));
    expect(TokenKind::lbrace, "'{'");
    {
      ++loops_;
      struct Close {
        int& loops;
        ~Close() { --loops; }
      } close{loops_};
      s.body = statements(true);
    }
    expect(TokenKind::rbrace, "'}'");
    s.comment = end_of_statement();
    out.push_back(std::move(s));
  }

  void discretization(std::vector<Statement>& out) {
    Statement s;
    s.kind = Statement::Kind::discretization;
    s.where = take().where;
    expect(TokenKind::lbrace, "'{'");
    while (!at(TokenKind::rbrace)) {
      if (at(TokenKind::newline)) {
        take();
        continue;
      }
      if (at(TokenKind::end)) error(peek(), "expected '}' before end of file");
      try {
        const Token& key = expect(TokenKind::identifier, "a setting name");
        expect(TokenKind::assign, "'='");
        s.settings.emplace_back(key.text, expression());
        s.setting_where.push_back(key.where);
        end_of_statement();
      } catch (const SyntaxError&) {
        synchronise();
      }
    }
    take();
    s.comment = end_of_statement();
    out.push_back(std::move(s));
  }

  void include(std::vector<Statement>& out) {
    const Token& keyword = take();
    const Token& file = expect(TokenKind::string, "a file name in quotes");
    end_of_statement();
    namespace fs = std::filesystem;
    fs::path including = fs::path(keyword.where.file).parent_path();
    std::string path = (including / file.text).lexically_normal().string();
    if (std::find(include_stack_.begin(), include_stack_.end(), path) != include_stack_.end()) {
      diagnostics_.error(file.where, fmt::format("'{}' includes itself", path));
      return;
    }
    if (include_stack_.size() >= static_cast<std::size_t>(max_include_depth)) {
      diagnostics_.error(file.where, fmt::format("includes nested deeper than {} files", max_include_depth));
      return;
    }
    try {
      files_.read(path);
    } catch (const UnreadableFile& e) {
      diagnostics_.error(file.where, fmt::format("cannot read included file '{}': {}", path, e.reason));
      return;
    }
    Program included = parse_text(path, files_, diagnostics_, include_stack_);
    for (Statement& s : included.statements) out.push_back(std::move(s));
    unparsed_.insert(included.unparsed_names.begin(), included.unparsed_names.end());
  }

 public:
  static Program parse_text(const std::string& path, SourceFiles& files, Diagnostics& diagnostics,
                            std::vector<std::string>& include_stack) {
    const std::string& text = files.read(path);
    if (!acceptable_text(path, text, diagnostics)) return {};
    include_stack.push_back(path);
    Parser parser(tokenize(path, text, diagnostics), files, diagnostics, include_stack);
    Program program{parser.statements(false), std::move(parser.unparsed_)};
    include_stack.pop_back();
    return program;
  }

 private:
  // ---- expressions, lowest precedence first ----
  struct Depth {
    Parser& p;
    explicit Depth(Parser& parser) : p(parser) {
      if (++p.depth_ > max_nesting) {
        --p.depth_;
        p.error(p.peek(), fmt::format("expression nested deeper than {} levels", max_nesting));
      }
    }
    ~Depth() { --p.depth_; }
    Depth(const Depth&) = delete;
    Depth& operator=(const Depth&) = delete;
  };

  static bool is_relation(TokenKind k) {
    return k == TokenKind::less || k == TokenKind::less_equal || k == TokenKind::greater ||
           k == TokenKind::greater_equal || k == TokenKind::equal_equal;
  }

  Node expression() {
    Node first = additive();
    if (!is_relation(peek().kind)) return first;
    Node relation;
    relation.kind = Node::Kind::relation;
    relation.where = peek().where;
    relation.args.push_back(std::move(first));
    while (is_relation(peek().kind)) {
      relation.ops.push_back(take().text);
      relation.args.push_back(additive());
    }
    return relation;
  }

  Node binary(std::string op, Node left, Node right, SourceLocation where) {
    Node n;
    n.kind = Node::Kind::binary;
    n.text = std::move(op);
    n.where = std::move(where);
    n.args.push_back(std::move(left));
    n.args.push_back(std::move(right));
    return n;
  }

  // A chain a + b + c ... nests to the left, so each link is one more level of the tree, as a
  // parenthesis is (every later pass recurses over the tree): the links count into the nesting of
  // everything parsed after them in the chain, and are given back when the chain ends.
  class Chain {
   public:
    explicit Chain(Parser& parser) : p_(parser) {}
    ~Chain() { p_.depth_ -= links_; }
    Chain(const Chain&) = delete;
    Chain& operator=(const Chain&) = delete;
    void link() {
      ++links_;
      if (++p_.depth_ > max_nesting)
        p_.error(p_.peek(), fmt::format("expression nested deeper than {} levels", max_nesting));
    }

   private:
    Parser& p_;
    int links_ = 0;
  };

  Node additive() {
    Node left = term();
    Chain chain(*this);
    while (at(TokenKind::plus) || at(TokenKind::minus)) {
      chain.link();
      const Token& op = take();
      left = binary(op.text, std::move(left), term(), op.where);
    }
    return left;
  }

  Node term() {
    Node left = unary();
    Chain chain(*this);
    while (at(TokenKind::star) || at(TokenKind::slash) || at(TokenKind::dot_star) || at(TokenKind::dot_slash)) {
      chain.link();
      const Token& op = take();
      left = binary(op.text, std::move(left), unary(), op.where);
    }
    return left;
  }

  Node unary() {
    Depth depth(*this);
    if (at(TokenKind::minus) || at(TokenKind::plus)) {
      const Token& op = take();
      Node operand = unary();
      if (op.kind == TokenKind::plus) return operand;
      Node n;
      n.kind = Node::Kind::unary;
      n.text = "-";
      n.where = op.where;
      n.args.push_back(std::move(operand));
      return n;
    }
    Node base = postfix();
    if (at(TokenKind::caret)) {  // right associative, binds tighter than unary minus: -x^2 = -(x^2)
      const Token& op = take();
      return binary("^", std::move(base), unary(), op.where);
    }
    return base;
  }

  Node postfix() {
    Node base = primary();
    while (at(TokenKind::lbracket)) {
      Node n;
      n.kind = Node::Kind::index;
      n.where = take().where;
      n.args.push_back(std::move(base));
      do {
        if (at(TokenKind::colon)) {
          Node all;
          all.kind = Node::Kind::colon;
          all.where = take().where;
          n.args.push_back(std::move(all));
        } else {
          n.args.push_back(expression());
        }
      } while (at(TokenKind::comma) && take().kind == TokenKind::comma);
      expect(TokenKind::rbracket, "']'");
      base = std::move(n);
    }
    return base;
  }

  Node primary() {
    Depth depth(*this);
    const Token& t = peek();
    Node n;
    n.where = t.where;
    switch (t.kind) {
      case TokenKind::number:
        take();
        n.kind = Node::Kind::number;
        n.value = t.number;
        n.text = t.text;
        return n;
      case TokenKind::identifier:
        take();
        n.text = t.text;
        if (!at(TokenKind::lparen)) {
          n.kind = Node::Kind::name;
          return n;
        }
        n.kind = Node::Kind::call;
        take();
        if (!at(TokenKind::rparen)) {
          n.args.push_back(expression());
          while (at(TokenKind::comma)) {
            take();
            n.args.push_back(expression());
          }
        }
        expect(TokenKind::rparen, "')'");
        return n;
      case TokenKind::lparen: {
        take();
        Node inner = expression();
        expect(TokenKind::rparen, "')'");
        return inner;
      }
      case TokenKind::lbracket: {
        take();
        n.args.push_back(expression());
        n.kind = at(TokenKind::semicolon) ? Node::Kind::stack : Node::Kind::columns;
        TokenKind separator = n.kind == Node::Kind::stack ? TokenKind::semicolon : TokenKind::comma;
        while (at(TokenKind::comma) || at(TokenKind::semicolon)) {
          if (!at(separator)) error(peek(), "mixed ',' and ';' in one bracket: use [a, b] for columns, [a; b] to stack");
          take();
          n.args.push_back(expression());
        }
        expect(TokenKind::rbracket, "']'");
        return n;
      }
      default:
        error(t, fmt::format("expected an expression, found {}", describe(t)));
    }
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  int loops_ = 0;                    // loop bodies open around the current statement
  std::string statement_name_;       // the name the statement being parsed declares (or its der's state)
  std::set<std::string> unparsed_;   // Program::unparsed_names
  SourceFiles& files_;
  Diagnostics& diagnostics_;
  std::vector<std::string>& include_stack_;
};

}  // namespace

Program parse_text(const std::string& path, SourceFiles& files, Diagnostics& diagnostics) {
  std::vector<std::string> include_stack;
  const int errors_before = diagnostics.error_count();
  Program program = Parser::parse_text(path, files, diagnostics, include_stack);
  program.complete = diagnostics.error_count() == errors_before;
  return program;
}

Program parse_file(const std::string& path, SourceFiles& files, Diagnostics& diagnostics) {
  try {
    files.read(path);
  } catch (const UnreadableFile& e) {
    diagnostics.error({path, 0, 0}, e.what());
    Program nothing;
    nothing.complete = false;
    return nothing;
  }
  return parse_text(path, files, diagnostics);
}

}  // namespace ocpgen::model
