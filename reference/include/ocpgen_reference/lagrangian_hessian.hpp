#pragma once
// The Hessian of the Lagrangian obj_factor f + lambda' g, one block per shooting node: exact
// (exact_node_hessian.hpp) or by central differences of the exact gradient.
//
// The Lagrangian separates by node: (x_k, u_k) enter the residual r_k, the rows h_k and Phi_k, while
// x_{k+1} and the slacks enter g linearly. So the Hessian is block diagonal with
//   H_k = d/dz [obj_factor J_r' W r + J_h' mu_k + [Sx Su]' pi_{k+1}],   z = (x_k, u_k),
// (mu_k: both multipliers of a soft row summed, pi_{k+1}: of the continuity row) plus
// obj_factor * Z on the slacks' diagonal. Differenced, each column of H_k takes two evaluations of
// that gradient at z +- h e_j, h = eps^(1/3) max(1, |z_j|), so the error is O(h^2), about 1e-10
// relative. It owns its own integrators, so differencing leaves the NLP's collocation warm starts
// alone.
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <ocpgen/integrators/integrator.hpp>
#include <ocpgen/model.hpp>
#include <ocpgen_reference/converged_integration.hpp>
#include <ocpgen_reference/exact_node_hessian.hpp>
#include <ocpgen_reference/nlp_layout.hpp>
#include <ocpgen_reference/solution.hpp>

namespace ocpgen::reference {

template <OcpModel M>
class LagrangianHessian {
 public:
  using L = NlpLayout<M>;
  static constexpr int nx = M::nx, nu = M::nu, N = M::N, nz = L::nz;
  static constexpr int ny = M::ny, nyN = M::nyN, nh = M::nh, nhN = M::nhN, nsh = M::nsh, nshN = M::nshN;
  static constexpr int nonzeros = N * (nz * (nz + 1) / 2 + 2 * nsh) + nx * (nx + 1) / 2 + 2 * nshN;

  // method: Hessian::exact (the model must have second derivatives) or finite differences otherwise.
  LagrangianHessian(const Parameters<M>& params, Hessian method)
      : params_(params), integrators_(std::make_unique<Integrator<M>[]>(N)) {
    if (resolve_hessian<M>(method) != Hessian::exact) return;
    if constexpr (HasSecondDerivatives<M>) exact_ = std::make_unique<ExactNodeHessian<M>>(params_);
  }

  // Lower triangle, node by node: the (x_k, u_k) block, then the diagonals of sl_k and su_k.
  template <class Sink>
  bool walk(Sink& sink, const double* w, double obj_factor, const double* lambda) {
    std::array<double, nz * nz> block{};
    std::array<double, nsh> zl{}, zu{}, Zl{}, Zu{};
    for (int k = 0; k < N; ++k) {
      if constexpr (Sink::wants_values) {
        if (!stage_block(k, w, obj_factor, lambda, block)) return false;
        M::stage_slack_weights(p(k), zl.data(), zu.data(), Zl.data(), Zu.data());
      }
      lower_triangle<nz>(sink, L::x(k), block);
      for (int j = 0; j < nsh; ++j) sink.put(L::sl(k) + j, L::sl(k) + j, obj_factor * Zl[j]);
      for (int j = 0; j < nsh; ++j) sink.put(L::su(k) + j, L::su(k) + j, obj_factor * Zu[j]);
    }
    std::array<double, nx * nx> blockN{};
    std::array<double, nshN> zlN{}, zuN{}, ZlN{}, ZuN{};
    if constexpr (Sink::wants_values) {
      if (!terminal_block(w, obj_factor, lambda, blockN)) return false;
      M::terminal_slack_weights(p(N), zlN.data(), zuN.data(), ZlN.data(), ZuN.data());
    }
    lower_triangle<nx>(sink, L::x(N), blockN);
    for (int j = 0; j < nshN; ++j) sink.put(L::sl(N) + j, L::sl(N) + j, obj_factor * ZlN[j]);
    for (int j = 0; j < nshN; ++j) sink.put(L::su(N) + j, L::su(N) + j, obj_factor * ZuN[j]);
    return true;
  }

 private:
  const double* p(int k) const { return params_[k].data(); }

  template <int n, class Sink>
  static void lower_triangle(Sink& sink, int first, const std::array<double, n * n>& block) {
    for (int c = 0; c < n; ++c)
      for (int r = c; r < n; ++r) sink.put(first + r, first + c, 0.5 * (block[r + n * c] + block[c + n * r]));
  }

