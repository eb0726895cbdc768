#pragma once
// One file an emitter produces: a path relative to the output folder and its whole content.
// Emitters only build these; writing them (all or nothing) is the CLI's job.
#include <string>

namespace ocpgen::emit {

struct GeneratedFile {
  std::string path;
  std::string content;
};

}  // namespace ocpgen::emit
