#pragma once
// The typed helpers the model header declares beside struct Model, from the model file's names:
// SoftRowIndex / TerminalSoftRowIndex (each soft constraint's slack index) and NodeData (one member
// per parameter, with the offsets of the parameter vector), so that code driving the solver names
// rows and parameters instead of counting them.
#include "emit/template_renderer.hpp"
#include "ocp/problem.hpp"

namespace ocpgen::emit {

// Sets the keys "soft_rows", "terminal_soft_rows" and "parameters" of the model header's data.
// Throws std::invalid_argument if two soft-row names coincide (a constraint `c` with several rows
// gives `c` and `c_count`).
void add_model_types(TemplateData& data, const ocp::Problem& problem);

}  // namespace ocpgen::emit
