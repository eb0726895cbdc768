// Sparse Jacobians and Hessians, and products J * S over structural nonzeros only.
#include <map>
#include <stdexcept>
#include <utility>

#include "ad/derivatives.hpp"
#include "expr/evaluator.hpp"
#include "expr/op_table.hpp"

namespace ocpgen::ad {
namespace {

using expr::Graph;
using expr::Node;

// Rows given as (column, value) lists, increasing columns: the compressed-column matrix.
SparseMatrix from_rows(int rows, int cols, const std::vector<std::vector<std::pair<int, Expr>>>& by_row) {
  expr::Matrix dense(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (const auto& [j, v] : by_row[static_cast<std::size_t>(i)]) dense(i, j) = v;
  return SparseMatrix::from_dense(dense);
}

// One forward sweep in which every node carries its sparse gradient (input index -> expression).
SparseMatrix jacobian_forward(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs) {
  const int m = static_cast<int>(outputs.size()), n = static_cast<int>(inputs.size());
  std::vector<std::vector<std::pair<int, Expr>>> rows(static_cast<std::size_t>(m));
  Graph* g = nullptr;
  for (const Expr& e : outputs)
    if (!e.is_literal()) g = e.graph();
  if (!g) return from_rows(m, n, rows);
  std::vector<std::map<int, Expr>> grad(static_cast<std::size_t>(g->size()));
  for (int j = 0; j < n; ++j) {
    if (!inputs[static_cast<std::size_t>(j)].is_variable() || inputs[static_cast<std::size_t>(j)].graph() != g)
      throw std::invalid_argument("jacobian: inputs must be variables of the outputs' graph");
    grad[static_cast<std::size_t>(inputs[static_cast<std::size_t>(j)].id())][j] = Expr(1.0);
  }
  for (int id : expr::reachable_nodes(outputs)) {
    const Node node = g->node(id);
    const auto& info = expr::op_info(node.op);
    if (info.arity == 0) continue;
    Expr args[3];
    for (int i = 0; i < info.arity; ++i) args[i] = g->expr(node.args[i]);
    std::map<int, Expr> sum;
    for (int i = 0; i < info.arity; ++i) {
      const auto& ga = grad[static_cast<std::size_t>(node.args[i])];
      if (ga.empty()) continue;
      const Expr d = info.partial(args, g->expr(id), i);
      if (d.is_constant(0.0)) continue;
      for (const auto& [j, v] : ga) {
        auto [it, inserted] = sum.try_emplace(j, d * v);
        if (!inserted) it->second = it->second + d * v;
      }
    }
    std::erase_if(sum, [](const auto& kv) { return kv.second.is_constant(0.0); });
    grad[static_cast<std::size_t>(id)] = std::move(sum);
  }
  for (int i = 0; i < m; ++i) {
    const Expr& e = outputs[static_cast<std::size_t>(i)];
    if (e.is_literal()) continue;
    for (const auto& [j, v] : grad[static_cast<std::size_t>(e.id())]) rows[static_cast<std::size_t>(i)].emplace_back(j, v);
  }
  return from_rows(m, n, rows);
}

// One reverse sweep per output row.
SparseMatrix jacobian_reverse(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs) {
  const int m = static_cast<int>(outputs.size()), n = static_cast<int>(inputs.size());
  std::vector<std::vector<std::pair<int, Expr>>> rows(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) {
    const std::vector<Expr> row = gradient(outputs[static_cast<std::size_t>(i)], inputs);
    for (int j = 0; j < n; ++j)
      if (!row[static_cast<std::size_t>(j)].is_constant(0.0)) rows[static_cast<std::size_t>(i)].emplace_back(j, row[static_cast<std::size_t>(j)]);
  }
  return from_rows(m, n, rows);
}

}  // namespace

SparseMatrix jacobian(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs) {
  SparseMatrix by_forward = jacobian_forward(outputs, inputs);
  SparseMatrix by_reverse = jacobian_reverse(outputs, inputs);
  const int forward_cost = expr::count_operations(by_forward.values).flops;
  const int reverse_cost = expr::count_operations(by_reverse.values).flops;
  return reverse_cost < forward_cost ? by_reverse : by_forward;
}

Sparsity jacobian_sparsity(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs) {
  return jacobian_forward(outputs, inputs).pattern;
}

SparseMatrix hessian(const std::vector<Expr>& outputs, const std::vector<Expr>& weights,
                     const std::vector<Expr>& inputs) {
  return jacobian(reverse(outputs, inputs, weights), inputs);
}

Sparsity hessian_sparsity(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs) {
  // The union of every output's own Hessian pattern, so no output's curvature can cancel against
  // another's (as it could in one weighted sum).
  const int n = static_cast<int>(inputs.size());
  expr::Matrix any(n, n);
  for (const Expr& f : outputs) {
    const SparseMatrix H = jacobian_forward(gradient(f, inputs), inputs);
    for (int j = 0; j < n; ++j)
      for (int k = H.pattern.col_start[static_cast<std::size_t>(j)]; k < H.pattern.col_start[static_cast<std::size_t>(j) + 1]; ++k)
        any(H.pattern.row[static_cast<std::size_t>(k)], j) = Expr(1.0);
  }
  return SparseMatrix::from_dense(any).pattern;
}

expr::Matrix multiply(const SparseMatrix& J, const expr::Matrix& S) {
  if (J.pattern.cols != S.rows()) throw std::invalid_argument("multiply: incompatible shapes");
  expr::Matrix r(J.pattern.rows, S.cols());
  for (int j = 0; j < J.pattern.cols; ++j)
    for (int k = J.pattern.col_start[static_cast<std::size_t>(j)]; k < J.pattern.col_start[static_cast<std::size_t>(j) + 1]; ++k) {
      const int i = J.pattern.row[static_cast<std::size_t>(k)];
      for (int c = 0; c < S.cols(); ++c)
        if (!S(j, c).is_constant(0.0)) r(i, c) = r(i, c) + J.values[static_cast<std::size_t>(k)] * S(j, c);
    }
  return r;
}

SparseMatrix multiply(const SparseMatrix& J, const SparseMatrix& S) {
  return SparseMatrix::from_dense(multiply(J, S.to_dense()));
}

}  // namespace ocpgen::ad
