// ocpgen: model file -> checked problem -> generated NMPC solver (docs/architecture.md).
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "commands/commands.hpp"
#include "expr/graph.hpp"
#include "model/diagnostics.hpp"

namespace {

// CLI11 answers a misspelt command with "A subcommand is required": name it and suggest the
// closest command instead.
std::optional<int> refuse_unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands({})) names.push_back(command->get_name());
  const std::string word = argv[1];
  if (std::find(names.begin(), names.end(), word) != names.end()) return std::nullopt;
  std::string hint = ocpgen::model::closest_name(word, names);
  fmt::print(stderr, "ocpgen: unknown command '{}'{}; the commands are {}\nRun with --help for more information.\n",
             word, hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint), fmt::join(names, ", "));
  return ocpgen::cli::exit_usage;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ocpgen::cli;
  CLI::App app{"ocpgen: generates a real-time NMPC solver from an optimal control model file"};
  app.set_version_flag("--version", std::string("ocpgen ") + OCPGEN_VERSION);
  app.require_subcommand(1);

  GenerateOptions generate;
  CLI::App* generate_command = app.add_subcommand("generate", "write the generated solver for MODEL into DIR");
  generate_command->add_option("model", generate.model, "model file (.ocp)")->required();
  generate_command->add_option("-o,--output", generate.output, "output folder (replaced as a whole on success)")->required();
  generate_command->add_option("--name", generate.name, "C++ namespace of the generated code (default: the file's stem)");
  generate_command->add_option("--depfile", generate.depfile, "also write FILE: the generated files' dependencies (Makefile syntax)");
  generate_command->add_option("--precision", generate.precision, "scalar type of the generated solver: double (default) or float")
      ->check(CLI::IsMember({"double", "float"}));

  std::string check_model;
  CLI::App* check_command = app.add_subcommand("check", "check MODEL and print its sizes, sparsity and operation counts");
  check_command->add_option("model", check_model, "model file (.ocp)")->required();

  EvalOptions eval;
  CLI::App* eval_command = app.add_subcommand("eval", "evaluate the ODE and named expressions at a point (JSON)");
  eval_command->add_option("model", eval.model, "model file (.ocp)")->required();
  eval_command->add_option("--state", eval.state, "x as v1,v2,... (nx values)")->required();
  eval_command->add_option("--control", eval.control, "u as v1,v2,... (nu values; default zeros)");
  eval_command->add_option("--param", eval.params, "name=v1,v2,... (repeatable; other parameters keep their defaults)");
  eval_command->add_option("--print", eval.print, "names to print: lets, states, controls, parameters (comma-separated)");

  if (std::optional<int> status = refuse_unknown_command(app, argc, argv)) return *status;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 exits with 100+ for usage errors; ocpgen's convention is 2 (0 for --help, --version).
    return app.exit(e) == 0 ? exit_ok : exit_usage;
  }
  try {
    if (*generate_command) return run_generate(generate);
    if (*check_command) return run_check(check_model);
    return run_eval(eval);
  } catch (const ocpgen::expr::LimitExceeded& e) {  // in the derivatives, after the model itself checked
    fmt::print(stderr, "ocpgen: error: the model is too large: {} (see Limits in docs/language.md)\n", e.what());
    return exit_model_error;
  } catch (const std::exception& e) {
    fmt::print(stderr, "ocpgen: error: {}\n", e.what());
    return exit_model_error;
  }
}
