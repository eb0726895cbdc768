#pragma once
// All-or-nothing output: files are written into a fresh hidden sibling of the target folder, which
// then replaces the target by rename. A failure part way (a bad path, a full disk, a crash) leaves
// the previous target folder untouched and no partial output behind.
#include <filesystem>
#include <vector>

#include "emit/generated_file.hpp"

namespace ocpgen::cli {

// Throws std::runtime_error (target unchanged) if a file cannot be written or a path leaves the folder.
void write_folder(const std::filesystem::path& target, const std::vector<emit::GeneratedFile>& files);

}  // namespace ocpgen::cli
