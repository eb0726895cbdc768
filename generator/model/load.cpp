#include "model/load.hpp"

#include <fmt/format.h>

#include <cctype>
#include <filesystem>

#include "model/cpp_names.hpp"
#include "model/lowering.hpp"
#include "model/parser.hpp"

namespace ocpgen::model {

std::string identifier_from(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out.insert(out.begin(), '_');
  return out;
}

namespace {

std::optional<ocp::Problem> lower_checked(const Program& program, const std::string& path, Diagnostics& diagnostics,
                                          const std::string& name) {
  // Statements that parsed are still checked after a syntax error elsewhere (names the broken
  // statements declare are known to be missing, so their uses add no noise), unless the input is
  // garbage enough to have used up the errors.
  if (diagnostics.too_many() || (diagnostics.has_errors() && program.statements.empty())) return std::nullopt;
  std::string problem_name = name.empty() ? identifier_from(std::filesystem::path(path).stem().string()) : name;
  if (std::optional<std::string> clash = cpp_name_clash(problem_name)) {
    diagnostics.error({path, 0, 0}, fmt::format("the model's name '{}' (its namespace in the generated code) {}: "
                                                "rename the file or give --name", problem_name, *clash));
    return std::nullopt;
  }
  return Lowering(program, diagnostics, problem_name, {path, 1, 1}).run();
}

std::optional<ocp::Problem> lower_program(const Program& program, const std::string& path, Diagnostics& diagnostics,
                                          const std::string& name) {
  std::optional<ocp::Problem> problem = lower_checked(program, path, diagnostics, name);
  diagnostics.sort_by_location();
  if (diagnostics.has_errors()) return std::nullopt;
  return problem;
}

}  // namespace

std::optional<ocp::Problem> load_model(const std::string& path, SourceFiles& files, Diagnostics& diagnostics,
                                       const std::string& name) {
  Program program = parse_file(path, files, diagnostics);
  return lower_program(program, path, diagnostics, name);
}

std::optional<ocp::Problem> load_model_text(const std::string& path, const std::string& text, SourceFiles& files,
                                            Diagnostics& diagnostics, const std::string& name) {
  files.add(path, text);
  Program program = parse_text(path, files, diagnostics);
  return lower_program(program, path, diagnostics, name);
}

}  // namespace ocpgen::model
