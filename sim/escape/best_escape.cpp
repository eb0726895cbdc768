#include "best_escape.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/format.h>
#include <utility>
#include <cmath>
#include <limits>
#include <ocpgen_reference/ipopt_session.hpp>
#include <stdexcept>

#include "escape_nlp.hpp"

namespace flight {

namespace {

int intervals(const EscapeProblem& p) {
  const int K = static_cast<int>(std::lround(p.window / p.sample));
  if (K < 1 || p.radius <= 0.0 || p.rk4_steps < 1)
    throw std::invalid_argument("best escape: needs a window of at least one sample and R > 0");
  return K;
}

double min_ratio(const std::vector<State>& x, const EscapeProblem& p) {
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < x.size(); ++k)
    r = std::min(r, std::hypot(x[k][StateIndex::p] - p.centre[0], x[k][StateIndex::p + 1] - p.centre[1],
                               x[k][StateIndex::p + 2] - p.centre[2]) /
                        p.radius);
  return r;
}

// The held manoeuvre as a consistent multiple-shooting guess: each interval's surface rate is the
// held one, cut so the deflection stops at its limit at the interval's end.
struct Guess {
  std::string name;
  std::vector<State> x;
  std::vector<Control> u;
};
Guess manoeuvre_guess(const EscapeProblem& p, const EscapeNlp& nlp, const Manoeuvre& m, int K) {
  Guess g{m.name, {p.x0}, {}};
  for (int k = 0; k < K; ++k) {
    Control u = m.u;
    for (int i = 0; i < 3; ++i) {
      const double d = g.x.back()[StateIndex::u1 + i];
      u[i] = std::clamp(u[i], std::max(-p.du_max[i], (-airframe::u_max - d) / p.sample),
                        std::min(p.du_max[i], (airframe::u_max - d) / p.sample));
    }
    u[3] = std::clamp(u[3], 0.0, 1.0);
    g.u.push_back(u);
    g.x.push_back(nlp.step(g.x.back(), u, k));
  }
  return g;
}

std::vector<State> rollout(const EscapeNlp& nlp, const State& x0, const std::vector<Control>& u) {
  std::vector<State> x{x0};
  for (std::size_t k = 0; k < u.size(); ++k) x.push_back(nlp.step(x.back(), u[k], static_cast<int>(k)));
  return x;
}

ocpgen::reference::Options ipopt_options() {
  ocpgen::reference::Options o;
  o.tol = 1e-7;
  o.max_iter = 300;
  o.lbfgs_history = 6;
  o.hessian = ocpgen::reference::Hessian::limited_memory;
  o.strings["mu_strategy"] = "adaptive";
  return o;
}

}  // namespace

std::vector<Manoeuvre> held_rate_manoeuvres() {
  std::vector<Manoeuvre> all;
  const double r = airframe::du_max;
  for (double aileron : {-r, 0.0, r})
    for (double elevator : {-r, 0.0, r})
      for (double rudder : {-r, 0.0, r})
        all.push_back({fmt::format("held rates {:+.0f} {:+.0f} {:+.0f} deg/s", aileron, elevator, rudder),
                       {aileron, elevator, rudder, 1.0}});
  return all;
}

EscapeResult best_escape(const EscapeProblem& problem, const std::vector<Manoeuvre>& manoeuvres,
                         int starts) {
  const int K = intervals(problem);
  const auto t0 = std::chrono::steady_clock::now();
  ocpgen::reference::IpoptSession session(ipopt_options());
  EscapeResult result;
  result.ratio = -1.0;
  const EscapeNlp stepper(problem, std::vector<State>(K + 1, problem.x0),
                          std::vector<Control>(K, Control{}));
  // Rank the manoeuvres by their own closest approach; Ipopt starts from the best few.
  std::vector<std::pair<double, Guess>> ranked;
  for (const Manoeuvre& m : manoeuvres) {
    Guess g = manoeuvre_guess(problem, stepper, m, K);
    const double r = min_ratio(g.x, problem);
    ranked.emplace_back(std::isfinite(r) ? r : -1.0, std::move(g));
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  if (!ranked.empty()) result.best_start_ratio = ranked.front().first;
  for (std::size_t i = 0; i < ranked.size() && static_cast<int>(i) < starts; ++i) {
    Guess& g = ranked[i].second;
    Ipopt::SmartPtr<EscapeNlp> nlp = new EscapeNlp(problem, std::move(g.x), std::move(g.u));
    const auto run = session.optimize(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
    // Judge the point by its own rollout, so a gap Ipopt left open cannot count.
    const double ratio = min_ratio(rollout(*nlp, problem.x0, nlp->controls()), problem);
    result.solves.push_back({g.name, ranked[i].first, run.status_name, run.iterations, ratio});
    if (std::isfinite(ratio) && ratio > result.ratio) {
      result.ratio = ratio;
      result.controls = nlp->controls();
    }
  }
  if (result.ratio < 0.0) throw std::runtime_error("best escape: no start gave a finite optimum");
  result.replayed_ratio = flown_ratio(problem, result.controls);
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

double flown_ratio(const EscapeProblem& problem, const std::vector<Control>& controls) {
  PlantOptions options;
  options.rel_tol = options.abs_tol = 1e-10;
  options.wind = problem.wind;
  options.model = problem.model;
  const AircraftPlant plant(options);
  const Vec3 bound = problem.du_max;
  const RateBound rates = [bound](double) { return bound; };
  std::vector<State> x{problem.x0};
  for (std::size_t k = 0; k < controls.size(); ++k)
    x.push_back(plant.advance(x.back(), controls[k],
                              problem.t0 + problem.sample * static_cast<double>(k), problem.sample,
                              rates));
  return min_ratio(x, problem);
}

}  // namespace flight
