#pragma once
// nlp::Iterate<M>: the primal-dual point of the multiple-shooting NLP that every solver of this
// runtime moves: parameters p_k and states x_k for k = 0..N, controls u_k for k = 0..N-1, and the
// multipliers and slacks of the last accepted QP (QP sign conventions: qp/ocp_qp.hpp; x and u in
// it are that QP's step). The QP of an iteration is written in the step (dx, du) from this point,
// so a step of length alpha is point_along_step and the RTI's shift moves every stage one forward
// (Diehl, Bock, Schloeder 2005, sec. 4.2: the shifted initialisation).
#include <algorithm>
#include <array>
#include <cstddef>
#include <type_traits>

#include "ocpgen/model.hpp"
#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::nlp {

template <OcpModel M>
inline constexpr qp::Dims qp_dims{M::N, M::nx, M::nu, M::nbx, M::nbu, M::nh, M::nhN, M::nsh, M::nshN,
                                   std::is_same_v<scalar_t<M>, float> ? qp::Precision::float_ : qp::Precision::double_};

// Every stage field of a QP solution, then every terminal one: f(stages) and g(terminal vector).
template <qp::Dims dm, class Solution, class Stages, class Terminal>
void for_each_field(Solution& s, Stages&& f, Terminal&& g) noexcept {
  f(s.x), f(s.u), f(s.pi), f(s.lam_lbx), f(s.lam_ubx), f(s.lam_lbu), f(s.lam_ubu);
  f(s.lam_lg), f(s.lam_ug), f(s.sl), f(s.su), f(s.lam_sl), f(s.lam_su);
  g(s.lam_lgN), g(s.lam_ugN), g(s.slN), g(s.suN), g(s.lam_slN), g(s.lam_suN);
}

template <qp::Dims dm>
void zero_solution(qp::OcpQpSolution<dm>& s) noexcept {
  for_each_field<dm>(s, [](auto& stages) { for (auto& v : stages) v.setZero(); },
                     [](auto& v) { v.setZero(); });
  s.objective = 0;
}

// Stage-wise data one interval forward; the last entry is kept (duplicated).
template <class T, std::size_t n>
void shift_stages(std::array<T, n>& a) noexcept {
  for (std::size_t k = 0; k + 1 < n; ++k) a[k] = a[k + 1];
}

template <OcpModel M>
struct Iterate {
  static constexpr int N = M::N, nx = M::nx, nu = M::nu, np = M::np;
  using Scalar = scalar_t<M>;
  using State = std::array<Scalar, nx>;
  using Control = std::array<Scalar, nu>;
  using Parameters = std::array<Scalar, np>;
  using States = std::array<State, N + 1>;
  using Controls = std::array<Control, N>;
  using Multipliers = qp::OcpQpSolution<qp_dims<M>>;

  std::array<Parameters, N + 1> p;
  States x;
  Controls u;
  Multipliers multipliers;

  Iterate() noexcept {
    for (auto& pk : p) pk = M::default_parameters;
    for (auto& xk : x) xk.fill(Scalar(0));
    for (auto& uk : u) uk.fill(Scalar(0));
    zero_solution(multipliers);
  }

  // States and controls one interval forward (x_N and u_{N-1} duplicated: the caller integrates
  // the new last interval), and the multipliers with them; the terminal ones stay.
  void shift() noexcept {
    for (int k = 0; k < N; ++k) x[k] = x[k + 1];
    for (int k = 0; k + 1 < N; ++k) u[k] = u[k + 1];
    for_each_field<qp_dims<M>>(multipliers, [](auto& stages) { shift_stages(stages); }, [](auto&) {});
  }

  // (xs, us) = (x, u) + alpha * step; xs, us may be x and u themselves (entry by entry).
  template <class Step>
  void point_along_step(const Step& step, Scalar alpha, States& xs, Controls& us) const noexcept {
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < nx; ++i) xs[k][i] = x[k][i] + alpha * step.x[k](i);
    }
    for (int k = 0; k < N; ++k) {
      for (int i = 0; i < nu; ++i) us[k][i] = u[k][i] + alpha * step.u[k](i);
    }
  }

  // An interior-point iterate stopped by its cap may lie outside its bounds: its controls are
  // clipped into the control bounds, so an applied control is one the actuators accept.
  void clamp_controls_to_bounds() noexcept {
    std::array<Scalar, M::nbu> lb{}, ub{};
    for (int k = 0; k < N; ++k) {
      M::control_bounds(p[k].data(), lb.data(), ub.data());
      for (int i = 0; i < M::nbu; ++i) {
        Scalar& v = u[k][M::idxbu[i]];
        v = std::min(std::max(v, lb[i]), ub[i]);
      }
    }
  }
};

}  // namespace ocpgen::nlp
