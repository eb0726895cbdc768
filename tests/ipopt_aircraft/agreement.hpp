#pragma once
// The acceptance criteria that hold the generated solver's full SQP to Ipopt, for any Model: both
// solve the same NLP from the same guess and parameters, and their answers must agree in the
// primal (1e-6 of each variable's range), the objective (1e-8 relative) and the active set.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <ocpgen/rti.hpp>
#include <ocpgen_reference/solve.hpp>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace agreement {

namespace ref = ocpgen::reference;

template <ocpgen::OcpModel M>
struct Trajectory {
  std::vector<std::array<double, M::nx>> x;  // N+1
  std::vector<std::array<double, M::nu>> u;  // N
};

template <ocpgen::OcpModel M>
Trajectory<M> trajectory_of(const ref::Solution<M>& s) {
  return {s.x, s.u};
}

template <ocpgen::OcpModel M>
Trajectory<M> trajectory_of(const ocpgen::RtiSolver<M>& solver) {
  Trajectory<M> t{std::vector<std::array<double, M::nx>>(M::N + 1), std::vector<std::array<double, M::nu>>(M::N)};
  for (int k = 0; k <= M::N; ++k) t.x[k] = solver.state(k);
  for (int k = 0; k < M::N; ++k) t.u[k] = solver.control(k);
  return t;
}

// L1/L2 penalty of the smallest slacks that make lower <= h <= upper hold (the optimal slacks of
// the NLP at fixed x, u).
inline double optimal_slack_penalty(double h, double lower, double upper, double zl, double zu, double Zl,
                                    double Zu) {
  const double sl = std::max(0.0, lower - h), su = std::max(0.0, h - upper);
  return zl * sl + 0.5 * Zl * sl * sl + zu * su + 0.5 * Zu * su * su;
}

// The NLP objective at (x, u) with the slacks at their optimal values (model.hpp's cost).
template <ocpgen::OcpModel M>
double objective(const Trajectory<M>& t, const ref::Parameters<M>& p) {
  double f = 0.0;
  std::array<double, M::ny> r{}, w{};
  std::array<double, M::ny * M::nx> rx{};
  std::array<double, M::ny * M::nu> ru{};
  std::array<double, M::nh> h{}, lh{}, uh{};
  std::array<double, M::nh * M::nx> hx{};
  std::array<double, M::nh * M::nu> hu{};
  std::array<double, M::nsh> zl{}, zu{}, Zl{}, Zu{};
  for (int k = 0; k < M::N; ++k) {
    M::stage_residual(t.x[k].data(), t.u[k].data(), p[k].data(), r.data(), rx.data(), ru.data());
    M::stage_weights(p[k].data(), w.data());
    for (int i = 0; i < M::ny; ++i) f += 0.5 * w[i] * r[i] * r[i];
    M::stage_constraint(t.x[k].data(), t.u[k].data(), p[k].data(), h.data(), hx.data(), hu.data());
    M::stage_constraint_bounds(p[k].data(), lh.data(), uh.data());
    M::stage_slack_weights(p[k].data(), zl.data(), zu.data(), Zl.data(), Zu.data());
    for (int j = 0; j < M::nsh; ++j) {
      const int i = M::idxsh[j];
      f += optimal_slack_penalty(h[i], lh[i], uh[i], zl[j], zu[j], Zl[j], Zu[j]);
    }
  }
  std::array<double, M::nyN> rN{}, wN{};
  std::array<double, M::nyN * M::nx> rNx{};
  M::terminal_residual(t.x[M::N].data(), p[M::N].data(), rN.data(), rNx.data());
  M::terminal_weights(p[M::N].data(), wN.data());
  for (int i = 0; i < M::nyN; ++i) f += 0.5 * wN[i] * rN[i] * rN[i];
  std::array<double, M::nhN> hN{}, lhN{}, uhN{};
  std::array<double, M::nhN * M::nx> hNx{};
  std::array<double, M::nshN> zlN{}, zuN{}, ZlN{}, ZuN{};
  M::terminal_constraint(t.x[M::N].data(), p[M::N].data(), hN.data(), hNx.data());
  M::terminal_constraint_bounds(p[M::N].data(), lhN.data(), uhN.data());
  M::terminal_slack_weights(p[M::N].data(), zlN.data(), zuN.data(), ZlN.data(), ZuN.data());
  for (int j = 0; j < M::nshN; ++j) {
    const int i = M::idxshN[j];
    f += optimal_slack_penalty(hN[i], lhN[i], uhN[i], zlN[j], zuN[j], ZlN[j], ZuN[j]);
  }
  return f;
}

