#include <fmt/format.h>

#include <stdexcept>

#include "commands/commands.hpp"
#include "commands/depfile.hpp"
#include "commands/output_folder.hpp"
#include "model/load.hpp"
#ifdef OCPGEN_HAVE_EMITTERS
#include "emit/emit_all.hpp"
#endif

namespace ocpgen::cli {

int run_generate(const GenerateOptions& options) {
  if (!options.name.empty() && model::identifier_from(options.name) != options.name) {
    fmt::print(stderr, "ocpgen generate: --name '{}' is not a C++ identifier\n", options.name);
    return exit_usage;
  }
  std::vector<std::string> read;
  std::optional<ocp::Problem> problem = load_or_report(options.model, options.name, &read);
  if (!problem) return exit_model_error;
#ifdef OCPGEN_HAVE_EMITTERS
  std::vector<emit::GeneratedFile> files = emit::emit_all(*problem);
  try {
    write_folder(options.output, files);
    if (!options.depfile.empty()) {
      std::vector<std::string> outputs;
      for (const emit::GeneratedFile& f : files) outputs.push_back(options.output + "/" + f.path);
      write_depfile(options.depfile, outputs, read);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "ocpgen generate: {} (nothing written)\n", e.what());
    return exit_model_error;
  }
  fmt::print("{}: wrote {} files to {}\n", options.model, files.size(), options.output);
  return exit_ok;
#else
  fmt::print(stderr, "ocpgen generate: this ocpgen was built without the emitters (target ocpgen_emitters)\n");
  return exit_model_error;
#endif
}

}  // namespace ocpgen::cli
