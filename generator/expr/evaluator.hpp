#pragma once
// Numerical evaluation of expressions at a point, without compiling, and operation counts. Both
// visit only the nodes the outputs depend on, and evaluate each op through the op table.
#include <vector>

#include "expr/graph.hpp"

namespace ocpgen::expr {

// The outputs' values with `inputs[i]` (variables) set to `values[i]`. A variable the outputs need
// but `inputs` does not list throws std::invalid_argument. Literal outputs are returned as is.
std::vector<double> evaluate(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs,
                             const std::vector<double>& values);

// A precompiled evaluator for repeated evaluation at many points (Newton iterations, tests).
class Evaluator {
 public:
  Evaluator(std::vector<Expr> outputs, std::vector<Expr> inputs);
  std::vector<double> operator()(const std::vector<double>& values) const;

 private:
  const Graph* graph_ = nullptr;
  std::vector<int> order_;          // needed non-input nodes, topological
  std::vector<int> input_ids_;
  std::vector<Expr> outputs_;
  int graph_size_ = 0;
};

struct OperationCount {
  int nodes = 0;      // distinct nodes reachable from the outputs, excluding constants and variables
  int flops = 0;      // weighted by the op table's cost per op (+,-,* = 1, / = 4, sqrt = 8, ...)
  int constants = 0;
  int variables = 0;
};
OperationCount count_operations(const std::vector<Expr>& outputs);

// Node ids reachable from `outputs` (operands before users, ascending id = a topological order).
std::vector<int> reachable_nodes(const std::vector<Expr>& outputs);

}  // namespace ocpgen::expr
