#include "commands/manifest.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace ocpgen::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* manifest_header =
    "# ocpgen_manifest.txt: the files `ocpgen generate` wrote into this folder, with the FNV-1a 64-bit\n"
    "# hash of each. The next generate replaces this folder only while it holds just these files,\n"
    "# unedited; anything else in it stops generate, so nothing of yours is lost.\n";

// FNV-1a (Fowler-Noll-Vo): detects edits, which is all the manifest needs; it is no defence
// against someone forging a file with the same hash.
std::string fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return fmt::format("{:016x}", h);
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// path -> hash, or nullopt if the manifest is missing or not one ocpgen wrote.
std::optional<std::map<std::string, std::string>> read_manifest(const fs::path& folder) {
  const fs::path path = folder / manifest_name;
  if (!fs::is_regular_file(fs::symlink_status(path))) return std::nullopt;
  std::istringstream text(read_bytes(path));
  std::map<std::string, std::string> listed;
  std::string line;
  bool header = false;
  while (std::getline(text, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      header = header || line.rfind("# ocpgen_manifest.txt:", 0) == 0;
      continue;
    }
    std::size_t space = line.find(' ');
    if (space != 16 || line.size() < 18) return std::nullopt;
    listed[line.substr(17)] = line.substr(0, 16);
  }
  if (!header) return std::nullopt;
  return listed;
}

bool is_parent_of_listed(const std::string& dir, const std::map<std::string, std::string>& listed) {
  return std::any_of(listed.begin(), listed.end(),
                     [&](const auto& entry) { return entry.first.rfind(dir + "/", 0) == 0; });
}

}  // namespace

std::string manifest_text(const std::vector<emit::GeneratedFile>& files) {
  std::vector<std::string> lines;
  for (const emit::GeneratedFile& f : files)
    lines.push_back(fmt::format("{} {}\n", fnv1a(f.content), fs::path(f.path).lexically_normal().generic_string()));
  std::sort(lines.begin(), lines.end(), [](const std::string& a, const std::string& b) {
    return a.substr(17) < b.substr(17);
  });
  std::string text = manifest_header;
  for (const std::string& l : lines) text += l;
  return text;
}

std::vector<std::string> foreign_entries(const fs::path& folder) {
  std::vector<std::string> foreign;
  std::error_code error;
  if (!fs::is_directory(folder, error)) return foreign;
  std::optional<std::map<std::string, std::string>> listed = read_manifest(folder);
  if (!listed) {
    for (const fs::directory_entry& e : fs::directory_iterator(folder))
      foreign.push_back(e.path().filename().string() + (e.is_directory() ? "/" : ""));
    std::sort(foreign.begin(), foreign.end());
    return foreign;
  }
  for (auto it = fs::recursive_directory_iterator(folder); it != fs::recursive_directory_iterator(); ++it) {
    const std::string relative = fs::relative(it->path(), folder).generic_string();
    if (relative == manifest_name) continue;
    const fs::file_status status = it->symlink_status();
    auto found = listed->find(relative);
    if (fs::is_directory(status) && is_parent_of_listed(relative, *listed)) continue;
    if (fs::is_directory(status)) it.disable_recursion_pending();
    if (!fs::is_regular_file(status) || found == listed->end())
      foreign.push_back(relative + (fs::is_directory(status) ? "/" : "") + " (not written by ocpgen)");
    else if (fnv1a(read_bytes(it->path())) != found->second)
      foreign.push_back(relative + " (edited since ocpgen wrote it)");
  }
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

}  // namespace ocpgen::cli
