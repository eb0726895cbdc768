#pragma once
// Loading model text in tests: the problem (if it checks) and the rendered diagnostics.
#include <optional>
#include <string>

#include "model/load.hpp"

namespace ocpgen::model::testing {

struct Loaded {
  std::optional<ocp::Problem> problem;
  Diagnostics diagnostics;
  std::string report;  // rendered diagnostics
};

inline Loaded load_text(const std::string& text, const std::string& path = "test.ocp") {
  Loaded out;
  SourceFiles files;
  out.problem = load_model_text(path, text, files, out.diagnostics);
  out.report = out.diagnostics.render(files);
  return out;
}

// A minimal valid model, to which tests append lines.
inline const char* minimal_model = "state x\ncontrol u\nder x = u\n";

}  // namespace ocpgen::model::testing
