#pragma once
// The built flight_sim program for the tests that run it end to end.
#include <cstdlib>
#include <filesystem>
#include <string>

namespace flight_sim_program {

inline const std::string program = std::string(OCPGEN_BINARY_DIR) + "/apps/flight_sim/flight_sim";
inline const std::string scenarios = std::string(OCPGEN_SOURCE_DIR) + "/sim/scenarios";

// flight_sim's exit status with these arguments (its output discarded), -1 if it did not exit.
inline int run(const std::string& arguments) {
  const int status = std::system((program + " " + arguments + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// An empty folder path under the temporary directory (removed if it exists).
inline std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("flight_sim_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace flight_sim_program
