#pragma once
// The generated Ipopt reference program `<name>_reference.cpp`: ocpgen::reference::solve_main over
// the generated Model (templates/reference.cpp.mustache). Host code, kept out of the firmware
// headers: only this file includes Ipopt.
#include <vector>

#include "emit/generated_file.hpp"
#include "ocp/problem.hpp"

namespace ocpgen::emit {

std::vector<GeneratedFile> emit_reference(const ocp::Problem& problem);

}  // namespace ocpgen::emit
