// libFuzzer entry point: any bytes given as a model file must give a problem or diagnostics,
// never a crash, a hang or a sanitizer report (built with -DOCPGEN_FUZZ=ON and clang).
#include <cstddef>
#include <cstdint>
#include <string>

#include "model/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ocpgen::model::SourceFiles files;
  ocpgen::model::Diagnostics diagnostics;
  std::string text(reinterpret_cast<const char*>(data), size);
  auto problem = ocpgen::model::load_model_text("fuzz.ocp", text, files, diagnostics);
  if (!problem && !diagnostics.has_errors()) __builtin_trap();  // a rejection must say why
  diagnostics.render(files);
  return 0;
}
