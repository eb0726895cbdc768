#pragma once
// All-or-nothing output that never loses a user's file. The target folder is replaced only when it
// is absent, empty, or exactly what an earlier generate wrote (its manifest, commands/manifest.hpp);
// files are written into a fresh hidden sibling first, which then replaces the target by rename, so
// a failure part way (a bad path, a full disk, a crash) leaves the previous folder untouched.
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "emit/generated_file.hpp"

namespace ocpgen::cli {

// The target cannot be used (it holds other files, the model, is a file, has no writable parent):
// nothing was written. The message names the folder and what is in the way.
struct OutputRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws OutputRefused unless `target` may be replaced; `keep` are files that must survive (the
// model and the files it includes).
void check_output_folder(const std::filesystem::path& target, const std::vector<std::filesystem::path>& keep);

// check_output_folder, then writes `files` and the manifest. Throws OutputRefused, or
// std::runtime_error (target unchanged) if a file cannot be written or a path leaves the folder.
void write_folder(const std::filesystem::path& target, const std::vector<emit::GeneratedFile>& files,
                  const std::vector<std::filesystem::path>& keep = {});

}  // namespace ocpgen::cli
