#include "commands/output_folder.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace ocpgen::cli {

namespace fs = std::filesystem;

namespace {

void write_file(const fs::path& folder, const emit::GeneratedFile& file) {
  fs::path relative = fs::path(file.path).lexically_normal();
  if (relative.empty() || relative.is_absolute() || *relative.begin() == "..")
    throw std::runtime_error(fmt::format("generated path '{}' leaves the output folder", file.path));
  fs::path path = folder / relative;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(file.content.data(), static_cast<std::streamsize>(file.content.size()));
  out.close();
  if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", path.string()));
}

}  // namespace

void write_folder(const fs::path& target, const std::vector<emit::GeneratedFile>& files) {
  fs::path absolute = fs::absolute(target).lexically_normal();
  if (absolute.filename().empty()) absolute = absolute.parent_path();
  if (fs::exists(absolute) && !fs::is_directory(absolute))
    throw std::runtime_error(fmt::format("'{}' exists and is not a folder", target.string()));
  fs::path parent = absolute.parent_path();
  fs::create_directories(parent);
  const std::string stem = absolute.filename().string();
  const fs::path staging = parent / fmt::format(".{}.tmp-{}", stem, ::getpid());
  const fs::path retired = parent / fmt::format(".{}.old-{}", stem, ::getpid());
  fs::remove_all(staging);
  try {
    fs::create_directory(staging);
    for (const emit::GeneratedFile& f : files) write_file(staging, f);
    if (fs::exists(absolute)) {
      fs::remove_all(retired);
      fs::rename(absolute, retired);
      fs::rename(staging, absolute);
      fs::remove_all(retired);
    } else {
      fs::rename(staging, absolute);
    }
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
    if (!fs::exists(absolute, ignored) && fs::exists(retired, ignored)) fs::rename(retired, absolute, ignored);
    throw;
  }
}

}  // namespace ocpgen::cli
