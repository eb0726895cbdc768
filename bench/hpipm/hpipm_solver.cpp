#include "hpipm_solver.hpp"

#include <cstdlib>

#include <hpipm_d_ocp_qp.h>
#include <hpipm_d_ocp_qp_dim.h>
#include <hpipm_d_ocp_qp_ipm.h>
#include <hpipm_d_ocp_qp_sol.h>
#include <hpipm_d_part_cond.h>

namespace ocpgen::bench::hpipm {

// HPIPM's setters take non-const pointers but do not write through them.
namespace {
double* in(const Values& v) { return const_cast<double*>(v.data()); }
int* in(const std::vector<int>& v) { return const_cast<int*>(v.data()); }

void set_dims(const Problem& p, d_ocp_qp_dim& dim) {
  for (int k = 0; k <= p.N(); ++k) {
    const Stage& s = p.stages[static_cast<std::size_t>(k)];
    d_ocp_qp_dim_set_nx(k, s.nx, &dim), d_ocp_qp_dim_set_nu(k, s.nu, &dim);
    d_ocp_qp_dim_set_nbx(k, s.nbx, &dim), d_ocp_qp_dim_set_nbu(k, s.nbu, &dim);
    d_ocp_qp_dim_set_ng(k, s.ng, &dim), d_ocp_qp_dim_set_ns(k, s.ns, &dim);
  }
}

void set_dynamics_and_controls(int k, const Stage& s, d_ocp_qp& qp) {
  if (s.nx > 0) d_ocp_qp_set_A(k, in(s.A), &qp), d_ocp_qp_set_S(k, in(s.S), &qp);
  d_ocp_qp_set_B(k, in(s.B), &qp), d_ocp_qp_set_b(k, in(s.b), &qp);
  d_ocp_qp_set_R(k, in(s.R), &qp), d_ocp_qp_set_r(k, in(s.r), &qp);
  d_ocp_qp_set_idxbu(k, in(s.idxbu), &qp);
  d_ocp_qp_set_lbu(k, in(s.lbu), &qp), d_ocp_qp_set_ubu(k, in(s.ubu), &qp);
  d_ocp_qp_set_lbu_mask(k, in(s.lbu_mask), &qp), d_ocp_qp_set_ubu_mask(k, in(s.ubu_mask), &qp);
  d_ocp_qp_set_D(k, in(s.D), &qp);
}

void set_states_and_rows(int k, const Stage& s, d_ocp_qp& qp) {
  if (s.nx > 0) {
    d_ocp_qp_set_Q(k, in(s.Q), &qp), d_ocp_qp_set_q(k, in(s.q), &qp);
    d_ocp_qp_set_idxbx(k, in(s.idxbx), &qp);
    d_ocp_qp_set_lbx(k, in(s.lbx), &qp), d_ocp_qp_set_ubx(k, in(s.ubx), &qp);
    d_ocp_qp_set_lbx_mask(k, in(s.lbx_mask), &qp), d_ocp_qp_set_ubx_mask(k, in(s.ubx_mask), &qp);
    d_ocp_qp_set_C(k, in(s.C), &qp);
  }
  d_ocp_qp_set_lg(k, in(s.lg), &qp), d_ocp_qp_set_ug(k, in(s.ug), &qp);
  d_ocp_qp_set_lg_mask(k, in(s.lg_mask), &qp), d_ocp_qp_set_ug_mask(k, in(s.ug_mask), &qp);
  d_ocp_qp_set_Zl(k, in(s.Zl), &qp), d_ocp_qp_set_Zu(k, in(s.Zu), &qp);
  d_ocp_qp_set_zl(k, in(s.zl), &qp), d_ocp_qp_set_zu(k, in(s.zu), &qp);
  d_ocp_qp_set_idxs_rev(k, in(s.idxs_rev), &qp);
  d_ocp_qp_set_lls(k, in(s.lls), &qp), d_ocp_qp_set_lus(k, in(s.lus), &qp);
}

hpipm_mode hpipm_mode_of(Mode mode) {
  switch (mode) {
    case Mode::speed_abs: return SPEED_ABS;
    case Mode::speed: return SPEED;
    case Mode::balance: return BALANCE;
    case Mode::robust: return ROBUST;
  }
  return SPEED_ABS;
}
}  // namespace

struct Solver::Impl {
  std::vector<void*> memory;
  d_ocp_qp_dim dim{}, cdim{};
  d_ocp_qp qp{}, cqp{};
  d_ocp_qp_sol sol{}, csol{};
  d_part_cond_qp_arg cond_arg{};
  d_part_cond_qp_ws cond_ws{};
  std::vector<int> block_size;
  d_ocp_qp_ipm_arg arg{};
  d_ocp_qp_ipm_ws ws{};
  bool condensed = false;

