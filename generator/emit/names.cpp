#include "emit/names.hpp"

#include <fmt/format.h>

namespace ocpgen::emit {

std::string upper_case(const std::string& name) {
  std::string u;
  for (char c : name) u += static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
  return u;
}

std::string firmware_macro(const std::string& model_name) { return "OCPGEN_" + upper_case(model_name) + "_FIRMWARE"; }

std::string symbol_shape(const ocp::Symbol& s) {
  if (s.rows == 1 && s.cols == 1) return "scalar";
  if (s.cols == 1) return fmt::format("vector of {}", s.rows);
  return fmt::format("{} x {} matrix, column-major", s.rows, s.cols);
}

}  // namespace ocpgen::emit
