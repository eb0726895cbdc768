#include <fmt/format.h>

#include "commands/commands.hpp"
#include "ocp/summary.hpp"

namespace ocpgen::cli {

int run_check(const std::string& model) {
  std::optional<ocp::Problem> problem = load_or_report(model);
  if (!problem) return exit_model_error;
  fmt::print("{}", ocp::summarize(*problem));
  fmt::print("{}: ok\n", model);
  return exit_ok;
}

}  // namespace ocpgen::cli
