#include "model/diagnostics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "model/limits.hpp"

namespace ocpgen::model {

UnreadableFile::UnreadableFile(const std::string& path, std::string why)
    : std::runtime_error(fmt::format("cannot read '{}': {}", path, why)), reason(std::move(why)) {}

const std::string& SourceFiles::read(const std::string& path) {
  auto found = texts_.find(path);
  if (found != texts_.end()) return found->second;
  // Checked before reading, so a folder, a device or a huge file is reported instead of read.
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error) throw UnreadableFile(path, error.message());
  if (std::filesystem::is_directory(status)) throw UnreadableFile(path, "it is a folder, not a model file");
  if (!std::filesystem::is_regular_file(status)) throw UnreadableFile(path, "it is not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > max_file_bytes)
    throw UnreadableFile(path, fmt::format("it is {} bytes, more than the limit of {} for a model file", size,
                                           max_file_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UnreadableFile(path, std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return texts_.emplace(path, text.str()).first->second;
}

std::vector<std::string> SourceFiles::paths() const {
  std::vector<std::string> out;
  for (const auto& entry : texts_) out.push_back(entry.first);
  return out;
}

void SourceFiles::add(const std::string& path, std::string text) { texts_[path] = std::move(text); }

std::string SourceFiles::line(const std::string& path, int line) const {
  auto found = texts_.find(path);
  if (found == texts_.end() || line < 1) return "";
  const std::string& text = found->second;
  std::size_t start = 0;
  for (int l = 1; l < line; ++l) {
    start = text.find('\n', start);
    if (start == std::string::npos) return "";
    ++start;
  }
  std::size_t end = text.find('\n', start);
  return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

void Diagnostics::error(const SourceLocation& where, std::string message) {
  list_.push_back({Severity::error, where, std::move(message)});
  ++errors_;
}

void Diagnostics::note(const SourceLocation& where, std::string message) {
  list_.push_back({Severity::note, where, std::move(message)});
}

void Diagnostics::sort_by_location() {
  struct Group {
    std::size_t file;
    int line, column;
    std::vector<Diagnostic> entries;  // the error, then its notes
  };
  std::vector<std::string> files;
  std::vector<Group> groups;
  for (Diagnostic& d : list_) {
    if (d.severity == Severity::note && !groups.empty()) {
      groups.back().entries.push_back(std::move(d));
      continue;
    }
    auto file = std::find(files.begin(), files.end(), d.where.file);
    if (file == files.end()) file = files.insert(files.end(), d.where.file);
    groups.push_back({static_cast<std::size_t>(file - files.begin()), d.where.line, d.where.column, {std::move(d)}});
  }
  std::stable_sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) {
    return std::tie(a.file, a.line, a.column) < std::tie(b.file, b.line, b.column);
  });
  list_.clear();
  for (Group& g : groups)
    for (Diagnostic& d : g.entries) list_.push_back(std::move(d));
}

namespace {

// Non-printable bytes (binary garbage) are shown as '?', so a report stays one line of text; tabs
// are kept, so the caret line (which copies them) stays aligned.
std::string printable(const std::string& line) {
  std::string out = line;
  for (char& c : out) {
    auto byte = static_cast<unsigned char>(c);
    if (byte != '\t' && (byte < 0x20 || byte >= 0x7f)) c = '?';
  }
  return out;
}

// A long line (a generated or hostile file can hold megabytes in one) is quoted as a window
// around the column, so each error stays one screen line; returns the text and the caret column.
std::pair<std::string, std::size_t> excerpt(const std::string& line, int column) {
  constexpr std::size_t width = 120, before = 60;
  const std::size_t at = column > 0 ? static_cast<std::size_t>(column) : 1;
  if (line.size() <= width) return {line, at};
  const std::size_t start = at > before ? at - before : 0;
  std::string shown = (start > 0 ? "..." : "") + line.substr(start, width) + (start + width < line.size() ? "..." : "");
  return {shown, at - start + (start > 0 ? 3 : 0)};
}

}  // namespace

std::string Diagnostics::render(const SourceFiles& files) const {
  std::string out;
  for (const Diagnostic& d : list_) {
    const char* kind = d.severity == Severity::error ? "error" : "note";
    if (d.where.line < 1) {  // about the file as a whole (it cannot be read)
      out += fmt::format("{}: {}: {}\n", d.where.file, kind, d.message);
      continue;
    }
    out += fmt::format("{}:{}:{}: {}: {}\n", d.where.file, d.where.line, d.where.column, kind, d.message);
    std::string line = printable(files.line(d.where.file, d.where.line));
    if (line.empty()) continue;
    auto [shown, column] = excerpt(line, d.where.column);
    std::string caret;
    for (std::size_t i = 0; i + 1 < column && i < shown.size(); ++i) caret += shown[i] == '\t' ? '\t' : ' ';
    out += fmt::format("  {}\n  {}^\n", shown, caret);
  }
  if (too_many()) out += fmt::format("too many errors ({}), stopping\n", errors_);
  return out;
}

std::string closest_name(const std::string& name, const std::vector<std::string>& candidates) {
  // Edit distance with adjacent transpositions ("alpah" is one edit from "alpha"); suggest only
  // within a third of the name's length (at least 1, at most 3).
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      for (std::size_t j = 1; j <= b.size(); ++j) {
        d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
    return d[a.size()][b.size()];
  };
  std::size_t limit = std::clamp<std::size_t>(name.size() / 3, 1, 3);
  std::string best;
  std::size_t best_distance = limit + 1;
  for (const std::string& c : candidates) {
    std::size_t d = distance(name, c);
    if (d < best_distance || (d == best_distance && c < best)) {
      best = c;
      best_distance = d;
    }
  }
  return best_distance <= limit ? best : "";
}

}  // namespace ocpgen::model
