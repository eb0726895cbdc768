// The flight_sim program end to end on a shortened run, and the figures from its output.
#include <gtest/gtest.h>

#include "flight_sim_program.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

namespace fs = std::filesystem;

using flight_sim_program::run;
using flight_sim_program::scenarios;

fs::path fresh_folder(const std::string& name) { return flight_sim_program::fresh_folder("cli_" + name); }

std::string read(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FlightSimCli, WritesTheTimeSeriesAndTheSummary) {
  const fs::path out = fresh_folder("run");
  ASSERT_EQ(run("--controller hold-trim --scenario aileron-failure --duration 1 --substeps 4 --scenarios-dir " +
                scenarios + " --out " + out.string()),
            0);
  const std::string csv = read(out / "aileron-failure" / "time_series.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 4 + 1);  // header, samples, end
  EXPECT_EQ(csv.rfind("t,step,sampling_instant,p_x", 0), 0u);
  const nlohmann::json json = nlohmann::json::parse(read(out / "summary.json"));
  ASSERT_TRUE(json.contains("aileron-failure"));
  EXPECT_EQ(json["aileron-failure"]["time_flown_s"].get<double>(), 1.0);
  EXPECT_NE(read(out / "summary.md").find("| `aileron-failure` | hold-trim |"), std::string::npos);
  const nlohmann::json run_json = nlohmann::json::parse(read(out / "aileron-failure" / "run.json"));
  EXPECT_EQ(run_json["failure"]["surface"], "aileron");

  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3 for the figures";
  const std::string plot = "/usr/bin/python3 " + std::string(OCPGEN_SOURCE_DIR) +
                           "/scripts/plot_scenario.py " + (out / "aileron-failure").string() +
                           " > /dev/null 2>&1";
  ASSERT_EQ(std::system(plot.c_str()), 0);
  for (const char* figure : {"trajectory", "envelope", "actuator"})
    for (const char* ext : {".png", ".svg"})
      EXPECT_GT(fs::file_size(out / "aileron-failure" / (std::string(figure) + ext)), 1000u)
          << figure << ext;
}

TEST(FlightSimCli, UsageAndScenarioErrorsExitWith2) {
  const fs::path out = fresh_folder("errors");
  EXPECT_EQ(run("--no-such-option"), 2);
  EXPECT_EQ(run("--controller magic --scenarios-dir " + scenarios), 2);
  EXPECT_EQ(run("--scenario missing --scenarios-dir " + scenarios + " --out " + out.string()), 2);
}

}  // namespace