  // The gradient of node k's part of the Lagrangian with respect to z = (x_k, u_k).
  bool stage_gradient(int k, const double* z, double obj_factor, const std::array<double, nh>& mu,
                      const double* pi, std::array<double, nz>& grad) {
    grad.fill(0.0);
    std::array<double, ny> r{}, weights{};
    std::array<double, ny * nz> jr{};
    M::stage_residual(z, z + nx, p(k), r.data(), jr.data(), jr.data() + ny * nx);
    M::stage_weights(p(k), weights.data());
    for (int c = 0; c < nz; ++c)
      for (int i = 0; i < ny; ++i) grad[c] += obj_factor * jr[i + ny * c] * weights[i] * r[i];
    std::array<double, nh> h{};
    std::array<double, nh * nz> jh{};
    M::stage_constraint(z, z + nx, p(k), h.data(), jh.data(), jh.data() + nh * nx);
    for (int c = 0; c < nz; ++c)
      for (int i = 0; i < nh; ++i) grad[c] += jh[i + nh * c] * mu[i];
    std::array<double, nx> x_next{};
    std::array<double, nx * nz> S{};
    if (integrate_converged<M>(integrators_[k], z, z + nx, p(k), x_next.data(), S.data(),
                               S.data() + nx * nx) != Status::success)
      return false;
    for (int c = 0; c < nz; ++c)
      for (int i = 0; i < nx; ++i) grad[c] += S[i + nx * c] * pi[i];
    return true;
  }

  bool terminal_gradient(const double* x, double obj_factor, const std::array<double, nhN>& mu,
                         std::array<double, nx>& grad) const {
    grad.fill(0.0);
    std::array<double, nyN> r{}, weights{};
    std::array<double, nyN * nx> jr{};
    M::terminal_residual(x, p(N), r.data(), jr.data());
    M::terminal_weights(p(N), weights.data());
    for (int c = 0; c < nx; ++c)
      for (int i = 0; i < nyN; ++i) grad[c] += obj_factor * jr[i + nyN * c] * weights[i] * r[i];
    std::array<double, nhN> h{};
    std::array<double, nhN * nx> jh{};
    M::terminal_constraint(x, p(N), h.data(), jh.data());
    for (int c = 0; c < nx; ++c)
      for (int i = 0; i < nhN; ++i) grad[c] += jh[i + nhN * c] * mu[i];
    return true;
  }

  // Central differences of `gradient(z, g)` around w[first .. first+n), column by column.
  template <int n, class Gradient>
  static bool difference(const double* w, int first, Gradient gradient, std::array<double, n * n>& block) {
    const double scale = std::cbrt(std::numeric_limits<double>::epsilon());
    std::array<double, nz> z{};  // n <= nz
    std::array<double, n> plus{}, minus{};
    for (int i = 0; i < n; ++i) z[i] = w[first + i];
    for (int j = 0; j < n; ++j) {
      const double zj = z[j], step = scale * std::max(1.0, std::abs(zj));
      z[j] = zj + step;
      if (!gradient(z.data(), plus)) return false;
      z[j] = zj - step;
      if (!gradient(z.data(), minus)) return false;
      z[j] = zj;
      for (int i = 0; i < n; ++i) block[i + n * j] = (plus[i] - minus[i]) / (2.0 * step);
    }
    for (double v : block)
      if (!std::isfinite(v)) return false;
    return true;
  }

  bool stage_block(int k, const double* w, double obj_factor, const double* lambda,
                   std::array<double, nz * nz>& block) {
    const auto mu = L::template path_row_multipliers<nh, nsh>(k, M::idxsh, lambda);
    const double* pi = lambda + L::continuity_row(k);
    if constexpr (HasSecondDerivatives<M>)
      if (exact_) return exact_->stage(k, w + L::x(k), obj_factor, mu, pi, block);
    return difference<nz>(
        w, L::x(k),
        [&](const double* z, std::array<double, nz>& g) {
          return stage_gradient(k, z, obj_factor, mu, pi, g);
        },
        block);
  }

  bool terminal_block(const double* w, double obj_factor, const double* lambda,
                      std::array<double, nx * nx>& block) {
    const auto mu = L::template path_row_multipliers<nhN, nshN>(N, M::idxshN, lambda);
    if constexpr (HasSecondDerivatives<M>)
      if (exact_) return exact_->terminal(w + L::x(N), obj_factor, mu, block);
    return difference<nx>(
        w, L::x(N),
        [&](const double* x, std::array<double, nx>& g) { return terminal_gradient(x, obj_factor, mu, g); },
        block);
  }

  const Parameters<M>& params_;
  std::unique_ptr<Integrator<M>[]> integrators_;
  std::unique_ptr<typename ExactNodeHessianFor<M>::type> exact_;  // set for Hessian::exact
};

}  // namespace ocpgen::reference
