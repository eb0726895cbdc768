#pragma once
// The one table of operations (after CasADi's calculus.hpp): for every Op its value, the partial
// derivative of the result with respect to each operand as a graph expression, its C++ spelling and
// its cost. The evaluator, AD and the C++ emitter all read it, so they cannot disagree.
#include "expr/graph.hpp"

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
  // fmt format string over the operands' spellings {0}, {1}, {2}; every spelling is parenthesised
  // or a function call, so it can be substituted anywhere.
  const char* cpp;
};

const OpInfo& op_info(Op op);
inline int arity(Op op) { return op_info(op).arity; }

}  // namespace ocpgen::expr
