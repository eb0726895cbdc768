#pragma once
// The subcommands of `ocpgen`. Each returns the process exit status: 0 success, 1 a bad model (its
// diagnostics already printed to stderr), 2 bad usage (also an output folder that cannot be used).
#include <optional>
#include <string>
#include <vector>

#include "ocp/problem.hpp"

namespace ocpgen::cli {

constexpr int exit_ok = 0;
constexpr int exit_model_error = 1;
constexpr int exit_usage = 2;

struct GenerateOptions {
  std::string model;
  std::string output;
  std::string name;  // C++ namespace; the model file's stem if empty
  std::string depfile;  // if set, a Makefile-syntax list of the files read (for build systems)
  std::string precision = "double";  // the generated code's scalar: double or float
};
int run_generate(const GenerateOptions& options);

int run_check(const std::string& model);

struct EvalOptions {
  std::string model;
  std::string state;    // comma-separated, nx values
  std::string control;  // comma-separated, nu values (zeros if empty)
  std::vector<std::string> params;  // "name=v1,v2,name2=w": a token with '=' starts a parameter
  std::vector<std::string> print;   // let, state, control or parameter names
};
int run_eval(const EvalOptions& options);

// Loads a model; on errors prints the diagnostics to stderr and returns nullopt. `sources`, if
// given, receives the paths of the model file and every file it includes.
std::optional<ocp::Problem> load_or_report(const std::string& path, const std::string& name = "",
                                           std::vector<std::string>* sources = nullptr);

}  // namespace ocpgen::cli
