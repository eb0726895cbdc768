// Hostile model files get an error at the limit they exceed (model/limits.hpp, docs/language.md
// "Limits"), never a crash, a stack overflow or an exhausted machine. Inputs are made here at run
// time; the 1 GB file is sparse, so it costs no disk.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "model/limits.hpp"
#include "model_text.hpp"

namespace ocpgen::model {
namespace {

namespace fs = std::filesystem;
using testing::load_text;

class Limits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / fmt::format("ocpgen_limits_{}_{}", ::getpid(),
                                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  // Loads the file; returns the rendered report, which must hold `message`.
  std::string expect_error(const std::string& path, const std::string& message) {
    SourceFiles files;
    Diagnostics diagnostics;
    EXPECT_FALSE(load_model(path, files, diagnostics));
    std::string report = diagnostics.render(files);
    EXPECT_NE(report.find(message), std::string::npos) << report;
    return report;
  }
  fs::path dir_;
};

// The first error of model text, which must fail.
std::string first_error(const std::string& text) {
  auto l = load_text(text);
  EXPECT_FALSE(l.problem);
  if (!l.diagnostics.has_errors()) return "";
  const Diagnostic& d = l.diagnostics.all().front();
  return fmt::format("{}:{}: {}", d.where.line, d.where.column, d.message);
}

TEST_F(Limits, IncludeCyclesAreReported) {
  write("a.ocp", "include \"b.ocp\"\nstate x\ncontrol u\nder x = u\n");
  write("b.ocp", "include \"a.ocp\"\n");
  expect_error((dir_ / "a.ocp").string(), "b.ocp:1:9: error: '" + (dir_ / "a.ocp").string() + "' includes itself");
}

TEST_F(Limits, IncludesNestedAThousandDeepStopAtTheLimit) {
  for (int i = 0; i < 1000; ++i) write(fmt::format("f{}.ocp", i), fmt::format("include \"f{}.ocp\"\n", i + 1));
  write("f1000.ocp", "state x\ncontrol u\nder x = u\n");
  expect_error((dir_ / "f0.ocp").string(),
               fmt::format("f{}.ocp:1:9: error: includes nested deeper than {} files", max_include_depth - 1,
                           max_include_depth));
}

TEST_F(Limits, AGigabyteFileIsRefusedBeforeReading) {
  std::string path = write("huge.ocp", "state x\n");
  fs::resize_file(path, std::uintmax_t{1} << 30);  // sparse
  auto start = std::chrono::steady_clock::now();
  expect_error(path, fmt::format("cannot read '{}': it is 1073741824 bytes, more than the limit of {} for a model "
                                 "file", path, max_file_bytes));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));  // it was not read
  // Text given directly is held to the same limit.
  EXPECT_EQ(first_error(std::string(max_file_bytes + 1, ' ')),
            fmt::format("0:0: the model is {} bytes, more than the limit of {}", max_file_bytes + 1, max_file_bytes));
}

TEST_F(Limits, NulBytesAreRefusedWithTheirLocation) {
  std::string text = "state x\ncontrol u\nder x = u";
  text += '\0';
  text += "\n";
  std::string report = expect_error(write("nul.ocp", text), "nul.ocp:3:10: error: NUL byte in the model (a binary file?)");
  EXPECT_EQ(report.find("nul.ocp:3:10", report.find("nul.ocp:3:10") + 1), std::string::npos) << "one error: " << report;
  // In an included file too.
  write("main.ocp", "include \"nul.ocp\"\n");
  expect_error((dir_ / "main.ocp").string(), "nul.ocp:3:10: error: NUL byte");
}

TEST(LimitsText, HugeSizesAreRefused) {
  EXPECT_EQ(first_error("state x[100000000]\ncontrol u\nder x = u\n"),
            "1:9: a size must be an integer in 1..100000, found 100000000");
  EXPECT_EQ(first_error("state x[100000, 100000]\ncontrol u\n"),
            "1:9: 'x' would have 100000 x 100000 = 10000000000 entries, more than the limit of 100000");
}

TEST(LimitsText, DeepExpressionsAreRefusedWithoutStackOverflow) {
  std::string text = "state x\ncontrol u\nder x = ";
  for (int i = 0; i < 100000; ++i) text += "(";
  std::string error = first_error(text + "u\n");
  EXPECT_EQ(error.substr(0, 2), "3:");
  EXPECT_NE(error.find(fmt::format(": expression nested deeper than {} levels", max_nesting)), std::string::npos) << error;
}

TEST(LimitsText, LoopsThatUnrollToMillionsAreStopped) {
  auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(first_error("state x\ncontrol u\nder x = u\nfor i in 0..9999 {\n  for j in 0..9999 {\n"
                        "    cost c = x * i + j weight 1\n  }\n}\n"),
            fmt::format("5:3: loops unroll to more than {} bodies in all (see Limits in docs/language.md)", max_unrolled));
  EXPECT_EQ(first_error("state x[50000]\ncontrol u\nder x = x * u\nfor i in 0..99 {\n  cost c = x weight 1\n}\n"),
            fmt::format("5:3: more than {} cost and constraint rows and bounds in all (see Limits in docs/language.md)",
                        max_rows));
  EXPECT_EQ(first_error("state x[50000]\ncontrol u\nder x = x * u\nfor i in 0..99 {\n  let y = sin(x * i)\n}\n"),
            fmt::format("4:1: the expression graph would grow past its limit of {} nodes (see Limits in "
                        "docs/language.md)", max_graph_nodes));
  EXPECT_EQ(first_error("param a[2000] = 1\nparam b[1, 2000] = 1\nlet m = a * b\nstate x\ncontrol u\nder x = u\n"),
            "3:1: a 2000 x 2000 matrix is larger than the limit of 2000000 entries (see Limits in docs/language.md)");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
}

}  // namespace
}  // namespace ocpgen::model
