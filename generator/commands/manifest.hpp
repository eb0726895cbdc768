#pragma once
// The manifest `generate` writes into its output folder: every file it wrote, with a hash of its
// content. It is how a later generate knows the folder is its own to replace: only while the folder
// holds nothing but the listed files, each unedited, does it get replaced.
#include <filesystem>
#include <string>
#include <vector>

#include "emit/generated_file.hpp"

namespace ocpgen::cli {

inline constexpr const char* manifest_name = "ocpgen_manifest.txt";

// The manifest of `files`: deterministic (sorted paths, no time stamps, no absolute paths).
std::string manifest_text(const std::vector<emit::GeneratedFile>& files);

// What in `folder` ocpgen did not write or that was edited since, each as "path (reason)" relative
// to the folder, sorted; empty if the folder is absent, empty, or exactly ocpgen's output.
std::vector<std::string> foreign_entries(const std::filesystem::path& folder);

}  // namespace ocpgen::cli
