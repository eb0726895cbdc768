#pragma once
// The front end's entry point: a model file in, a checked ocp::Problem out (or diagnostics).
#include <optional>
#include <string>

#include "model/diagnostics.hpp"
#include "ocp/problem.hpp"

namespace ocpgen::model {

// Parses, checks and lowers `path` (and the files it includes). On any error returns nullopt with
// every error in `diagnostics`; quote them with diagnostics.render(files). The problem is named
// `name`, or after the file (its stem, made a C++ identifier) if `name` is empty.
std::optional<ocp::Problem> load_model(const std::string& path, SourceFiles& files, Diagnostics& diagnostics,
                                       const std::string& name = "");

// The same for model text given directly (tests); `path` names it in diagnostics and resolves includes.
std::optional<ocp::Problem> load_model_text(const std::string& path, const std::string& text, SourceFiles& files,
                                            Diagnostics& diagnostics, const std::string& name = "");

// `name` as a C++ identifier: other characters become '_', a leading digit gets a '_' prefix.
std::string identifier_from(const std::string& name);

}  // namespace ocpgen::model
