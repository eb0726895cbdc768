#pragma once
// The discretised OCP of any Model as an Ipopt TNLP: the same multiple-shooting NLP the RTI solver
// linearises, with the same integrator (one ocpgen::Integrator<M> per shooting interval, so
// collocation warm starts stay per interval), the same least-squares costs, bounds and soft rows.
// Variable and row order: nlp_layout.hpp. First derivatives are exact (integrator sensitivities,
// model Jacobians). eval_h gives the exact Hessian of the Lagrangian for models with second
// derivatives (exact_node_hessian.hpp) or central differences of the exact Lagrangian gradient
// (lagrangian_hessian.hpp); with Ipopt's limited-memory update it is never called.
#include <algorithm>
#include <array>
#include <cmath>
#include <coin/IpTNLP.hpp>
#include <memory>
#include <ocpgen/integrators/integrator.hpp>
#include <ocpgen/model.hpp>
#include <ocpgen/nlp/evaluation.hpp>
#include <ocpgen_reference/converged_integration.hpp>
#include <ocpgen_reference/ipopt_session.hpp>
#include <ocpgen_reference/lagrangian_hessian.hpp>
#include <ocpgen_reference/nlp_layout.hpp>
#include <ocpgen_reference/solution.hpp>
#include <ocpgen_reference/triplet_sinks.hpp>
#include <stdexcept>
#include <vector>

namespace ocpgen::reference {

template <OcpModel M>
class OcpNlp final : public Ipopt::TNLP {
 public:
  using L = NlpLayout<M>;
  static constexpr int nx = M::nx, nu = M::nu, N = M::N, nz = L::nz;
  static constexpr int ny = M::ny, nyN = M::nyN, nh = M::nh, nhN = M::nhN;
  static constexpr int nsh = M::nsh, nshN = M::nshN, nbx = M::nbx, nbu = M::nbu;

  // hessian: what eval_h computes (automatic: exact where the model allows, else differences).
  OcpNlp(const std::array<double, nx>& x0, Parameters<M> params, const Guess<M>& guess,
         Hessian hessian = Hessian::automatic)
      : x0_(x0),
        params_(std::move(params)),
        hessian_(params_, hessian),
        w0_(L::n, 0.0),
        integrators_(std::make_unique<Integrator<M>[]>(N)),
        cached_w_(L::n, std::nan("")),
        phi_(static_cast<std::size_t>(N) * nx),
        sensitivities_(static_cast<std::size_t>(N) * nx * nz),
        has_value_(N, false),
        has_sensitivities_(N, false) {
    if (params_.size() != static_cast<std::size_t>(N + 1))
      throw std::invalid_argument("OcpNlp: need N+1 parameter vectors");
    if (guess.x.size() != static_cast<std::size_t>(N + 1) || guess.u.size() != static_cast<std::size_t>(N))
      throw std::invalid_argument("OcpNlp: the guess needs N+1 states and N controls");
    for (int k = 0; k <= N; ++k) std::copy(guess.x[k].begin(), guess.x[k].end(), w0_.begin() + L::x(k));
    for (int k = 0; k < N; ++k) std::copy(guess.u[k].begin(), guess.u[k].end(), w0_.begin() + L::u(k));
  }

  // Start from a previous solution, primal and dual (Ipopt's warm_start_init_point).
  void warm_start_from(const Solution<M>& previous) {
    if (previous.w.size() != static_cast<std::size_t>(L::n) ||
        previous.lambda.size() != static_cast<std::size_t>(L::m))
      throw std::invalid_argument("OcpNlp: the warm start is not a solution of this problem");
    w0_ = previous.w;
    z_lower0_ = previous.z_lower;
    z_upper0_ = previous.z_upper;
    lambda0_ = previous.lambda;
  }

