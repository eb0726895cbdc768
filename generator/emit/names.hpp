#pragma once
// Names and descriptions the emitters share: the model's prefix in upper case, the firmware
// profile's macro, a symbol's shape in words.
#include <string>

#include "ocp/problem.hpp"

namespace ocpgen::emit {

std::string upper_case(const std::string& name);
// OCPGEN_<NAME>_FIRMWARE: defined by a firmware build of the generated solver.
std::string firmware_macro(const std::string& model_name);
// "scalar", "vector of 3", "3 x 3 matrix, column-major".
std::string symbol_shape(const ocp::Symbol& s);

}  // namespace ocpgen::emit
