#pragma once
// The generated model header `<name>_model.hpp`: `namespace <name> { struct Model; }` satisfying
// ocpgen::OcpModel (runtime/include/ocpgen/model.hpp), from templates/model.hpp.mustache with
// function bodies from the C++ function emitter. Adds the derivative nodes to the problem's graph.
#include <vector>

#include "emit/generated_file.hpp"
#include "ocp/problem.hpp"

namespace ocpgen::emit {

std::vector<GeneratedFile> emit_model(const ocp::Problem& problem);

}  // namespace ocpgen::emit
