#include "ipopt_qp.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <vector>

namespace ocpgen::qp::test {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// TNLP over the structural nonzeros of G and of the lower triangle of H (the data are constant, so
// the patterns are taken once; dense patterns made MUMPS take a minute on the aircraft QPs).
class SparseQpNlp : public Ipopt::TNLP {
 public:
  SparseQpNlp(const FullSpaceQp& qp, IpoptQpResult& out) : qp_(qp), out_(out) {
    for (Index i = 0; i < qp.G.rows(); ++i)
      for (Index j = 0; j < qp.G.cols(); ++j)
        if (qp.G(i, j) != 0.0) jac_.push_back({i, j});
    for (Index i = 0; i < qp.H.rows(); ++i)
      for (Index j = 0; j <= i; ++j)
        if (qp.H(i, j) != 0.0) hess_.push_back({i, j});
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Index>(qp_.c.size());
    m = static_cast<Index>(qp_.gl.size());
    nnz_jac = static_cast<Index>(jac_.size());
    nnz_h = static_cast<Index>(hess_.size());
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) xl[i] = qp_.zl(i), xu[i] = qp_.zu(i);
    for (Index i = 0; i < m; ++i) gl[i] = qp_.gl(i), gu[i] = qp_.gu(i);
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = 0.0;
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    const Eigen::Map<const Eigen::VectorXd> z(x, n);
    f = 0.5 * z.dot(qp_.H * z) + qp_.c.dot(z);
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    Eigen::Map<Eigen::VectorXd>(g, n) = qp_.H * Eigen::Map<const Eigen::VectorXd>(x, n) + qp_.c;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    Eigen::Map<Eigen::VectorXd>(g, m) = qp_.G * Eigen::Map<const Eigen::VectorXd>(x, n);
    return true;
  }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* row, Index* col,
                  Number* values) override {
    fill(jac_, qp_.G, 1.0, row, col, values);
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* row, Index* col, Number* values) override {
    fill(hess_, qp_.H, obj_factor, row, col, values);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* zl,
                         const Number* zu, Index m, const Number*, const Number* lambda,
                         Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    // an acceptable point meets the tight acceptable_* tolerances set in solve_with_ipopt
    out_.solved = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    out_.z = Eigen::Map<const Eigen::VectorXd>(x, n);
    out_.z_lower = Eigen::Map<const Eigen::VectorXd>(zl, n);
    out_.z_upper = Eigen::Map<const Eigen::VectorXd>(zu, n);
    out_.lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    out_.objective = obj + qp_.c0;
  }

 private:
  struct Entry {
    Index row, col;
  };
  static void fill(const std::vector<Entry>& pattern, const Eigen::MatrixXd& m, double factor,
                   Index* row, Index* col, Number* values) {
    for (std::size_t e = 0; e < pattern.size(); ++e) {
      if (values) values[e] = factor * m(pattern[e].row, pattern[e].col);
      else row[e] = pattern[e].row, col[e] = pattern[e].col;
    }
  }

  const FullSpaceQp& qp_;
  IpoptQpResult& out_;
  std::vector<Entry> jac_, hess_;
};

}  // namespace

IpoptQpResult solve_with_ipopt(const FullSpaceQp& qp) {
  IpoptQpResult result;
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = new SparseQpNlp(qp, result);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-12);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-12);
  app->Options()->SetNumericValue("dual_inf_tol", 1e-12);
  app->Options()->SetNumericValue("compl_inf_tol", 1e-12);
  // Ipopt's own 1e-12 is out of reach when the multipliers are 1e4 (aircraft U-turn): accept a
  // point that stalls at these, still far tighter than the comparisons made with it
  app->Options()->SetNumericValue("acceptable_tol", 1e-10);
  app->Options()->SetNumericValue("acceptable_constr_viol_tol", 1e-10);
  app->Options()->SetNumericValue("acceptable_dual_inf_tol", 1e-8);
  app->Options()->SetNumericValue("acceptable_compl_inf_tol", 1e-10);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);  // exact bounds, for 1e-8 objectives
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetIntegerValue("max_iter", 500);
  if (app->Initialize() != Ipopt::Solve_Succeeded) return result;
  app->OptimizeTNLP(nlp);
  return result;
}

}  // namespace ocpgen::qp::test
