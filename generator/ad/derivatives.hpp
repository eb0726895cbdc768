#pragma once
// Automatic differentiation on the expression graph. Every result is a set of new graph nodes
// built through the op table's partial derivatives, so results can be differentiated again,
// evaluated, and emitted. Structurally zero partials and seeds are skipped, never multiplied.
#include <vector>

#include "ad/sparsity.hpp"
#include "expr/graph.hpp"
#include "expr/matrix.hpp"

namespace ocpgen::ad {

using expr::Expr;

// Forward mode: J * seed, where J = d outputs / d inputs, inputs are variables, seed has one entry
// per input (any expressions, e.g. other variables).
std::vector<Expr> forward(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs,
                          const std::vector<Expr>& seed);
// Reverse mode: J^T * weights (weights: one per output).
std::vector<Expr> reverse(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs,
                          const std::vector<Expr>& weights);
std::vector<Expr> gradient(const Expr& output, const std::vector<Expr>& inputs);

// The Jacobian d outputs / d inputs (outputs.size() x inputs.size()) with only its structural
// nonzeros. Built by one sparse forward sweep (each node carries the derivatives with respect to
// the inputs it depends on) or by one reverse sweep per output row, whichever gives the fewer
// new operations (both are cheap to build; the graph keeps only what the emitter reaches).
SparseMatrix jacobian(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs);
Sparsity jacobian_sparsity(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs);

// Hessian of sum_i weights[i] outputs[i] with respect to inputs (symmetric, both triangles):
// reverse mode for the gradient, then the Jacobian of the gradient (forward over reverse).
SparseMatrix hessian(const std::vector<Expr>& outputs, const std::vector<Expr>& weights,
                     const std::vector<Expr>& inputs);
// The union over outputs of each output's Hessian pattern: whatever weights, the Hessian of the
// weighted sum has no nonzero outside it (the Ipopt reference's fixed structure).
Sparsity hessian_sparsity(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs);

// J * S for a sparse J (m x n) and S (n x k), dense or sparse: sums only over the structural
// nonzeros of both. The result is dense (m x k); its structural zeros are the literal 0.
expr::Matrix multiply(const SparseMatrix& J, const expr::Matrix& S);
SparseMatrix multiply(const SparseMatrix& J, const SparseMatrix& S);

}  // namespace ocpgen::ad
