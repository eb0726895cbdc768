#include "commands/output_folder.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "commands/manifest.hpp"

namespace ocpgen::cli {

namespace fs = std::filesystem;

namespace {

// The folder as an absolute path without '.', '..', symlinks or a trailing separator.
fs::path resolved(const fs::path& target) {
  fs::path folder = fs::weakly_canonical(fs::absolute(target));
  if (folder.filename().empty() && folder.has_parent_path() && folder != folder.root_path())
    folder = folder.parent_path();
  return folder;
}

bool is_within(const fs::path& inner, const fs::path& outer) {
  auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return o == outer.end();
}

std::string listing(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < 5; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > 5) out += fmt::format(" and {} more", names.size() - 5);
  return out;
}

// The nearest existing ancestor of the folder must be a folder we can create entries in.
void check_parent(const fs::path& folder, const std::string& shown) {
  fs::path ancestor = folder.parent_path();
  while (!fs::exists(ancestor) && ancestor.has_parent_path() && ancestor != ancestor.parent_path())
    ancestor = ancestor.parent_path();
  if (!fs::is_directory(ancestor))
    throw OutputRefused(fmt::format("cannot create '{}': '{}' is not a folder", shown, ancestor.string()));
  if (::access(ancestor.c_str(), W_OK | X_OK) != 0)
    throw OutputRefused(fmt::format("cannot create '{}': '{}' is not writable", shown, ancestor.string()));
}

void write_file(const fs::path& folder, const emit::GeneratedFile& file) {
  fs::path relative = fs::path(file.path).lexically_normal();
  if (relative.empty() || relative.is_absolute() || *relative.begin() == ".." || relative == manifest_name)
    throw std::runtime_error(fmt::format("generated path '{}' leaves the output folder", file.path));
  fs::path path = folder / relative;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(file.content.data(), static_cast<std::streamsize>(file.content.size()));
  out.close();
  if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", path.string()));
}

}  // namespace

void check_output_folder(const fs::path& target, const std::vector<fs::path>& keep) {
  const fs::path folder = resolved(target);
  const std::string shown = target.string();
  if (fs::exists(folder) && !fs::is_directory(folder))
    throw OutputRefused(fmt::format("'{}' is a file, not a folder", shown));
  // Replacing the folder a shell stands in would leave it in a deleted folder.
  if (is_within(fs::current_path(), folder))
    throw OutputRefused(fmt::format("'{}' is {}the current folder: generate into a folder of its own (for example "
                                    "-o generated)", shown, fs::current_path() == folder ? "" : "a parent of "));
  for (const fs::path& file : keep) {
    if (is_within(resolved(file), folder))
      throw OutputRefused(fmt::format("'{}' holds the model file '{}': generate into a folder of its own", shown,
                                      file.string()));
  }
  std::vector<std::string> foreign = foreign_entries(folder);
  if (!foreign.empty())
    throw OutputRefused(fmt::format("'{}' holds what replacing it would lose: {}; "
                                    "choose another folder or move them away", shown, listing(foreign)));
  check_parent(folder, shown);
}

void write_folder(const fs::path& target, const std::vector<emit::GeneratedFile>& files,
                  const std::vector<fs::path>& keep) {
  check_output_folder(target, keep);
  const fs::path absolute = resolved(target);
  const fs::path parent = absolute.parent_path();
  fs::create_directories(parent);
  const std::string stem = absolute.filename().string();
  const fs::path staging = parent / fmt::format(".{}.tmp-{}", stem, ::getpid());
  const fs::path retired = parent / fmt::format(".{}.old-{}", stem, ::getpid());
  fs::remove_all(staging);
  try {
    fs::create_directory(staging);
    for (const emit::GeneratedFile& f : files) write_file(staging, f);
    std::ofstream manifest(staging / manifest_name, std::ios::binary);
    manifest << manifest_text(files);
    manifest.close();
    if (!manifest) throw std::runtime_error(fmt::format("cannot write '{}'", (staging / manifest_name).string()));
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
