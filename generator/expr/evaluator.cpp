#include "expr/evaluator.hpp"

#include <stdexcept>

#include "expr/op_table.hpp"

namespace ocpgen::expr {
namespace {

const Graph* graph_of(const std::vector<Expr>& exprs) {
  for (const Expr& e : exprs)
    if (!e.is_literal()) return e.graph();
  return nullptr;
}

}  // namespace

std::vector<int> reachable_nodes(const std::vector<Expr>& outputs) {
  const Graph* g = graph_of(outputs);
  if (!g) return {};
  std::vector<char> needed(static_cast<std::size_t>(g->size()), 0);
  for (const Expr& e : outputs) {
    if (e.is_literal()) continue;
    if (e.graph() != g) throw std::invalid_argument("outputs of different graphs");
    needed[static_cast<std::size_t>(e.id())] = 1;
  }
  // Operands have smaller ids than their users, so one backward sweep marks everything needed.
  std::vector<int> order;
  for (int id = g->size() - 1; id >= 0; --id) {
    if (!needed[static_cast<std::size_t>(id)]) continue;
    const Node& n = g->node(id);
    for (int i = 0; i < arity(n.op); ++i) needed[static_cast<std::size_t>(n.args[i])] = 1;
  }
  for (int id = 0; id < g->size(); ++id)
    if (needed[static_cast<std::size_t>(id)]) order.push_back(id);
  return order;
}

Evaluator::Evaluator(std::vector<Expr> outputs, std::vector<Expr> inputs)
    : graph_(graph_of(outputs) ? graph_of(outputs) : graph_of(inputs)), outputs_(std::move(outputs)) {
  if (!graph_) return;
  graph_size_ = graph_->size();
  std::vector<char> is_input(static_cast<std::size_t>(graph_size_), 0);
  for (const Expr& v : inputs) {
    if (v.graph() != graph_ || !v.is_variable()) throw std::invalid_argument("Evaluator: inputs must be variables of the outputs' graph");
    input_ids_.push_back(v.id());
    is_input[static_cast<std::size_t>(v.id())] = 1;
  }
  for (int id : reachable_nodes(outputs_)) {
    const Node& n = graph_->node(id);
    if (n.op == Op::variable && !is_input[static_cast<std::size_t>(id)])
      throw std::invalid_argument("Evaluator: variable " + graph_->variable_name(static_cast<int>(n.value)) + " has no value");
    if (n.op != Op::variable) order_.push_back(id);
  }
}

std::vector<double> Evaluator::operator()(const std::vector<double>& values) const {
  if (values.size() != input_ids_.size()) throw std::invalid_argument("Evaluator: wrong number of values");
  std::vector<double> v(static_cast<std::size_t>(graph_size_), 0.0);
  for (std::size_t i = 0; i < input_ids_.size(); ++i) v[static_cast<std::size_t>(input_ids_[i])] = values[i];
  for (int id : order_) {
    const Node& n = graph_->node(id);
    if (n.op == Op::constant) {
      v[static_cast<std::size_t>(id)] = n.value;
      continue;
    }
    double a[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < arity(n.op); ++i) a[i] = v[static_cast<std::size_t>(n.args[i])];
    v[static_cast<std::size_t>(id)] = op_info(n.op).value(a[0], a[1], a[2]);
  }
  std::vector<double> out;
  out.reserve(outputs_.size());
  for (const Expr& e : outputs_) out.push_back(e.is_literal() ? e.constant_value() : v[static_cast<std::size_t>(e.id())]);
  return out;
}

std::vector<double> evaluate(const std::vector<Expr>& outputs, const std::vector<Expr>& inputs,
                             const std::vector<double>& values) {
  return Evaluator(outputs, inputs)(values);
}

OperationCount count_operations(const std::vector<Expr>& outputs) {
  OperationCount c;
  const Graph* g = graph_of(outputs);
  if (!g) return c;
  for (int id : reachable_nodes(outputs)) {
    const Op op = g->node(id).op;
    if (op == Op::constant) ++c.constants;
    else if (op == Op::variable) ++c.variables;
    else {
      ++c.nodes;
      c.flops += op_info(op).flops;
    }
  }
  return c;
}

}  // namespace ocpgen::expr
