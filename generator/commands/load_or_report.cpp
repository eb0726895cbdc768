#include <fmt/format.h>

#include <cstdio>

#include "commands/commands.hpp"
#include "model/load.hpp"

namespace ocpgen::cli {

std::optional<ocp::Problem> load_or_report(const std::string& path, const std::string& name,
                                           std::vector<std::string>* sources) {
  model::SourceFiles files;
  model::Diagnostics diagnostics;
  std::optional<ocp::Problem> problem = model::load_model(path, files, diagnostics, name);
  if (sources != nullptr) *sources = files.paths();
  if (!problem) {
    std::fputs(diagnostics.render(files).c_str(), stderr);
    fmt::print(stderr, "{}: {} error{}\n", path, diagnostics.error_count(), diagnostics.error_count() == 1 ? "" : "s");
  }
  return problem;
}

}  // namespace ocpgen::cli