  void* allocate(hpipm_size_t bytes) { return memory.emplace_back(std::malloc(bytes)); }
  ~Impl() {
    for (void* m : memory) std::free(m);
  }
  void create_qp(const Problem& p);
  d_ocp_qp_dim* create_condensing(int N, int stages);
  void create_ipm(d_ocp_qp_dim* solved, Mode mode, double tolerance);
};

void Solver::Impl::create_qp(const Problem& p) {
  const int N = p.N();
  d_ocp_qp_dim_create(N, &dim, allocate(d_ocp_qp_dim_memsize(N)));
  set_dims(p, dim);
  d_ocp_qp_create(&dim, &qp, allocate(d_ocp_qp_memsize(&dim)));
  for (int k = 0; k < N; ++k) set_dynamics_and_controls(k, p.stages[static_cast<std::size_t>(k)], qp);
  for (int k = 0; k <= N; ++k) set_states_and_rows(k, p.stages[static_cast<std::size_t>(k)], qp);
  d_ocp_qp_sol_create(&dim, &sol, allocate(d_ocp_qp_sol_memsize(&dim)));
}

d_ocp_qp_dim* Solver::Impl::create_condensing(int N, int stages) {
  condensed = true;
  d_ocp_qp_dim_create(stages, &cdim, allocate(d_ocp_qp_dim_memsize(stages)));
  block_size.resize(static_cast<std::size_t>(N + 1));
  d_part_cond_qp_compute_block_size(N, stages, block_size.data());
  d_part_cond_qp_compute_dim(&dim, block_size.data(), &cdim);
  d_ocp_qp_create(&cdim, &cqp, allocate(d_ocp_qp_memsize(&cdim)));
  d_ocp_qp_sol_create(&cdim, &csol, allocate(d_ocp_qp_sol_memsize(&cdim)));
  d_part_cond_qp_arg_create(stages, &cond_arg, allocate(d_part_cond_qp_arg_memsize(stages)));
  d_part_cond_qp_arg_set_default(&cond_arg);
  d_part_cond_qp_ws_create(&dim, block_size.data(), &cdim, &cond_arg, &cond_ws,
                           allocate(d_part_cond_qp_ws_memsize(&dim, block_size.data(), &cdim, &cond_arg)));
  return &cdim;
}

void Solver::Impl::create_ipm(d_ocp_qp_dim* solved, Mode mode, double tolerance) {
  d_ocp_qp_ipm_arg_create(solved, &arg, allocate(d_ocp_qp_ipm_arg_memsize(solved)));
  d_ocp_qp_ipm_arg_set_default(hpipm_mode_of(mode), &arg);
  int max_iterations = 50;
  d_ocp_qp_ipm_arg_set_tol_stat(&tolerance, &arg), d_ocp_qp_ipm_arg_set_tol_eq(&tolerance, &arg);
  d_ocp_qp_ipm_arg_set_tol_ineq(&tolerance, &arg), d_ocp_qp_ipm_arg_set_tol_comp(&tolerance, &arg);
  d_ocp_qp_ipm_arg_set_iter_max(&max_iterations, &arg);
  d_ocp_qp_ipm_ws_create(solved, &arg, &ws, allocate(d_ocp_qp_ipm_ws_memsize(solved, &arg)));
}

Solver::Solver(const Problem& problem, int condensed_stages, Mode mode, double tolerance)
    : impl_(std::make_unique<Impl>()) {
  impl_->create_qp(problem);
  const bool condense = condensed_stages > 0 && condensed_stages < problem.N();
  impl_->create_ipm(condense ? impl_->create_condensing(problem.N(), condensed_stages) : &impl_->dim, mode,
                    tolerance);
}

Solver::~Solver() = default;

int Solver::solve() {
  Impl& s = *impl_;
  if (s.condensed) {
    d_part_cond_qp_cond(&s.qp, &s.cqp, &s.cond_arg, &s.cond_ws);
    d_ocp_qp_ipm_solve(&s.cqp, &s.csol, &s.arg, &s.ws);
    d_part_cond_qp_expand_sol(&s.qp, &s.csol, &s.sol, &s.cond_arg, &s.cond_ws);
  } else {
    d_ocp_qp_ipm_solve(&s.qp, &s.sol, &s.arg, &s.ws);
  }
  int status = 0;
  d_ocp_qp_ipm_get_status(&s.ws, &status);
  return status;
}

int Solver::iterations() const {
  int it = 0;
  d_ocp_qp_ipm_get_iter(&impl_->ws, &it);
  return it;
}

std::vector<double> Solver::u0() const {
  std::vector<double> u(static_cast<std::size_t>(impl_->dim.nu[0]));
  d_ocp_qp_sol_get_u(0, &impl_->sol, u.data());
  return u;
}

}  // namespace ocpgen::bench::hpipm
