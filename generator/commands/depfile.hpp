#pragma once
// `ocpgen generate --depfile FILE`: the generated files and the files they were made from (the
// model and everything it includes), in Makefile syntax, so a build system (CMake's DEPFILE,
// Ninja, Make) generates again when an included file changes.
#include <string>
#include <vector>

namespace ocpgen::cli {

void write_depfile(const std::string& depfile, const std::vector<std::string>& outputs,
                   const std::vector<std::string>& inputs);

}  // namespace ocpgen::cli
