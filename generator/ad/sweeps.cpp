// Forward and reverse sweeps over the reachable part of the graph (ids ascending = topological).
#include <stdexcept>

#include "ad/derivatives.hpp"
#include "expr/evaluator.hpp"
#include "expr/op_table.hpp"

namespace ocpgen::ad {
namespace {

using expr::Graph;
using expr::Node;

Graph* graph_of(const std::vector<Expr>& exprs) {
  for (const Expr& e : exprs)
    if (!e.is_literal()) return e.graph();
  return nullptr;
}

bool is_zero(const Expr& e) { return e.is_constant(0.0); }

void check_inputs(const std::vector<Expr>& inputs, const Graph* g) {
  for (const Expr& v : inputs)
    if (!v.is_variable() || v.graph() != g) throw std::invalid_argument("AD inputs must be variables of the outputs' graph");
}

}  // namespace

std::vector<Expr> forward(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs,
                          const std::vector<Expr>& seed) {
  if (seed.size() != inputs.size()) throw std::invalid_argument("forward: one seed per input");
  Graph* g = graph_of(outputs);
  std::vector<Expr> result(outputs.size(), Expr(0.0));
  if (!g) return result;
  check_inputs(inputs, g);
  std::vector<Expr> tangent(static_cast<std::size_t>(g->size()), Expr(0.0));
  for (std::size_t i = 0; i < inputs.size(); ++i) tangent[static_cast<std::size_t>(inputs[i].id())] = seed[i];
  for (int id : expr::reachable_nodes(outputs)) {
    const Node n = g->node(id);  // a copy: building partials appends to the node vector
    const auto& info = expr::op_info(n.op);
    if (info.arity == 0) continue;
    Expr args[3];
    for (int i = 0; i < info.arity; ++i) args[i] = g->expr(n.args[i]);
    Expr t(0.0);
    for (int i = 0; i < info.arity; ++i) {
      const Expr& ta = tangent[static_cast<std::size_t>(n.args[i])];
      if (is_zero(ta)) continue;
      const Expr d = info.partial(args, g->expr(id), i);
      if (!is_zero(d)) t = t + d * ta;
    }
    tangent[static_cast<std::size_t>(id)] = t;
  }
  for (std::size_t k = 0; k < outputs.size(); ++k)
    if (!outputs[k].is_literal()) result[k] = tangent[static_cast<std::size_t>(outputs[k].id())];
  return result;
}

std::vector<Expr> reverse(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs,
                          const std::vector<Expr>& weights) {
  if (weights.size() != outputs.size()) throw std::invalid_argument("reverse: one weight per output");
  Graph* g = graph_of(outputs);
  std::vector<Expr> result(inputs.size(), Expr(0.0));
  if (!g) return result;
  check_inputs(inputs, g);
  const std::vector<int> order = expr::reachable_nodes(outputs);
  std::vector<Expr> adjoint(static_cast<std::size_t>(g->size()), Expr(0.0));
  for (std::size_t k = 0; k < outputs.size(); ++k)
    if (!outputs[k].is_literal()) adjoint[static_cast<std::size_t>(outputs[k].id())] += weights[k];
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int id = *it;
    const Expr a = adjoint[static_cast<std::size_t>(id)];
    const Node n = g->node(id);
    const auto& info = expr::op_info(n.op);
    if (info.arity == 0 || is_zero(a)) continue;
    Expr args[3];
    for (int i = 0; i < info.arity; ++i) args[i] = g->expr(n.args[i]);
    for (int i = 0; i < info.arity; ++i) {
      const Expr d = info.partial(args, g->expr(id), i);
      if (!is_zero(d)) adjoint[static_cast<std::size_t>(n.args[i])] += a * d;
    }
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) result[i] = adjoint[static_cast<std::size_t>(inputs[i].id())];
  return result;
}

std::vector<Expr> gradient(const Expr& output, const std::vector<Expr>& inputs) {
  return reverse({output}, inputs, {Expr(1.0)});
}

}  // namespace ocpgen::ad
