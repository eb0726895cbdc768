#pragma once
// The one table of operations (after CasADi's calculus.hpp): for every Op its value, the partial
// derivative of the result with respect to each operand as a graph expression, its C++ spelling and
// its cost. The evaluator, AD and the C++ emitter all read it, so they cannot disagree.
// Beside it, the table of the model language's built-in functions, which build on those ops.
#include <string>
#include <string_view>
#include <vector>

#include "expr/graph.hpp"
#include "expr/matrix.hpp"

namespace ocpgen::expr {

struct OpInfo {
  const char* name;
  int arity;
  bool commutative;
  int flops;  // rough cost in multiplications, for operation counts
  double (*value)(double a, double b, double c);
  // d op(a,b,c) / d args[i], given the operands and the result node r. A literal 0 means
  // "structurally zero": AD then skips that operand.
  Expr (*partial)(const Expr* args, const Expr& r, int i);
  // fmt format string over the operands' spellings {0}, {1}, {2} and the scalar's literals one {3}
  // and zero {4}; every spelling is parenthesised or a function call, so it can be substituted
  // anywhere.
  const char* cpp;
};

const OpInfo& op_info(Op op);
inline int arity(Op op) { return op_info(op).arity; }

// The model language's built-in functions (docs/language.md), one entry each: how many arguments,
// which shapes they take, and what they compute. The model front end checks a call against its
// entry and builds the result through it, so adding a function is adding an entry.
enum class BuiltinKind {
  entrywise,  // on each entry of the arguments (a scalar argument spread over the others' shape)
  matrix,     // on whole matrices, with the shapes vector_rows and same_shape ask for
  sizes,      // a constant matrix from constant positive integer sizes
};

struct BuiltinInfo {
  static constexpr int any_shape = -2;
  static constexpr int any_length = -1;

  const char* name = "";
  int arguments = 0;  // exactly this many (sizes: one up to this many)
  BuiltinKind kind = BuiltinKind::entrywise;
  Expr (*entry)(const Expr* args) = nullptr;       // entrywise: one entry of the result
  Matrix (*matrix)(const Matrix* args) = nullptr;  // matrix: the result (a scalar as 1 x 1)
  Matrix (*sized)(int rows, int cols) = nullptr;   // sizes: cols is 1 when only rows is given
  int vector_rows = any_shape;  // matrix: each argument a column vector of this length
  bool same_shape = false;      // matrix: the arguments have one shape
  bool refuses_constant_zero = false;  // entrywise: a constant zero entry is an error (log)
};

// The entry for `name`, or nullptr.
const BuiltinInfo* builtin_info(std::string_view name);
// Every built-in's name in the table's order (for "did you mean" hints).
const std::vector<std::string>& builtin_names();

}  // namespace ocpgen::expr