// Where a constraint stands: on a bound (within activity_tolerance, relative to max(1, |bound|)),
// strictly between, or beyond a bound (a soft row with a positive slack). Bounds beyond 1e19 are
// infinite, as for the reference (docs/reference.md).
enum class Standing { inside, at_lower, at_upper, below, above };
inline constexpr double activity_tolerance = 1e-6;
inline constexpr double infinite_bound = 1e19;

inline Standing standing(double v, double lower, double upper) {
  const auto near = [](double a, double b) {
    return std::abs(b) < infinite_bound && std::abs(a - b) <= activity_tolerance * std::max(1.0, std::abs(b));
  };
  if (near(v, lower)) return Standing::at_lower;
  if (near(v, upper)) return Standing::at_upper;
  if (v < lower) return Standing::below;
  if (v > upper) return Standing::above;
  return Standing::inside;
}

inline const char* name_of(Standing s) {
  switch (s) {
    case Standing::inside: return "inside";
    case Standing::at_lower: return "at lower bound";
    case Standing::at_upper: return "at upper bound";
    case Standing::below: return "below (slack)";
    case Standing::above: return "above (slack)";
  }
  return "?";
}

// Every bound and path row of the NLP with its standing, in a fixed order and with a readable name.
struct Row {
  std::string name;
  int node;
  int index;  // u/x component for a bound, row of h for a path row
  bool path_row;
  Standing standing;
};

template <ocpgen::OcpModel M>
std::vector<Row> active_set(const Trajectory<M>& t, const ref::Parameters<M>& p) {
  std::vector<Row> rows;
  std::array<double, M::nbu> lbu{}, ubu{};
  std::array<double, M::nbx> lbx{}, ubx{};
  std::array<double, M::nh> h{}, lh{}, uh{};
  std::array<double, M::nh * M::nx> hx{};
  std::array<double, M::nh * M::nu> hu{};
  for (int k = 0; k < M::N; ++k) {
    M::control_bounds(p[k].data(), lbu.data(), ubu.data());
    for (int i = 0; i < M::nbu; ++i)
      rows.push_back({"u bound", k, M::idxbu[i], false, standing(t.u[k][M::idxbu[i]], lbu[i], ubu[i])});
    M::stage_constraint(t.x[k].data(), t.u[k].data(), p[k].data(), h.data(), hx.data(), hu.data());
    M::stage_constraint_bounds(p[k].data(), lh.data(), uh.data());
    for (int i = 0; i < M::nh; ++i) rows.push_back({"h row", k, i, true, standing(h[i], lh[i], uh[i])});
  }
  for (int k = 1; k <= M::N; ++k) {
    M::state_bounds(p[k].data(), lbx.data(), ubx.data());
    for (int i = 0; i < M::nbx; ++i)
      rows.push_back({"x bound", k, M::idxbx[i], false, standing(t.x[k][M::idxbx[i]], lbx[i], ubx[i])});
  }
  std::array<double, M::nhN> hN{}, lhN{}, uhN{};
  std::array<double, M::nhN * M::nx> hNx{};
  M::terminal_constraint(t.x[M::N].data(), p[M::N].data(), hN.data(), hNx.data());
  M::terminal_constraint_bounds(p[M::N].data(), lhN.data(), uhN.data());
  for (int i = 0; i < M::nhN; ++i) rows.push_back({"hN row", M::N, i, true, standing(hN[i], lhN[i], uhN[i])});
  return rows;
}

// How far two solutions are apart, by the acceptance criteria.
struct Comparison {
  double primal = 0.0;     // max over all entries of |difference| / the variable's scale
  double objective = 0.0;  // |f_a - f_b| / max(1e-300, |f_a|)
  std::vector<std::string> active_set_differences;
  int active_rows = 0;     // rows of `a` on or beyond a bound
};

