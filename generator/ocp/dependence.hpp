#pragma once
// Which kinds of variable (states, controls, parameters) an expression depends on, and whether it
// is affine in the decision variables (x, u). Structural: read off the graph, one pass per node,
// memoised, so asking about many rows costs one sweep of the graph.
#include <cstdint>
#include <vector>

#include "expr/graph.hpp"

namespace ocpgen::ocp {

struct Dependence {
  bool x = false, u = false, p = false;
  bool any() const { return x || u || p; }
};

class DependenceAnalysis {
 public:
  DependenceAnalysis(const std::vector<expr::Expr>& x, const std::vector<expr::Expr>& u,
                     const std::vector<expr::Expr>& p);

  Dependence of(const std::vector<expr::Expr>& outputs);
  Dependence of(const expr::Expr& e) { return of(std::vector<expr::Expr>{e}); }
  // Affine in (x, u) with coefficients that depend on parameters only (a linear constraint row).
  bool affine(const expr::Expr& e);

 private:
  void extend(const expr::Graph& graph);  // analyse nodes added since the last call
  enum : std::uint8_t { on_x = 1, on_u = 2, on_p = 4 };

  std::vector<std::uint8_t> kind_of_variable_;  // by variable index
  std::vector<std::uint8_t> mask_;              // by node id
  std::vector<std::uint8_t> degree_;            // in (x, u): 0 constant, 1 affine, 2 nonlinear
};

}  // namespace ocpgen::ocp