  const Solution<M>& solution() const { return solution_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = L::n;
    m = L::m;
    nnz_jac_g = L::jacobian_nonzeros;
    nnz_h_lag = LagrangianHessian<M>::nonzeros;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index, Ipopt::Number* w_l, Ipopt::Number* w_u, Ipopt::Index, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    std::fill(w_l, w_l + L::n, -infinity);
    std::fill(w_u, w_u + L::n, infinity);
    std::array<double, nbx> lbx{}, ubx{};
    std::array<double, nbu> lbu{}, ubu{};
    for (int k = 1; k <= N; ++k) {  // x_0 is fixed by its equality row, so it has no bounds
      M::state_bounds(p(k), lbx.data(), ubx.data());
      for (int i = 0; i < nbx; ++i) set_range(w_l, w_u, L::x(k) + M::idxbx[i], lbx[i], ubx[i]);
    }
    for (int k = 0; k < N; ++k) {
      M::control_bounds(p(k), lbu.data(), ubu.data());
      for (int i = 0; i < nbu; ++i) set_range(w_l, w_u, L::u(k) + M::idxbu[i], lbu[i], ubu[i]);
    }
    for (int i = 0; i < nx; ++i) set_range(g_l, g_u, L::initial_row + i, 0.0, 0.0);

    std::array<double, nh> lh{}, uh{};
    for (int k = 0; k < N; ++k) {
      M::stage_constraint_bounds(p(k), lh.data(), uh.data());
      constraint_bounds<nh, nsh>(k, M::idxsh, lh, uh, w_l, w_u, g_l, g_u);
      for (int i = 0; i < nx; ++i) set_range(g_l, g_u, L::continuity_row(k) + i, 0.0, 0.0);
    }
    std::array<double, nhN> lhN{}, uhN{};
    M::terminal_constraint_bounds(p(N), lhN.data(), uhN.data());
    constraint_bounds<nhN, nshN>(N, M::idxshN, lhN, uhN, w_l, w_u, g_l, g_u);
    return true;
  }

