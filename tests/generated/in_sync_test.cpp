// generated/aircraft is committed so a firmware engineer can take it without running ocpgen:
// regenerating from models/aircraft.ocp must give the committed files byte for byte, and two
// generations must be identical (no timestamps, no absolute paths, no hash-order dependence).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path generate_into(const std::string& folder) {
  const fs::path out = fs::path(OCPGEN_BINARY_DIR) / "tests" / "generated" / folder;
  fs::remove_all(out);
  const std::string command = std::string(OCPGEN_EXECUTABLE) + " generate " + OCPGEN_SOURCE_DIR +
                              "/models/aircraft.ocp -o " + out.string() + " > /dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

std::size_t file_count(const fs::path& folder) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++n;
  return n;
}

}  // namespace

TEST(GeneratedAircraft, CommittedFilesEqualAFreshGeneration) {
  const fs::path committed = fs::path(OCPGEN_SOURCE_DIR) / "generated" / "aircraft";
  const fs::path fresh = generate_into("aircraft_fresh");
  ASSERT_EQ(file_count(fresh), file_count(committed));
  for (const auto& entry : fs::directory_iterator(fresh)) {
    const fs::path name = entry.path().filename();
    ASSERT_TRUE(fs::exists(committed / name)) << name << " is generated but not committed";
    EXPECT_TRUE(read_file(entry.path()) == read_file(committed / name))
        << "generated/aircraft/" << name.string()
        << " is out of date: run ocpgen generate models/aircraft.ocp -o generated/aircraft";
  }
}

TEST(GeneratedAircraft, TwoGenerationsAreByteIdentical) {
  const fs::path a = generate_into("aircraft_a");
  const fs::path b = generate_into("aircraft_b");
  ASSERT_GT(file_count(a), 0u);
  for (const auto& entry : fs::directory_iterator(a)) {
    EXPECT_TRUE(read_file(entry.path()) == read_file(b / entry.path().filename())) << entry.path();
  }
}
