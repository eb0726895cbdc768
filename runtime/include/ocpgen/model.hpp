#pragma once
// The contract between generated code and the runtime: what a problem-specific `Model` type must
// provide so that the integrators, the RTI driver and the Ipopt reference can be instantiated on it.
// The generator emits one such type per model file; tests write small ones by hand.
//
// Conventions:
// - All functions are static and noexcept, take raw pointers to fixed-size arrays of the model's
//   scalar (M::Scalar, double or float; a model without it is double: scalar_t<M>) and write every
//   output element (dense outputs are column-major).
// - `p` is the parameter vector ("online data") of one shooting node, size np; a global parameter is
//   stored in every node's vector.
// - Cost: sum_{k<N} 1/2 sum_i w_i r_i(x_k,u_k,p_k)^2 + 1/2 sum_i wN_i rN_i(x_N,p_N)^2 + slack terms.
//   Any integral-to-sum factor (the interval length) is already inside the weights.
// - Path constraints: lh(p) <= h(x,u,p) <= uh(p) (infinite bounds allowed); rows listed in
//   idxsh are soft: lh - sl <= h <= uh + su, sl, su >= 0, penalised by 1/2 Z s^2 + z s.
// - Bounds: lbx(p) <= x[idxbx] <= ubx(p) at nodes 1..N, lbu(p) <= u[idxbu] <= ubu(p) at 0..N-1.
#include <array>
#include <concepts>

