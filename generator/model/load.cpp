#include "model/load.hpp"

#include <cctype>
#include <filesystem>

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

std::optional<ocp::Problem> lower_program(const Program& program, const std::string& path, Diagnostics& diagnostics,
                                          const std::string& name) {
  if (diagnostics.has_errors()) return std::nullopt;  // names and shapes of a broken tree would only add noise
  std::string problem_name = name.empty() ? identifier_from(std::filesystem::path(path).stem().string()) : name;
  return Lowering(program, diagnostics, problem_name, {path, 1, 1}).run();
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
