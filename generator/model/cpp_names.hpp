#pragma once
// Model names become C++ identifiers in generated code (StateIndex::alpha, Solver::set_wind, ...),
// so a name that would not compile there, or would silently mean something else, is refused up
// front: C++20 keywords and alternative tokens, standard and platform macros, reserved spellings,
// and the names the generated API already uses.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ocpgen::model {

// Why `name` cannot name a model symbol in generated C++ ("is a C++ keyword", ...), or nullopt.
// A parameter also gives set_<name>, set_<name>_all and <name>_block, which are checked too.
std::optional<std::string> cpp_name_clash(const std::string& name, bool parameter = false);

// The generated solver's own public names (ocpgen::RtiSolver's public members and the generated
// Model, Solver, StateIndex and ControlIndex), for tests that compare them with the headers.
const std::vector<std::string_view>& generated_api_names();

}  // namespace ocpgen::model
