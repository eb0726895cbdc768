#include <algorithm>
#include <coin/IpJournalist.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <cstdarg>
#include <cstdio>
#include <ocpgen_reference/ipopt_session.hpp>
#include <regex>
#include <stdexcept>

namespace ocpgen::reference {
namespace {

// An Ipopt journal that appends everything it accepts to a string.
class StringJournal final : public Ipopt::Journal {
 public:
  explicit StringJournal(std::shared_ptr<std::string> text)
      : Ipopt::Journal("ocpgen_reference_log", Ipopt::J_WARNING), text_(std::move(text)) {}

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override { *text_ += str; }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* format, va_list ap) override {
    va_list copy;
    va_copy(copy, ap);
    const int size = std::vsnprintf(nullptr, 0, format, copy);
    va_end(copy);
    if (size <= 0) return;
    std::string line(static_cast<std::size_t>(size) + 1, '\0');
    std::vsnprintf(line.data(), line.size(), format, ap);
    line.pop_back();
    *text_ += line;
  }
  void FlushBufferImpl() override {}

 private:
  std::shared_ptr<std::string> text_;
};

// Ipopt's setters return false for an unknown option or a value out of range.
void require(bool accepted, const std::string& name) {
  if (!accepted) throw std::invalid_argument("Ipopt rejected the option " + name);
}

}  // namespace

IpoptSession::IpoptSession(const Options& options)
    : app_(new Ipopt::IpoptApplication(options.print_level > 0)) {
  Ipopt::OptionsList& o = *app_->Options();
  require(o.SetIntegerValue("print_level", options.print_level), "print_level");
  require(o.SetStringValue("sb", "yes"), "sb");
  require(o.SetNumericValue("tol", options.tol), "tol");
  require(o.SetIntegerValue("max_iter", options.max_iter), "max_iter");
  // solve() resolves Hessian::automatic for the model; the session cannot.
  if (options.hessian == Hessian::automatic)
    throw std::invalid_argument("IpoptSession: resolve Hessian::automatic with resolve_hessian first");
  const bool limited_memory = options.hessian == Hessian::limited_memory;
  require(o.SetStringValue("hessian_approximation", limited_memory ? "limited-memory" : "exact"),
          "hessian_approximation");
  require(o.SetIntegerValue("limited_memory_max_history", options.lbfgs_history),
          "limited_memory_max_history");
  // Ipopt relaxes every bound by 1e-8 relative and later projects the variables back onto the
  // original bounds, which breaks the equality rows by up to that much: keep the bounds exact.
  require(o.SetNumericValue("bound_relax_factor", 0.0), "bound_relax_factor");
  for (const auto& [name, value] : options.strings) require(o.SetStringValue(name, value), name);
  for (const auto& [name, value] : options.numbers) require(o.SetNumericValue(name, value), name);
  for (const auto& [name, value] : options.integers) require(o.SetIntegerValue(name, value), name);
  if (app_->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt: invalid options");
}

IpoptSession::~IpoptSession() = default;

void IpoptSession::enable_warm_start() {
  Ipopt::OptionsList& o = *app_->Options();
  require(o.SetStringValue("warm_start_init_point", "yes"), "warm_start_init_point");
  require(o.SetNumericValue("warm_start_bound_push", 1e-9), "warm_start_bound_push");
  require(o.SetNumericValue("warm_start_bound_frac", 1e-9), "warm_start_bound_frac");
  require(o.SetNumericValue("warm_start_slack_bound_push", 1e-9), "warm_start_slack_bound_push");
  require(o.SetNumericValue("warm_start_slack_bound_frac", 1e-9), "warm_start_slack_bound_frac");
  require(o.SetNumericValue("warm_start_mult_bound_push", 1e-9), "warm_start_mult_bound_push");
  require(o.SetNumericValue("mu_init", 1e-6), "mu_init");
}

void IpoptSession::enable_derivative_check(const DerivativeTest& test) {
  Ipopt::OptionsList& o = *app_->Options();
  require(o.SetStringValue("derivative_test", test.second_order ? "second-order" : "first-order"),
          "derivative_test");
  require(o.SetNumericValue("point_perturbation_radius", test.radius), "point_perturbation_radius");
  require(o.SetNumericValue("derivative_test_tol", test.tolerance), "derivative_test_tol");
  if (!log_) {
    log_ = std::make_shared<std::string>();
    Ipopt::SmartPtr<Ipopt::Journal> journal = new StringJournal(log_);
    journal->SetAllPrintLevels(Ipopt::J_WARNING);  // the checker reports errors at J_WARNING
    app_->Jnlst()->AddJournal(journal);
  }
}

RunStatistics IpoptSession::optimize(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp) {
  if (log_) log_->clear();
  RunStatistics run;
  const Ipopt::ApplicationReturnStatus status = app_->OptimizeTNLP(nlp);
  run.status = static_cast<int>(status);
  run.status_name = status_name(status);
  run.converged = status == Ipopt::Solve_Succeeded;
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app_->Statistics(); Ipopt::IsValid(stats)) {
    run.iterations = stats->IterationCount();
    run.cpu_time = stats->TotalCpuTime();
  }
  return run;
}

DerivativeCheck IpoptSession::derivative_check() const {
  if (!log_) throw std::logic_error("derivative check was not enabled");
  const std::string& log = *log_;
  DerivativeCheck check;
  std::smatch match;
  std::size_t end = std::string::npos;
  if (std::regex_search(log, match, std::regex("Derivative checker detected ([0-9]+) error"))) {
    check.errors = std::stoi(match[1]);
    end = static_cast<std::size_t>(match.position(0) + match.length(0));
  } else if (const std::size_t ok = log.find("No errors detected by derivative checker");
             ok != std::string::npos) {
    end = ok;
  } else {
    throw std::runtime_error("Ipopt's derivative checker did not report");
  }
  // Keep the checker's own lines, not the solver statistics that follow.
  const std::size_t start = std::min(log.find("Starting derivative checker"), end);
  check.log = log.substr(start, log.find('\n', end) - start) + "\n";
  return check;
}

std::string status_name(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "unknown";
}

}  // namespace ocpgen::reference
