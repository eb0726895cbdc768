#pragma once
// The syntax tree of a model file, as parsed: no names resolved, no shapes known yet.
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "model/diagnostics.hpp"

namespace ocpgen::model {

struct Node {
  enum class Kind {
    number,    // value
    name,      // text
    colon,     // ':' as an index: the whole row or column
    unary,     // text = "-"; args[0]
    binary,    // text = "+", "-", "*", "/", ".*", "./", "^"; args[0], args[1]
    call,      // text = function; args
    index,     // args[0] indexed by args[1..]
    columns,   // [a, b, c]: entries of a vector, or columns of a matrix
    stack,     // [a; b; c]: blocks stacked vertically
    relation,  // a <= b [<= c]: args, with ops[i] between args[i] and args[i+1]
  };
  Kind kind = Kind::number;
  std::string text;
  double value = 0.0;
  std::vector<Node> args;
  std::vector<std::string> ops;
  SourceLocation where;
};

struct Statement {
  enum class Kind { constant, parameter, state, control, let, der, cost, constraint, bound, loop, discretization };
  Kind kind = Kind::constant;
  SourceLocation where;      // the statement's first token
  std::string name;          // declared name; the state of `der`; the cost or constraint name; loop variable
  SourceLocation name_where;
  std::string comment;       // trailing comment (units)
  std::vector<Node> dims;    // param/state/control sizes: [n] or [rows, cols]
  std::optional<Node> value; // const/let/der value, param default, cost residual, constraint relation
  std::optional<Node> weight;                   // cost
  bool terminal = false;                        // cost, constraint: at node N instead of 0..N-1
  bool soft = false;                            // constraint
  std::optional<Node> backoff, l1, l2, when;    // constraint options
  std::optional<Node> from, to;                 // loop: from .. to (inclusive)
  std::vector<Statement> body;                  // loop
  std::vector<std::pair<std::string, Node>> settings;  // discretization: key = value
  std::vector<SourceLocation> setting_where;
};

struct Program {
  std::vector<Statement> statements;  // includes spliced in place
  // Names of statements dropped for a syntax error (what they declare, or the state of a `der`):
  // their uses are not reported again as unknown.
  std::set<std::string> unparsed_names;
  // False after any syntax or lexical error: a dropped statement might have been a `der` or a
  // declaration, so whole-model checks (every state has an ODE, a state exists) are skipped.
  bool complete = true;
};

}  // namespace ocpgen::model
