#pragma once
// JSON spelling of numbers and strings for the reports (NaN and Inf have no JSON form: null).
#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>

namespace flight {

inline std::string json_number(double v) {
  return std::isfinite(v) ? fmt::format("{:.10g}", v) : std::string("null");
}

inline std::string json_number(const std::optional<double>& v) {
  return v ? json_number(*v) : std::string("null");
}

inline std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04x}", static_cast<int>(c));
        else
          out += c;
    }
  }
  return out + "\"";
}

}  // namespace flight
