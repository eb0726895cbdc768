#pragma once
// Recursive-descent parser of the model language; the grammar (EBNF) is docs/language.md.
// Syntax errors are reported and the parser resumes at the next line, so one run reports several.
#include <string>
#include <vector>

#include "model/ast.hpp"
#include "model/diagnostics.hpp"
#include "model/limits.hpp"

namespace ocpgen::model {

// Parses `path` (read through `files`), splicing `include "file"` statements in place; include
// paths are relative to the including file. Never throws on bad input: everything is a diagnostic.
Program parse_file(const std::string& path, SourceFiles& files, Diagnostics& diagnostics);
// Parses text already registered in `files` under the name `path`.
Program parse_text(const std::string& path, SourceFiles& files, Diagnostics& diagnostics);

// Words that start statements or clauses: they cannot name a symbol.
bool is_reserved(const std::string& word);

}  // namespace ocpgen::model
