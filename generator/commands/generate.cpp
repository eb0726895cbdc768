#include <fmt/format.h>

#include <stdexcept>

#include "commands/commands.hpp"
#include "commands/depfile.hpp"
#include "commands/output_folder.hpp"
#include "model/cpp_names.hpp"
#include "emit/emit_all.hpp"
#include "model/load.hpp"

namespace ocpgen::cli {

namespace {

// The output folder is the user's argument: whatever stops it is a usage error.
int refuse_output(const std::exception& e) {
  fmt::print(stderr, "ocpgen generate: {} (nothing written)\n", e.what());
  return exit_usage;
}

}  // namespace

int run_generate(const GenerateOptions& options) {
  if (!options.name.empty() && model::identifier_from(options.name) != options.name) {
    fmt::print(stderr, "ocpgen generate: --name '{}' is not a C++ identifier\n", options.name);
    return exit_usage;
  }
  if (std::optional<std::string> clash = model::cpp_name_clash(options.name); !options.name.empty() && clash) {
    fmt::print(stderr, "ocpgen generate: --name '{}' {}\n", options.name, *clash);
    return exit_usage;
  }
  std::vector<std::string> sources;
  std::optional<ocp::Problem> problem = load_or_report(options.model, options.name, &sources);
  if (!problem) return exit_model_error;
  problem->precision = options.precision == "float" ? ocp::Precision::float_ : ocp::Precision::double_;
  const std::vector<std::filesystem::path> keep(sources.begin(), sources.end());
  try {
    check_output_folder(options.output, keep);  // before the (slow) emission
  } catch (const std::exception& e) {
    return refuse_output(e);
  }
  std::vector<emit::GeneratedFile> files = emit::emit_all(*problem);
  try {
    write_folder(options.output, files, keep);
    if (!options.depfile.empty()) {
      std::vector<std::string> outputs;
      for (const emit::GeneratedFile& f : files) outputs.push_back(options.output + "/" + f.path);
      write_depfile(options.depfile, outputs, sources);
    }
  } catch (const std::exception& e) {
    return refuse_output(e);
  }
  fmt::print("{}: wrote {} files to {}\n", options.model, files.size() + 1, options.output);
  return exit_ok;
}

}  // namespace ocpgen::cli
