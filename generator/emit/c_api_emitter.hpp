#pragma once
// The generated C interface: `<name>_c_api.h`, an extern "C" header with the model's prefix
// (sizes and the memory's size and alignment as constants, one setter per parameter, the
// real-time iteration, status text), and `<name>_c_api.cpp`, its implementation over
// `<name>::Solver` (templates/c_api.h.mustache, templates/c_api.cpp.mustache).
#include <vector>

#include "emit/generated_file.hpp"
#include "ocp/problem.hpp"

namespace ocpgen::emit {

std::vector<GeneratedFile> emit_c_api(const ocp::Problem& problem);

// Bytes the C interface asks for: an upper bound of sizeof(<name>::Solver) from the problem's
// sizes (the generated C++ asserts it).
long long solver_size_bound(const ocp::Problem& problem);

}  // namespace ocpgen::emit
