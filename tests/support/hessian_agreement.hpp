#pragma once
// The exact Hessian of the Lagrangian against central differences of the exact gradient, both as
// Ipopt sees them (OcpNlp::eval_h's values, lower triangle), at a given primal-dual point.
#include <algorithm>
#include <cmath>
#include <ocpgen_reference/ocp_nlp.hpp>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace hessian_agreement {

namespace ref = ocpgen::reference;

template <class M>
std::vector<double> hessian_values(const std::array<double, M::nx>& x0, const ref::Parameters<M>& params,
                                   const std::vector<double>& w, double obj_factor,
                                   const std::vector<double>& lambda, ref::Hessian method) {
  Ipopt::SmartPtr<ref::OcpNlp<M>> nlp = new ref::OcpNlp<M>(x0, params, ref::constant_guess<M>(x0), method);
  Ipopt::Index n = 0, m = 0, nnz_jac = 0, nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style{};
  nlp->get_nlp_info(n, m, nnz_jac, nnz_h, style);
  std::vector<double> values(static_cast<std::size_t>(nnz_h));
  if (!nlp->eval_h(n, w.data(), true, obj_factor, m, lambda.data(), true, nnz_h, nullptr, nullptr,
                   values.data()))
    throw std::runtime_error("eval_h failed");
  return values;
}

// max |exact - differenced| / max |differenced| over the Hessian's entries.
template <class M>
double relative_difference(const std::array<double, M::nx>& x0, const ref::Parameters<M>& params,
                           const std::vector<double>& w, double obj_factor,
                           const std::vector<double>& lambda) {
  const auto exact = hessian_values<M>(x0, params, w, obj_factor, lambda, ref::Hessian::exact);
  const auto fd = hessian_values<M>(x0, params, w, obj_factor, lambda, ref::Hessian::finite_difference);
  double difference = 0.0, size = 0.0;
  for (std::size_t i = 0; i < fd.size(); ++i) {
    difference = std::max(difference, std::abs(exact[i] - fd[i]));
    size = std::max(size, std::abs(fd[i]));
  }
  return difference / size;
}

// w moved by up to +-radius per entry, and multipliers uniform in [-size, size].
template <class M>
std::pair<std::vector<double>, std::vector<double>> random_point(std::vector<double> w, unsigned seed,
                                                                 double radius, double size) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (double& v : w) v += radius * unit(random);
  std::vector<double> lambda(ref::NlpLayout<M>::m);
  for (double& v : lambda) v = size * unit(random);
  return {std::move(w), std::move(lambda)};
}

// The largest relative_difference at the optimum (objective factor 1, its multipliers) and at
// `points` random_point's around it (seeds 1, 2, ...; objective factor obj_factor).
template <class M>
double largest_relative_difference(const std::array<double, M::nx>& x0, const ref::Parameters<M>& params,
                                   const ref::Solution<M>& optimum, double radius, double size,
                                   double obj_factor, unsigned points = 3) {
  double largest = relative_difference<M>(x0, params, optimum.w, 1.0, optimum.lambda);
  for (unsigned seed = 1; seed <= points; ++seed) {
    const auto [w, lambda] = random_point<M>(optimum.w, seed, radius, size);
    largest = std::max(largest, relative_difference<M>(x0, params, w, obj_factor, lambda));
  }
  return largest;
}

}  // namespace hessian_agreement
