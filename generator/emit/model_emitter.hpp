#pragma once
// The generated model: `<name>_model.hpp`, `namespace <name> { struct Model; }` satisfying
// ocpgen::OcpModel (runtime/include/ocpgen/model.hpp) with sizes, patterns and declarations;
// `<name>_model.cpp`, the functions the real-time solver calls; `<name>_model_host.cpp`, the dense
// ODE Jacobian and the second derivatives (host only). Templates model.hpp, model.cpp and
// model_host.cpp with function bodies from the C++ function emitter. Adds the derivative nodes to
// the problem's graph.
#include <vector>

#include "emit/generated_file.hpp"
#include "ocp/problem.hpp"

namespace ocpgen::emit {

std::vector<GeneratedFile> emit_model(const ocp::Problem& problem);

}  // namespace ocpgen::emit
