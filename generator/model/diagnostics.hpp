#pragma once
// Compiler-style error reports for model files: `file:line:col: error: message`, then the source
// line and a caret under the column. Errors are collected, so one run reports as many as it can.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "ocp/problem.hpp"

namespace ocpgen::model {

using ocp::SourceLocation;

// A model file that cannot be read: "cannot read 'path': reason" (the system's reason, or that it
// is a folder or too large).
struct UnreadableFile : std::runtime_error {
  UnreadableFile(const std::string& path, std::string why);
  std::string reason;
};

// The text of every file read during one load, so diagnostics can quote their lines.
class SourceFiles {
 public:
  // The text of `path` (read once; throws UnreadableFile if it cannot be read).
  const std::string& read(const std::string& path);
  void add(const std::string& path, std::string text);
  // The 1-based line of a file already read, without its newline ("" if unknown).
  std::string line(const std::string& path, int line) const;
  // Every file read or added, by the name it was read under.
  std::vector<std::string> paths() const;

 private:
  std::map<std::string, std::string> texts_;
};

enum class Severity { error, note };

struct Diagnostic {
  Severity severity = Severity::error;
  SourceLocation where;
  std::string message;
};

class Diagnostics {
 public:
  // Past this many errors a run stops (binary garbage would otherwise give one per byte).
  static constexpr int max_errors = 50;

  void error(const SourceLocation& where, std::string message);
  void note(const SourceLocation& where, std::string message);  // attached to the last error
  int error_count() const { return errors_; }
  bool has_errors() const { return errors_ > 0; }
  bool too_many() const { return errors_ >= max_errors; }
  const std::vector<Diagnostic>& all() const { return list_; }
  // Orders the errors by file (in order of first mention), line and column; each keeps its notes.
  void sort_by_location();

  // Every diagnostic in the order reported, each with its source line and caret.
  std::string render(const SourceFiles& files) const;

 private:
  std::vector<Diagnostic> list_;
  int errors_ = 0;
};

// The closest of `candidates` to `name` by edit distance, or "" if none is close enough to suggest.
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace ocpgen::model
