#pragma once
// The host API: solve one OCP instance of any Model with Ipopt, cold or warm-started, and run
// Ipopt's derivative checker on the NLP.
#include <array>
#include <ocpgen/model.hpp>
#include <ocpgen_reference/ipopt_session.hpp>
#include <ocpgen_reference/ocp_nlp.hpp>
#include <ocpgen_reference/solution.hpp>
#include <stdexcept>

namespace ocpgen::reference {

namespace detail {

template <OcpModel M>
Solution<M> run(IpoptSession& session, const Ipopt::SmartPtr<OcpNlp<M>>& nlp) {
  const RunStatistics run = session.optimize(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
  Solution<M> solution = nlp->solution();
  solution.status = run.status;
  solution.status_name = run.status_name;
  solution.converged = run.converged;
  solution.iterations = run.iterations;
  solution.cpu_time = run.cpu_time;
  return solution;
}

template <OcpModel M>
Options resolved(Options options, Hessian fallback = Hessian::limited_memory) {
  options.hessian = resolve_hessian<M>(options.hessian, fallback);
  return options;
}

}  // namespace detail

// Cold start from a primal guess.
template <OcpModel M>
Solution<M> solve(const std::array<double, M::nx>& x0, const Parameters<M>& params, const Guess<M>& guess,
                  const Options& options = {}) {
  const Options o = detail::resolved<M>(options);
  IpoptSession session(o);
  Ipopt::SmartPtr<OcpNlp<M>> nlp = new OcpNlp<M>(x0, params, guess, o.hessian);
  return detail::run<M>(session, nlp);
}

// Cold start from x_k = x0, u_k = 0.
template <OcpModel M>
Solution<M> solve(const std::array<double, M::nx>& x0, const Parameters<M>& params,
                  const Options& options = {}) {
  return solve<M>(x0, params, constant_guess<M>(x0), options);
}

// Warm start from a previous solution (primal and dual), e.g. of the previous NMPC step or of the
// same problem with slightly different x0 or parameters.
template <OcpModel M>
Solution<M> solve(const std::array<double, M::nx>& x0, const Parameters<M>& params,
                  const Solution<M>& previous, const Options& options = {}) {
  const Options o = detail::resolved<M>(options);
  IpoptSession session(o);
  session.enable_warm_start();
  Ipopt::SmartPtr<OcpNlp<M>> nlp = new OcpNlp<M>(x0, params, constant_guess<M>(x0), o.hessian);
  nlp->warm_start_from(previous);
  return detail::run<M>(session, nlp);
}

// Ipopt's derivative checker (forward differences of f and g against eval_grad_f and eval_jac_g,
// and of the gradients against eval_h if second order, with test.hessian) near the guess; no
// iterations are taken.
template <OcpModel M>
DerivativeCheck check_derivatives(const std::array<double, M::nx>& x0, const Parameters<M>& params,
                                  const Guess<M>& at, const DerivativeTest& test = {}) {
  Options options;
  options.max_iter = 0;
  options.hessian = test.second_order ? test.hessian : Hessian::limited_memory;
  options = detail::resolved<M>(options, Hessian::finite_difference);
  if (test.second_order && options.hessian == Hessian::limited_memory)
    throw std::invalid_argument("the second-order derivative check needs an exact or differenced Hessian");
  IpoptSession session(options);
  session.enable_derivative_check(test);
  Ipopt::SmartPtr<OcpNlp<M>> nlp = new OcpNlp<M>(x0, params, at, options.hessian);
  session.optimize(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
  return session.derivative_check();
}

}  // namespace ocpgen::reference