  bool get_starting_point(Ipopt::Index, bool init_w, Ipopt::Number* w, bool init_z, Ipopt::Number* z_l,
                          Ipopt::Number* z_u, Ipopt::Index, bool init_lambda,
                          Ipopt::Number* lambda) override {
    if (init_w) std::copy(w0_.begin(), w0_.end(), w);
    if (init_z) {
      if (z_lower0_.empty()) return false;
      std::copy(z_lower0_.begin(), z_lower0_.end(), z_l);
      std::copy(z_upper0_.begin(), z_upper0_.end(), z_u);
    }
    if (init_lambda) {
      if (lambda0_.empty()) return false;
      std::copy(lambda0_.begin(), lambda0_.end(), lambda);
    }
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* w, bool, Ipopt::Number& f) override {
    f = objective(w, nullptr);
    return std::isfinite(f);
  }

  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* w, bool, Ipopt::Number* grad) override {
    std::fill(grad, grad + L::n, 0.0);
    return std::isfinite(objective(w, grad));
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* w, bool, Ipopt::Index, Ipopt::Number* g) override {
    track_iterate(w);
    for (int i = 0; i < nx; ++i) g[L::initial_row + i] = w[L::x(0) + i] - x0_[i];
    std::array<double, nh> h{};
    std::array<double, nh * nz> jac{};
    for (int k = 0; k < N; ++k) {
      M::stage_constraint(w + L::x(k), w + L::u(k), p(k), h.data(), jac.data(), jac.data() + nh * nx);
      constraint_rows<nh, nsh>(k, M::idxsh, h, w, g);
      if (!integrate(k, w, false)) return false;
      const double* phi = phi_.data() + k * nx;
      for (int i = 0; i < nx; ++i) g[L::continuity_row(k) + i] = phi[i] - w[L::x(k + 1) + i];
    }
    std::array<double, nhN> hN{};
    std::array<double, nhN * nx> jacN{};
    M::terminal_constraint(w + L::x(N), p(N), hN.data(), jacN.data());
    constraint_rows<nhN, nshN>(N, M::idxshN, hN, w, g);
    return std::all_of(g, g + L::m, [](double v) { return std::isfinite(v); });
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* w, bool, Ipopt::Index, Ipopt::Index nele,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      PatternSink sink{rows, cols};
      walk_jacobian(nullptr, sink);
      return sink.count == nele;
    }
    track_iterate(w);
    ValueSink sink{values};
    if (!walk_jacobian(w, sink)) return false;
    return std::all_of(values, values + nele, [](double v) { return std::isfinite(v); });
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* w, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number* lambda, bool, Ipopt::Index nele, Ipopt::Index* rows, Ipopt::Index* cols,
              Ipopt::Number* values) override {
    if (values == nullptr) {
      PatternSink sink{rows, cols};
      hessian_.walk(sink, nullptr, 0.0, nullptr);
      return sink.count == nele;
    }
    ValueSink sink{values};
    return hessian_.walk(sink, w, obj_factor, lambda) && sink.count == nele;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* w, const Ipopt::Number* z_l,
                         const Ipopt::Number* z_u, Ipopt::Index, const Ipopt::Number*,
                         const Ipopt::Number* lambda, Ipopt::Number objective_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    Solution<M>& s = solution_;
    s.objective = objective_value;
    s.w.assign(w, w + L::n);
    s.z_lower.assign(z_l, z_l + L::n);
    s.z_upper.assign(z_u, z_u + L::n);
    s.lambda.assign(lambda, lambda + L::m);
    s.x.assign(N + 1, {});
    s.u.assign(N, {});
    s.sl.assign(N, {});
    s.su.assign(N, {});
    s.pi.assign(N + 1, {});
    s.lam_h.assign(N, {});
    for (int k = 0; k <= N; ++k) std::copy(w + L::x(k), w + L::x(k) + nx, s.x[k].begin());
    for (int i = 0; i < nx; ++i) s.pi[0][i] = lambda[L::initial_row + i];
    for (int k = 0; k < N; ++k) {
      std::copy(w + L::u(k), w + L::u(k) + nu, s.u[k].begin());
      std::copy(w + L::sl(k), w + L::sl(k) + nsh, s.sl[k].begin());
      std::copy(w + L::su(k), w + L::su(k) + nsh, s.su[k].begin());
      for (int i = 0; i < nx; ++i) s.pi[k + 1][i] = lambda[L::continuity_row(k) + i];
      s.lam_h[k] = L::template path_row_multipliers<nh, nsh>(k, M::idxsh, lambda);
    }
    std::copy(w + L::sl(N), w + L::sl(N) + nshN, s.slN.begin());
    std::copy(w + L::su(N), w + L::su(N) + nshN, s.suN.begin());
    s.lam_hN = L::template path_row_multipliers<nhN, nshN>(N, M::idxshN, lambda);
  }

 private:
  static constexpr double infinity = ipopt_infinity;

  const double* p(int k) const { return params_[k].data(); }

  // Model bounds beyond Ipopt's infinity become Ipopt's infinity.
  static void set_range(double* lower, double* upper, int i, double lo, double up) {
    lower[i] = std::max(lo, -infinity);
    upper[i] = std::min(up, infinity);
  }

  // Bounds of node k's path rows (k = N: terminal). A slack whose side of the row is unbounded is
  // fixed at zero: it would relax nothing, and without a penalty it would be unbounded.
  template <int rows, int soft, class Idx>
  void constraint_bounds(int k, const Idx& idxs, const std::array<double, rows>& lh,
                         const std::array<double, rows>& uh, double* w_l, double* w_u, double* g_l,
                         double* g_u) const {
    for (int i = 0; i < rows; ++i) set_range(g_l, g_u, L::h_row(k) + i, lh[i], uh[i]);
    for (int j = 0; j < soft; ++j) {
      const int i = idxs[j];
      g_u[L::h_row(k) + i] = infinity;
      set_range(g_l, g_u, L::soft_upper_row(k) + j, -infinity, uh[i]);
      set_range(w_l, w_u, L::sl(k) + j, 0.0, lh[i] <= -infinity ? 0.0 : infinity);
      set_range(w_l, w_u, L::su(k) + j, 0.0, uh[i] >= infinity ? 0.0 : infinity);
    }
  }

  template <int rows, int soft, class Idx>
  static void constraint_rows(int k, const Idx& idxs, const std::array<double, rows>& h, const double* w,
                              double* g) {
    for (int i = 0; i < rows; ++i) g[L::h_row(k) + i] = h[i];
    for (int j = 0; j < soft; ++j) {
      g[L::h_row(k) + idxs[j]] += w[L::sl(k) + j];
      g[L::soft_upper_row(k) + j] = h[idxs[j]] - w[L::su(k) + j];
    }
  }

  // Cost (model.hpp; the least squares as the runtime's NLP evaluates them, nlp/evaluation.hpp; the
  // slacks are variables here) and, if grad is given, its gradient J' W r plus Z s + z.
  double objective(const double* w, double* grad) const {
    double f = 0.0;
    std::array<double, ny> r{}, weights{};
    std::array<double, ny * nz> jac{};
    std::array<double, nsh> zl{}, zu{}, Zl{}, Zu{};
    for (int k = 0; k < N; ++k) {
      M::stage_residual(w + L::x(k), w + L::u(k), p(k), r.data(), jac.data(), jac.data() + ny * nx);
      M::stage_weights(p(k), weights.data());
      f += least_squares<ny, nz>(r, weights, jac, L::x(k), grad);
      M::stage_slack_weights(p(k), zl.data(), zu.data(), Zl.data(), Zu.data());
      f += slack_penalty<nsh>(w, L::sl(k), zl, Zl, grad) + slack_penalty<nsh>(w, L::su(k), zu, Zu, grad);
    }
    std::array<double, nyN> rN{}, weightsN{};
    std::array<double, nyN * nx> jacN{};
    M::terminal_residual(w + L::x(N), p(N), rN.data(), jacN.data());
    M::terminal_weights(p(N), weightsN.data());
    f += least_squares<nyN, nx>(rN, weightsN, jacN, L::x(N), grad);
    std::array<double, nshN> zlN{}, zuN{}, ZlN{}, ZuN{};
    M::terminal_slack_weights(p(N), zlN.data(), zuN.data(), ZlN.data(), ZuN.data());
    f += slack_penalty<nshN>(w, L::sl(N), zlN, ZlN, grad) + slack_penalty<nshN>(w, L::su(N), zuN, ZuN, grad);
    return f;
  }

  template <int rows, int cols>
  static double least_squares(const std::array<double, rows>& r, const std::array<double, rows>& weights,
                              const std::array<double, rows * cols>& jac, int first, double* grad) {
    const double f = nlp::least_squares<rows, double>(Eigen::Map<const qp::Vec<rows>>(r.data()),
                                              Eigen::Map<const qp::Vec<rows>>(weights.data()));
    if (grad != nullptr)
      for (int c = 0; c < cols; ++c)
        for (int i = 0; i < rows; ++i) grad[first + c] += jac[i + rows * c] * weights[i] * r[i];
    return f;
  }

  template <int soft>
  static double slack_penalty(const double* w, int first, const std::array<double, soft>& linear,
                              const std::array<double, soft>& quadratic, double* grad) {
    double f = 0.0;
    for (int j = 0; j < soft; ++j) {
      const double s = w[first + j];
      f += 0.5 * quadratic[j] * s * s + linear[j] * s;
      if (grad != nullptr) grad[first + j] += quadratic[j] * s + linear[j];
    }
    return f;
  }

  // The integration cache belongs to one iterate. Comparing w itself, rather than trusting Ipopt's
  // new_x flag, stays right whatever order eval_f, eval_g and eval_jac_g are called in.
  void track_iterate(const double* w) {
    if (std::equal(w, w + L::n, cached_w_.begin())) return;
    std::copy(w, w + L::n, cached_w_.begin());
    std::fill(has_value_.begin(), has_value_.end(), false);
    std::fill(has_sensitivities_.begin(), has_sensitivities_.end(), false);
  }

  // Phi_k and, if asked, [Sx Su] (column-major, nx x nz) at the current iterate, each computed once.
  bool integrate(int k, const double* w, bool sensitivities) {
    if (sensitivities ? has_sensitivities_[k] : has_value_[k]) return true;
    double* S = sensitivities_.data() + static_cast<std::size_t>(k) * nx * nz;
    std::array<double, nx> x_next{};
    if (integrate_converged<M>(integrators_[k], w + L::x(k), w + L::u(k), p(k), x_next.data(),
                               sensitivities ? S : nullptr,
                               sensitivities ? S + nx * nx : nullptr) != Status::success)
      return false;
    // Keep the value Ipopt already saw in eval_g, so g and its Jacobian describe one point.
    if (!has_value_[k]) std::copy(x_next.begin(), x_next.end(), phi_.data() + k * nx);
    has_value_[k] = true;
    has_sensitivities_[k] = has_sensitivities_[k] || sensitivities;
    return true;
  }

  // One traversal for both the sparsity pattern and the values, so the two cannot disagree.
  template <class Sink>
  bool walk_jacobian(const double* w, Sink& sink) {
    for (int i = 0; i < nx; ++i) sink.put(L::initial_row + i, L::x(0) + i, 1.0);
    std::array<double, nh> h{};
    std::array<double, nh * nz> jac{};
    for (int k = 0; k < N; ++k) {
      const double* S = sensitivities_.data() + static_cast<std::size_t>(k) * nx * nz;
      if constexpr (Sink::wants_values) {
        M::stage_constraint(w + L::x(k), w + L::u(k), p(k), h.data(), jac.data(), jac.data() + nh * nx);
        if (!integrate(k, w, true)) return false;
      }
      path_rows<nh, nsh, nz>(sink, k, M::idxsh, jac);
      for (int c = 0; c < nz; ++c)
        for (int i = 0; i < nx; ++i) sink.put(L::continuity_row(k) + i, L::x(k) + c, S[i + nx * c]);
      for (int i = 0; i < nx; ++i) sink.put(L::continuity_row(k) + i, L::x(k + 1) + i, -1.0);
    }
    std::array<double, nhN> hN{};
    std::array<double, nhN * nx> jacN{};
    if constexpr (Sink::wants_values) M::terminal_constraint(w + L::x(N), p(N), hN.data(), jacN.data());
    path_rows<nhN, nshN, nx>(sink, N, M::idxshN, jacN);
    return true;
  }

  // Dense rows of h on the node's x (and u), the +1 of each lower slack, and the soft upper rows.
  template <int rows, int soft, int cols, class Sink, class Idx>
  static void path_rows(Sink& sink, int k, const Idx& idxs, const std::array<double, rows * cols>& jac) {
    for (int c = 0; c < cols; ++c)
      for (int i = 0; i < rows; ++i) sink.put(L::h_row(k) + i, L::x(k) + c, jac[i + rows * c]);
    for (int j = 0; j < soft; ++j) sink.put(L::h_row(k) + idxs[j], L::sl(k) + j, 1.0);
    for (int j = 0; j < soft; ++j) {
      for (int c = 0; c < cols; ++c) sink.put(L::soft_upper_row(k) + j, L::x(k) + c, jac[idxs[j] + rows * c]);
      sink.put(L::soft_upper_row(k) + j, L::su(k) + j, -1.0);
    }
  }

  std::array<double, nx> x0_;
  Parameters<M> params_;
  LagrangianHessian<M> hessian_;  // reads params_
  std::vector<double> w0_, z_lower0_, z_upper0_, lambda0_;
  std::unique_ptr<Integrator<M>[]> integrators_;
  std::vector<double> cached_w_, phi_, sensitivities_;
  std::vector<bool> has_value_, has_sensitivities_;
  Solution<M> solution_;
};

}  // namespace ocpgen::reference
