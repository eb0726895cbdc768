#include "emit/reference_emitter.hpp"

#include "emit/template_renderer.hpp"

namespace ocpgen::emit {

std::vector<GeneratedFile> emit_reference(const ocp::Problem& problem) {
  TemplateData data;
  data.set("name", problem.name);
  return {{problem.name + "_reference.cpp", render_template("reference.cpp", data)}};
}

}  // namespace ocpgen::emit
