#pragma once
// Every artefact `ocpgen generate` writes for a problem, in a fixed order.
#include <vector>

#include "emit/generated_file.hpp"
#include "ocp/problem.hpp"

namespace ocpgen::emit {

std::vector<GeneratedFile> emit_all(const ocp::Problem& problem);

}  // namespace ocpgen::emit
