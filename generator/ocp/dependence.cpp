#include "ocp/dependence.hpp"

#include <algorithm>

namespace ocpgen::ocp {

using expr::Expr;
using expr::Op;

DependenceAnalysis::DependenceAnalysis(const std::vector<Expr>& x, const std::vector<Expr>& u,
                                       const std::vector<Expr>& p) {
  auto mark = [&](const std::vector<Expr>& variables, std::uint8_t kind) {
    for (const Expr& v : variables) {
      if (v.is_literal()) continue;
      int index = static_cast<int>(v.graph()->node(v.id()).value);
      if (index >= static_cast<int>(kind_of_variable_.size())) kind_of_variable_.resize(static_cast<std::size_t>(index) + 1, 0);
      kind_of_variable_[static_cast<std::size_t>(index)] = kind;
    }
  };
  mark(x, on_x);
  mark(u, on_u);
  mark(p, on_p);
}

void DependenceAnalysis::extend(const expr::Graph& graph) {
  for (int id = static_cast<int>(mask_.size()); id < graph.size(); ++id) {
    const expr::Node& n = graph.node(id);
    std::uint8_t mask = 0;
    std::uint8_t degree = 0;
    if (n.op == Op::variable) {
      auto index = static_cast<std::size_t>(n.value);
      mask = index < kind_of_variable_.size() ? kind_of_variable_[index] : 0;
      degree = (mask & (on_x | on_u)) ? 1 : 0;
    } else if (n.op != Op::constant) {
      std::uint8_t d[3] = {0, 0, 0};
      for (int i = 0; i < 3 && n.args[i] >= 0; ++i) {
        auto a = static_cast<std::size_t>(n.args[i]);
        mask |= mask_[a];
        d[i] = degree_[a];
      }
      switch (n.op) {
        case Op::add: case Op::sub: degree = std::max(d[0], d[1]); break;
        case Op::neg: degree = d[0]; break;
        case Op::mul: degree = static_cast<std::uint8_t>(std::min(2, d[0] + d[1])); break;
        case Op::div: degree = d[1] == 0 ? d[0] : 2; break;
        case Op::select: degree = d[0] == 0 ? std::max(d[1], d[2]) : 2; break;
        default: degree = (d[0] | d[1] | d[2]) ? 2 : 0; break;
      }
    }
    mask_.push_back(mask);
    degree_.push_back(degree);
  }
}

Dependence DependenceAnalysis::of(const std::vector<Expr>& outputs) {
  std::uint8_t mask = 0;
  for (const Expr& e : outputs) {
    if (e.is_literal()) continue;
    extend(*e.graph());
    mask |= mask_[static_cast<std::size_t>(e.id())];
  }
  return {(mask & on_x) != 0, (mask & on_u) != 0, (mask & on_p) != 0};
}

bool DependenceAnalysis::affine(const Expr& e) {
  if (e.is_literal()) return true;
  extend(*e.graph());
  return degree_[static_cast<std::size_t>(e.id())] <= 1;
}

}  // namespace ocpgen::ocp
