#include "expr/graph.hpp"

#include <fmt/format.h>

#include <bit>
#include <optional>
#include <stdexcept>
#include <utility>

#include "expr/op_table.hpp"

namespace ocpgen::expr {

Op Expr::op() const { return graph_ ? graph_->node(id_).op : Op::constant; }

double Expr::constant_value() const {
  if (!graph_) return literal_;
  const Node& n = graph_->node(id_);
  if (n.op != Op::constant) throw std::logic_error("constant_value() of a non-constant expression");
  return n.value;
}

Expr Expr::operand(int i) const {
  if (!graph_ || i < 0 || i >= arity(op())) throw std::out_of_range("Expr::operand");
  return Expr(graph_, graph_->node(id_).args[i]);
}

std::size_t Graph::KeyHash::operator()(const Key& k) const noexcept {
  std::uint64_t h = static_cast<std::uint64_t>(k.op) * 0x9E3779B97F4A7C15ull;
  for (std::uint64_t v : {static_cast<std::uint64_t>(k.a), static_cast<std::uint64_t>(k.b),
                          static_cast<std::uint64_t>(k.c), k.bits}) {
    h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  }
  return static_cast<std::size_t>(h);
}

void Graph::check_room() const {
  if (size() >= node_limit_)
    throw LimitExceeded(fmt::format("the expression graph would grow past its limit of {} nodes", node_limit_));
}

Expr Graph::variable(std::string name) {
  check_room();
  Node n;
  n.op = Op::variable;
  n.value = static_cast<double>(variables_.size());
  nodes_.push_back(n);
  variables_.push_back(size() - 1);
  variable_names_.push_back(name);
  names_.emplace(size() - 1, std::move(name));
  return Expr(this, size() - 1);
}

Expr Graph::intern(const Node& n) {
  const Key key{n.op, n.args[0], n.args[1], n.args[2],
                n.op == Op::constant ? std::bit_cast<std::uint64_t>(n.value) : 0u};
  const auto [it, inserted] = index_.try_emplace(key, size());
  if (inserted) {
    if (size() >= node_limit_) {
      index_.erase(it);
      check_room();
    }
    nodes_.push_back(n);
  }
  return Expr(this, it->second);
}

Expr Graph::constant(double value) {
  Node n;
  n.value = value;
  return intern(n);
}

Expr Graph::adopt(Expr e) {
  if (e.is_literal()) return constant(e.constant_value());
  if (e.graph() != this) throw std::invalid_argument("expression of another graph");
  return e;
}

void Graph::set_name(Expr e, std::string name) {
  if (e.is_literal() || e.graph() != this) return;
  names_.try_emplace(e.id(), std::move(name));
}

const std::string* Graph::name_of(int id) const {
  const auto it = names_.find(id);
  return it == names_.end() ? nullptr : &it->second;
}

Expr Graph::make(Op op, Expr a, Expr b, Expr c) {
  const OpInfo& info = op_info(op);
  if (info.arity == 0) throw std::invalid_argument("make() builds operations; use constant() or variable()");
  const Expr args[3] = {a, b, c};
  bool all_constant = true;
  for (int i = 0; i < info.arity; ++i) {
    if (!args[i].is_literal() && args[i].graph() != this) throw std::invalid_argument("expression of another graph");
    all_constant = all_constant && args[i].is_constant();
  }
  if (all_constant) {
    double v[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < info.arity; ++i) v[i] = args[i].constant_value();
    return constant(info.value(v[0], v[1], v[2]));
  }
  // Literals stay literals through the rewrites, so a literal that is simplified away (x * 1)
  // never becomes a node; adopt() turns whatever survives into nodes.
  return adopt(simplify(op, args[0], args[1], args[2]));
}

namespace {

bool is_neg(const Expr& e) { return e.op() == Op::neg; }

}  // namespace

// Local rewrites; operands are nodes of this graph or literals, not all constant. Each rewrite returns an
// existing operand or calls make() on strictly smaller terms, so rewriting terminates.
Expr Graph::simplify(Op op, Expr a, Expr b, Expr c) {
  // The two rewriters handle disjoint ops, so trying one after the other keeps every rule's order.
  if (std::optional<Expr> r = rewrite_arithmetic(op, a, b)) return *r;
  if (std::optional<Expr> r = rewrite_other(op, a, b, c)) return *r;
  return intern_operands(op, a, b, c);
}

// The rewrites of +, -, * and /; nullopt where none applies.
std::optional<Expr> Graph::rewrite_arithmetic(Op op, Expr a, Expr b) {
  switch (op) {
    case Op::add:
      if (a.is_constant(0.0)) return b;
      if (b.is_constant(0.0)) return a;
      if (is_neg(b)) return make(Op::sub, a, b.operand(0));
      if (is_neg(a)) return make(Op::sub, b, a.operand(0));
      break;
    case Op::sub:
      if (b.is_constant(0.0)) return a;
      if (a.is_constant(0.0)) return make(Op::neg, b);
      if (same(a, b)) return Expr(0.0);
      if (is_neg(b)) return make(Op::add, a, b.operand(0));
      break;
    case Op::mul:
      if (a.is_constant(0.0) || b.is_constant(0.0)) return constant(0.0);
      if (a.is_constant(1.0)) return b;
      if (b.is_constant(1.0)) return a;
      if (a.is_constant(-1.0)) return make(Op::neg, b);
      if (b.is_constant(-1.0)) return make(Op::neg, a);
      if (is_neg(a) && is_neg(b)) return make(Op::mul, a.operand(0), b.operand(0));
      return rewrite_flag_product(a, b);
    case Op::div:
      if (b.is_constant(1.0)) return a;
      if (b.is_constant(-1.0)) return make(Op::neg, a);
      if (a.is_constant(0.0)) return constant(0.0);
      break;
    default:
      break;
  }
  return std::nullopt;
}

// other * select(c, 1, 0) = select(c, other, 0): keeps NaN of an inactive branch out.
std::optional<Expr> Graph::rewrite_flag_product(Expr a, Expr b) {
  for (const auto& [flag, other] : {std::pair{a, b}, std::pair{b, a}}) {
    if (flag.op() == Op::select && flag.operand(1).is_constant() && flag.operand(2).is_constant()) {
      const double t = flag.operand(1).constant_value(), f = flag.operand(2).constant_value();
      if ((t == 0.0 || t == 1.0) && (f == 0.0 || f == 1.0)) {
        return make(Op::select, flag.operand(0), t == 1.0 ? other : Expr(0.0), f == 1.0 ? other : Expr(0.0));
      }
    }
  }
  return std::nullopt;
}

// The rewrites of the remaining ops (neg, pow, abs, min, max, comparisons, select); nullopt where none applies.
std::optional<Expr> Graph::rewrite_other(Op op, Expr a, Expr b, Expr c) {
  switch (op) {
    case Op::neg:
      if (is_neg(a)) return a.operand(0);
      if (a.op() == Op::sub) return make(Op::sub, a.operand(1), a.operand(0));
      break;
    case Op::pow:
      if (b.is_constant(1.0)) return a;
      if (b.is_constant(0.0)) return constant(1.0);
      break;
    case Op::abs:
      if (a.op() == Op::abs) return a;
      if (is_neg(a)) return make(Op::abs, a.operand(0));
      break;
    case Op::min:
    case Op::max:
      if (same(a, b)) return a;
      break;
    case Op::lt:
      if (same(a, b)) return constant(0.0);
      break;
    case Op::le:
    case Op::eq:
      if (same(a, b)) return constant(1.0);
      break;
    case Op::select:
      if (a.is_constant()) return a.constant_value() != 0.0 ? b : c;
      if (same(b, c)) return b;
      break;
    default:
      break;
  }
  return std::nullopt;
}

// The node for an expression no rewrite applies to, with commutative operands in a canonical order.
Expr Graph::intern_operands(Op op, Expr a, Expr b, Expr c) {
  Expr operands[3] = {adopt(a), arity(op) > 1 ? adopt(b) : b, arity(op) > 2 ? adopt(c) : c};
  if (op_info(op).commutative && operands[1].id() < operands[0].id()) std::swap(operands[0], operands[1]);
  Node n;
  n.op = op;
  for (int i = 0; i < arity(op); ++i) n.args[i] = operands[i].id();
  return intern(n);
}

}  // namespace ocpgen::expr
