#include "emit/emit_all.hpp"

#include "emit/c_api_emitter.hpp"
#include "emit/model_emitter.hpp"
#include "emit/reference_emitter.hpp"
#include "emit/solver_emitter.hpp"

namespace ocpgen::emit {

std::vector<GeneratedFile> emit_all(const ocp::Problem& problem) {
  std::vector<GeneratedFile> files = emit_model(problem);
  for (GeneratedFile& f : emit_solver(problem)) files.push_back(std::move(f));
  for (GeneratedFile& f : emit_c_api(problem)) files.push_back(std::move(f));
  // The Ipopt reference program is double only: a float solver is checked against the double
  // model's reference (docs/precision.md).
  if (problem.precision == ocp::Precision::double_)
    for (GeneratedFile& f : emit_reference(problem)) files.push_back(std::move(f));
  return files;
}

}  // namespace ocpgen::emit
