#pragma once
// The best-escape NLP of best_escape.hpp as an Ipopt TNLP. Variables, in order: the states
// x_0..x_K (x_0 fixed at the reveal state by its bounds), the controls u_0..u_{K-1} and the
// epigraph variable s. Rows: the K shooting gaps F(x_k, u_k) - x_{k+1} = 0, then the K distance
// rows |p_{k+1} - c|^2 / R^2 - s >= 0. Objective: -s. The gaps' Jacobian blocks dF/d(x_k, u_k)
// are forward differences of the (smooth, fixed-step) RK4 map; the rest is exact.
#include <coin/IpTNLP.hpp>
#include <vector>

#include "best_escape.hpp"

namespace flight {

class EscapeNlp final : public Ipopt::TNLP {
 public:
  EscapeNlp(const EscapeProblem& problem, std::vector<State> x_guess, std::vector<Control> u_guess);

  // x_{k+1} = F(x_k, u_k): interval k's RK4 steps with u held.
  State step(const State& x, const Control& u, int k) const;

  // The final point: controls and sqrt(s).
  const std::vector<Control>& controls() const { return u_; }
  double ratio() const;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  static constexpr int nz = nx + nu;  // one block's columns: x_k then u_k
  int x_offset(int k) const { return k * nx; }
  int u_offset(int k) const { return (K_ + 1) * nx + k * nu; }
  int s_offset() const { return (K_ + 1) * nx + K_ * nu; }
  void unpack(const Ipopt::Number* w, State& x, Control& u, int k) const;

  EscapeProblem problem_;
  int K_;
  std::vector<State> x_;
  std::vector<Control> u_;
  double s_ = 0.0;
};

}  // namespace flight