namespace ocpgen {

enum class IntegratorKind : int { explicit_rk4 = 0, radau_iia = 1, gauss_legendre = 2 };

namespace detail {
template <class M>
struct ScalarOf {
  using type = double;
};
template <class M>
  requires requires { typename M::Scalar; }
struct ScalarOf<M> {
  using type = typename M::Scalar;
};
}  // namespace detail

// The one floating-point type of a model and of everything the runtime instantiates on it.
template <class M>
using scalar_t = typename detail::ScalarOf<M>::type;

template <class M>
concept OcpModel = requires(const scalar_t<M>* x, const scalar_t<M>* u, const scalar_t<M>* p, const scalar_t<M>* S,
                            scalar_t<M>* out1, scalar_t<M>* out2, scalar_t<M>* out3, scalar_t<M>* out4) {
  requires std::same_as<scalar_t<M>, double> || std::same_as<scalar_t<M>, float>;
  // sizes
  requires std::same_as<decltype(M::nx), const int>;
  requires std::same_as<decltype(M::nu), const int>;
  requires std::same_as<decltype(M::np), const int>;
  requires std::same_as<decltype(M::N), const int>;
  requires std::same_as<decltype(M::ny), const int>;   // stage residual rows
  requires std::same_as<decltype(M::nyN), const int>;  // terminal residual rows
  requires std::same_as<decltype(M::nh), const int>;   // stage path-constraint rows
  requires std::same_as<decltype(M::nhN), const int>;  // terminal path-constraint rows
  requires std::same_as<decltype(M::nbx), const int>;
  requires std::same_as<decltype(M::nbu), const int>;
  requires std::same_as<decltype(M::nsh), const int>;   // soft stage rows
  requires std::same_as<decltype(M::nshN), const int>;  // soft terminal rows
  // discretisation
  requires std::same_as<decltype(M::dt), const scalar_t<M>>;  // shooting interval length
  requires std::same_as<decltype(M::integrator), const IntegratorKind>;
  requires std::same_as<decltype(M::integrator_stages), const int>;   // s (collocation) or 4 (RK4)
  requires std::same_as<decltype(M::integrator_steps), const int>;    // steps per interval
  requires std::same_as<decltype(M::newton_iterations), const int>;   // collocation only
  // index sets (constexpr std::array<int, n>)
  M::idxbx; M::idxbu; M::idxsh; M::idxshN;
  M::default_parameters;  // constexpr std::array<scalar_t<M>, np>

  // ODE right-hand side f(x,u,p)
  { M::ode(x, u, p, out1) } noexcept;
  // f and its Jacobians Jx = df/dx (nx x nx), Ju = df/du (nx x nu)
  { M::ode_jacobian(x, u, p, out1, out2, out3) } noexcept;
  // variational right-hand side for forward sensitivities: given S = [Sx Su] (nx x (nx+nu)),
  // writes f and dS = [fx Sx, fx Su + fu] (nx x (nx+nu)), skipping structural zeros of fx, fu
  { M::ode_forward(x, u, p, S, out1, out2) } noexcept;

  // stage residual r (ny), Jx (ny x nx), Ju (ny x nu); weights w(p) (ny)
  { M::stage_residual(x, u, p, out1, out2, out3) } noexcept;
  { M::stage_weights(p, out1) } noexcept;
  // terminal residual rN (nyN), JxN (nyN x nx); weights wN(p)
  { M::terminal_residual(x, p, out1, out2) } noexcept;
  { M::terminal_weights(p, out1) } noexcept;

  // stage path constraints h (nh), Jx (nh x nx), Ju (nh x nu); bounds lh, uh (nh)
  { M::stage_constraint(x, u, p, out1, out2, out3) } noexcept;
  { M::stage_constraint_bounds(p, out1, out2) } noexcept;
  { M::terminal_constraint(x, p, out1, out2) } noexcept;
  { M::terminal_constraint_bounds(p, out1, out2) } noexcept;

  // bounds of x[idxbx] (nbx) and u[idxbu] (nbu)
  { M::state_bounds(p, out1, out2) } noexcept;
  { M::control_bounds(p, out1, out2) } noexcept;

  // slack penalties of the soft rows: zl, zu (L1), Zl, Zu (L2), each nsh (nshN at the terminal)
  { M::stage_slack_weights(p, out1, out2, out3, out4) } noexcept;
  { M::terminal_slack_weights(p, out1, out2, out3, out4) } noexcept;
};

// Optional second derivatives (the generator emits them): for a weight vector c, the Hessian
// H = d2(c' g)/dz2 of the ODE f, the residuals r, rN and the path constraints h, hN, with
// z = [x; u] at a stage ((nx+nu)^2) and z = x at the terminal node (nx^2), dense, column-major,
// both triangles. Used by the SQP's constraint curvature and the reference's exact Hessian.
template <class M>
concept HasSecondDerivatives = requires(const scalar_t<M>* x, const scalar_t<M>* u, const scalar_t<M>* p,
                                        const scalar_t<M>* c, scalar_t<M>* H) {
  { M::ode_hessian(x, u, p, c, H) } noexcept;
  { M::stage_residual_hessian(x, u, p, c, H) } noexcept;
  { M::stage_constraint_hessian(x, u, p, c, H) } noexcept;
  { M::terminal_residual_hessian(x, p, c, H) } noexcept;
  { M::terminal_constraint_hessian(x, p, c, H) } noexcept;
};

// Optional value-only twins of the residual and constraint functions (the generator emits them):
// the same r, rN, h, hN as the full functions, without the Jacobians, for evaluations that do not
// linearise (a line search's trial points).
template <class M>
concept HasValueFunctions = requires(const scalar_t<M>* x, const scalar_t<M>* u, const scalar_t<M>* p, scalar_t<M>* out) {
  { M::stage_residual_value(x, u, p, out) } noexcept;
  { M::terminal_residual_value(x, p, out) } noexcept;
  { M::stage_constraint_value(x, u, p, out) } noexcept;
  { M::terminal_constraint_value(x, p, out) } noexcept;
};

// Optional structural patterns of the dense Jacobians the Model's functions write, in compressed
// columns as ode_jacobian_x / _u: <name>_col_start (columns + 1 entries) and <name>_row (the row
// of each structural nonzero, increasing within a column). An entry outside the pattern is zero at
// every point, so a consumer may skip it instead of scanning for zeros.
template <class M>
concept HasJacobianPatterns = requires {
  M::stage_residual_jacobian_x_col_start; M::stage_residual_jacobian_x_row;
  M::stage_residual_jacobian_u_col_start; M::stage_residual_jacobian_u_row;
  M::terminal_residual_jacobian_x_col_start; M::terminal_residual_jacobian_x_row;
  M::stage_constraint_jacobian_x_col_start; M::stage_constraint_jacobian_x_row;
  M::stage_constraint_jacobian_u_col_start; M::stage_constraint_jacobian_u_row;
  M::terminal_constraint_jacobian_x_col_start; M::terminal_constraint_jacobian_x_row;
  requires M::stage_residual_jacobian_x_col_start.size() == M::nx + 1;
  requires M::stage_residual_jacobian_u_col_start.size() == M::nu + 1;
  requires M::terminal_residual_jacobian_x_col_start.size() == M::nx + 1;
  requires M::stage_constraint_jacobian_x_col_start.size() == M::nx + 1;
  requires M::stage_constraint_jacobian_u_col_start.size() == M::nu + 1;
  requires M::terminal_constraint_jacobian_x_col_start.size() == M::nx + 1;
};

}  // namespace ocpgen