// The scale of variable i: its range over the reference trajectory, or a thousandth of its size
// (at least 1e-3) if it barely moves, so a constant variable is not compared to zero.
template <std::size_t n>
std::array<double, n> scales(const std::vector<std::array<double, n>>& v) {
  std::array<double, n> s{};
  for (std::size_t i = 0; i < n; ++i) {
    double lo = v[0][i], hi = v[0][i], size = 0.0;
    for (const auto& e : v) {
      lo = std::min(lo, e[i]);
      hi = std::max(hi, e[i]);
      size = std::max(size, std::abs(e[i]));
    }
    s[i] = std::max(hi - lo, 1e-3 * std::max(1.0, size));
  }
  return s;
}

template <std::size_t n>
double scaled_difference(const std::vector<std::array<double, n>>& a, const std::vector<std::array<double, n>>& b) {
  const std::array<double, n> s = scales(a);
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t i = 0; i < n; ++i) d = std::max(d, std::abs(a[k][i] - b[k][i]) / s[i]);
  return d;
}

// a is the reference (Ipopt); its ranges scale the primal difference.
template <ocpgen::OcpModel M>
Comparison compare(const Trajectory<M>& a, const Trajectory<M>& b, const ref::Parameters<M>& p) {
  Comparison c;
  c.primal = std::max(scaled_difference(a.x, b.x), scaled_difference(a.u, b.u));
  const double fa = objective(a, p), fb = objective(b, p);
  c.objective = std::abs(fa - fb) / std::max(1e-300, std::abs(fa));
  const std::vector<Row> ra = active_set(a, p), rb = active_set(b, p);
  for (std::size_t r = 0; r < ra.size(); ++r) {
    if (ra[r].standing != Standing::inside) ++c.active_rows;
    if (ra[r].standing != rb[r].standing)
      c.active_set_differences.push_back(fmt::format("{} {} at node {}: Ipopt {}, SQP {}", ra[r].name, ra[r].index,
                                                     ra[r].node, name_of(ra[r].standing), name_of(rb[r].standing)));
  }
  return c;
}

// Rows of the solution that stand at (or beyond, for soft rows) a bound, for the scenario checks.
inline int count(const std::vector<Row>& rows, bool path_row, int index, Standing s) {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [&](const Row& r) {
    return r.path_row == path_row && r.index == index && r.standing == s;
  }));
}

// Ipopt settings of the acceptance tests: the exact Hessian (Newton steps: converged to tol 1e-10
// in tens of iterations where L-BFGS takes hundreds on the aircraft; docs/reference.md).
inline ref::Options ipopt_options() {
  ref::Options o;
  o.hessian = ref::Hessian::exact;
  return o;
}

// The QP Hessian of the full SQP (ocpgen::SqpOptions::hessian): Gauss-Newton, plus the path rows'
// curvature, or the Lagrangian's Hessian.
enum class SqpHessian { gauss_newton, constraint_curvature, exact };

// The full SQP from `guess` with the same parameters, to its default KKT tolerance 1e-8 (the
// residual stalls near 3e-10 in double precision).
template <ocpgen::OcpModel M>
std::unique_ptr<ocpgen::RtiWithSqp<M>> sqp_from(const std::array<double, M::nx>& x0, const ref::Parameters<M>& p,
                                               const ref::Guess<M>& guess, ocpgen::Status& status,
                                               SqpHessian hessian = SqpHessian::gauss_newton) {
  auto solver = std::make_unique<ocpgen::RtiWithSqp<M>>();
  using Mode = ocpgen::nlp::HessianMode;
  solver->sqp_options().hessian = hessian == SqpHessian::exact                  ? Mode::exact
                                  : hessian == SqpHessian::constraint_curvature ? Mode::constraint_curvature
                                                                                : Mode::gauss_newton;
  for (int k = 0; k <= M::N; ++k) solver->parameters(k) = p[k];
  for (int k = 0; k <= M::N; ++k) solver->set_state_guess(k, guess.x[k]);
  for (int k = 0; k < M::N; ++k) solver->set_control_guess(k, guess.u[k]);
  solver->sqp_options().max_iterations = 200;
  status = solver->sqp(x0);
  return solver;
}

}  // namespace agreement
