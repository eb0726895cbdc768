#include "escape_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flight {

namespace {
constexpr double inf = 1e20;  // Ipopt's infinity (its nlp_*_bound_inf default to +-1e19)

double distance_squared(const State& x, const EscapeProblem& p) {
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i) d2 += std::pow(x[StateIndex::p + i] - p.centre[i], 2);
  return d2 / (p.radius * p.radius);
}
}  // namespace

EscapeNlp::EscapeNlp(const EscapeProblem& problem, std::vector<State> x_guess,
                     std::vector<Control> u_guess)
    : problem_(problem),
      K_(static_cast<int>(u_guess.size())),
      x_(std::move(x_guess)),
      u_(std::move(u_guess)) {
  s_ = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= K_; ++k) s_ = std::min(s_, distance_squared(x_[k], problem_));
  s_ *= 0.9;  // strictly inside the distance rows
}

State EscapeNlp::step(const State& x, const Control& u, int k) const {
  const double h = problem_.sample / problem_.rk4_steps;
  const Vec3 rates{u[0], u[1], u[2]};
  double t = problem_.t0 + problem_.sample * k;
  const auto f = [&](const State& s, double time) {
    return derivative(s, rates, u[3], problem_.wind.at(time), problem_.model);
  };
  const auto axpy = [](const State& a, double c, const State& b) {
    State r;
    for (int i = 0; i < nx; ++i) r[i] = a[i] + c * b[i];
    return r;
  };
  State s = x;
  for (int j = 0; j < problem_.rk4_steps; ++j) {  // classical RK4
    const State k1 = f(s, t), k2 = f(axpy(s, 0.5 * h, k1), t + 0.5 * h),
                k3 = f(axpy(s, 0.5 * h, k2), t + 0.5 * h), k4 = f(axpy(s, h, k3), t + h);
    for (int i = 0; i < nx; ++i) s[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    t += h;
  }
  return s;
}

double EscapeNlp::ratio() const { return std::sqrt(std::max(s_, 0.0)); }

void EscapeNlp::unpack(const Ipopt::Number* w, State& x, Control& u, int k) const {
  std::copy(w + x_offset(k), w + x_offset(k) + nx, x.begin());
  std::copy(w + u_offset(k), w + u_offset(k) + nu, u.begin());
}

bool EscapeNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac,
                             Ipopt::Index& nnz_h, IndexStyleEnum& style) {
  n = s_offset() + 1;
  m = K_ * nx + K_;
  nnz_jac = K_ * (nx * nz + nx) + K_ * 4;
  nnz_h = 0;  // limited-memory Hessian
  style = C_STYLE;
  return true;
}

bool EscapeNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  std::fill(x_l, x_l + n, -inf);
  std::fill(x_u, x_u + n, inf);
  for (int i = 0; i < nx; ++i) x_l[i] = x_u[i] = problem_.x0[i];
  for (int k = 1; k <= K_; ++k) {
    for (int i = 0; i < 3; ++i) {
      x_l[x_offset(k) + StateIndex::u1 + i] = -airframe::u_max;
      x_u[x_offset(k) + StateIndex::u1 + i] = airframe::u_max;
    }
    x_l[x_offset(k) + StateIndex::u4] = 0.0;
    x_u[x_offset(k) + StateIndex::u4] = 1.0;
  }
  for (int k = 0; k < K_; ++k) {
    for (int i = 0; i < 3; ++i) {
      x_l[u_offset(k) + i] = -problem_.du_max[i];
      x_u[u_offset(k) + i] = problem_.du_max[i];
    }
    x_l[u_offset(k) + 3] = 0.0;
    x_u[u_offset(k) + 3] = 1.0;
  }
  std::fill(g_l, g_l + K_ * nx, 0.0);
  std::fill(g_u, g_u + K_ * nx, 0.0);
  std::fill(g_l + K_ * nx, g_l + m, 0.0);
  std::fill(g_u + K_ * nx, g_u + m, inf);
  return true;
}

bool EscapeNlp::get_starting_point(Ipopt::Index, bool, Ipopt::Number* w, bool, Ipopt::Number*,
                                   Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) {
  for (int k = 0; k <= K_; ++k) std::copy(x_[k].begin(), x_[k].end(), w + x_offset(k));
  for (int k = 0; k < K_; ++k) std::copy(u_[k].begin(), u_[k].end(), w + u_offset(k));
  w[s_offset()] = s_;
  return true;
}

bool EscapeNlp::eval_f(Ipopt::Index, const Ipopt::Number* w, bool, Ipopt::Number& obj) {
  obj = -w[s_offset()];
  return true;
}

bool EscapeNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* grad) {
  std::fill(grad, grad + n, 0.0);
  grad[s_offset()] = -1.0;
  return true;
}

bool EscapeNlp::eval_g(Ipopt::Index, const Ipopt::Number* w, bool, Ipopt::Index,
                       Ipopt::Number* g) {
  State x, next;
  Control u;
  for (int k = 0; k < K_; ++k) {
    unpack(w, x, u, k);
    const State f = step(x, u, k);
    std::copy(w + x_offset(k + 1), w + x_offset(k + 1) + nx, next.begin());
    for (int i = 0; i < nx; ++i) g[k * nx + i] = f[i] - next[i];
    g[K_ * nx + k] = distance_squared(next, problem_) - w[s_offset()];
  }
  return true;
}

bool EscapeNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* w, bool, Ipopt::Index,
                           Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                           Ipopt::Number* values) {
  int e = 0;
  const double r2 = problem_.radius * problem_.radius;
  for (int k = 0; k < K_; ++k) {
    State x;
    Control u;
    if (values) unpack(w, x, u, k);
    const State base = values ? step(x, u, k) : State{};
    for (int c = 0; c < nz; ++c) {  // column c of dF/d(x_k, u_k)
      State column{};
      if (values) {
        State xp = x;
        Control up = u;
        double& z = c < nx ? xp[c] : up[c - nx];
        const double h = 1e-7 * std::max(1.0, std::abs(z));
        z += h;
        const State f = step(xp, up, k);
        for (int i = 0; i < nx; ++i) column[i] = (f[i] - base[i]) / h;
      }
      const int col = c < nx ? x_offset(k) + c : u_offset(k) + c - nx;
      for (int i = 0; i < nx; ++i, ++e) {
        if (values) values[e] = column[i];
        else iRow[e] = k * nx + i, jCol[e] = col;
      }
    }
    for (int i = 0; i < nx; ++i, ++e) {
      if (values) values[e] = -1.0;
      else iRow[e] = k * nx + i, jCol[e] = x_offset(k + 1) + i;
    }
  }
  for (int k = 0; k < K_; ++k) {
    const int row = K_ * nx + k;
    for (int i = 0; i < 3; ++i, ++e) {
      const int col = x_offset(k + 1) + StateIndex::p + i;
      if (values) values[e] = 2.0 * (w[col] - problem_.centre[i]) / r2;
      else iRow[e] = row, jCol[e] = col;
    }
    if (values) values[e] = -1.0;
    else iRow[e] = row, jCol[e] = s_offset();
    ++e;
  }
  return true;
}

void EscapeNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* w,
                                  const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                                  const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                                  const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  for (int k = 0; k <= K_; ++k) std::copy(w + x_offset(k), w + x_offset(k) + nx, x_[k].begin());
  for (int k = 0; k < K_; ++k) std::copy(w + u_offset(k), w + u_offset(k) + nu, u_[k].begin());
  s_ = w[s_offset()];
}

}  // namespace flight
