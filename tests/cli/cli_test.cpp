// The ocpgen program: exit statuses (0 ok, 1 bad model, 2 bad usage), compiler-style reports,
// eval's JSON, and all-or-nothing output of generate.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands/output_folder.hpp"

namespace ocpgen::cli {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string out, err;
};

Result run(const std::string& arguments) {
  fs::path err_file = fs::temp_directory_path() / fmt::format("ocpgen_cli_test_{}.err", ::getpid());
  std::string command = std::string(OCPGEN_EXE) + " " + arguments + " 2>" + err_file.string();
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  int status = pclose(pipe);
  std::ifstream in(err_file);
  std::stringstream err;
  err << in.rdbuf();
  fs::remove(err_file);
  return {WEXITSTATUS(status), out, err.str()};
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / fmt::format("ocpgen_cli_{}_{}", ::getpid(),
                                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path good() {
    return write("good.ocp", "state x   # m\ncontrol u\nparam k[2] = [1, 2]\nlet y = k[0] * x + k[1] * u\nder x = y\n"
                             "cost c = x weight 1\n");
  }
  fs::path bad() { return write("bad.ocp", "state x\ncontrol u\nder x = uu\n"); }
  fs::path dir_;
};

TEST_F(Cli, HelpAndVersionExitZero) {
  for (const char* args : {"--help", "generate --help", "check --help", "eval --help"}) {
    Result r = run(args);
    EXPECT_EQ(r.status, 0) << args;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << args << r.out;
  }
  Result version = run("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("ocpgen ", 0), 0u) << version.out;
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("frobnicate").status, 2);
  EXPECT_EQ(run("check").status, 2);
  EXPECT_EQ(run("check " + good().string() + " --bogus").status, 2);
  EXPECT_EQ(run("generate " + good().string()).status, 2);  // -o is required
  EXPECT_EQ(run("generate " + good().string() + " -o " + (dir_ / "out").string() + " --name 3d-model").status, 2);
}

TEST_F(Cli, BadModelExitsOneWithCompilerStyleReport) {
  fs::path model = bad();
  Result r = run("check " + model.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(model.string() + ":3:9: error: unknown symbol 'uu' (did you mean 'u'?)\n  der x = uu\n          ^\n"),
            std::string::npos) << r.err;
  Result missing = run("check " + (dir_ / "missing.ocp").string());
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find((dir_ / "missing.ocp").string() + ": error: cannot read"), std::string::npos) << missing.err;
}

TEST_F(Cli, CheckPrintsSizesAndSparsity) {
  Result r = run("check " + good().string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("sizes: nx = 1, nu = 1, np = 2, N = 20"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ode by x: 1x1, 1 nonzeros"), std::string::npos) << r.out;
}

TEST_F(Cli, EvalPrintsJsonWithParameterOverrides) {
  Result r = run("eval " + good().string() + " --state 3 --control 4 --param k=10,20 --print y,k");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "{\n  \"ode\": {\n    \"x\": 110\n  },\n  \"print\": {\n    \"y\": 110,\n    \"k\": [10, 20]\n  }\n}\n");
  Result defaults = run("eval " + good().string() + " --state 3 --control 4");
  EXPECT_NE(defaults.out.find("\"x\": 11"), std::string::npos) << defaults.out;
}

TEST_F(Cli, EvalUsageErrorsExitTwo) {
  fs::path model = good();
  Result count = run("eval " + model.string() + " --state 1,2");
  EXPECT_EQ(count.status, 2);
  EXPECT_NE(count.err.find("--state needs 1 values, found 2"), std::string::npos) << count.err;
  Result param = run("eval " + model.string() + " --state 1 --param kk=1,2");
  EXPECT_EQ(param.status, 2);
  EXPECT_NE(param.err.find("unknown parameter 'kk' (did you mean 'k'?)"), std::string::npos) << param.err;
  Result print = run("eval " + model.string() + " --state 1 --print yy");
  EXPECT_EQ(print.status, 2);
  EXPECT_NE(print.err.find("unknown name 'yy' (did you mean 'y'?)"), std::string::npos) << print.err;
  EXPECT_EQ(run("eval " + model.string() + " --state 1,x").status, 2);
}

TEST_F(Cli, BadModelLeavesEarlierOutputUntouched) {
  fs::path out = dir_ / "generated";
  fs::create_directories(out);
  std::ofstream(out / "earlier.hpp") << "earlier";
  Result r = run("generate " + bad().string() + " -o " + out.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(read(out / "earlier.hpp"), "earlier");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 2);  // bad.ocp and generated: nothing staged is left behind
}

#ifdef OCPGEN_HAVE_EMITTERS
TEST_F(Cli, GenerateIsDeterministicAndReplacesTheFolder) {
  fs::path model = good();
  fs::path out = dir_ / "generated";
  fs::create_directories(out);
  std::ofstream(out / "stale.txt") << "stale";
  ASSERT_EQ(run("generate " + model.string() + " -o " + out.string()).status, 0);
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  std::map<std::string, std::string> first;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.is_regular_file()) first[fs::relative(e.path(), out).string()] = read(e.path());
  ASSERT_FALSE(first.empty());
  ASSERT_EQ(run("generate " + model.string() + " -o " + out.string()).status, 0);
  for (const auto& [path, content] : first) EXPECT_EQ(read(out / path), content) << path;
}
#endif

TEST_F(Cli, WriteFolderReplacesAWholeFolder) {
  fs::path out = dir_ / "target";
  fs::create_directories(out);
  std::ofstream(out / "old.txt") << "old";
  write_folder(out, {{"a.hpp", "A"}, {"sub/b.hpp", "B"}});
  EXPECT_EQ(read(out / "a.hpp"), "A");
  EXPECT_EQ(read(out / "sub" / "b.hpp"), "B");
  EXPECT_FALSE(fs::exists(out / "old.txt"));
}

TEST_F(Cli, WriteFolderFailureLeavesTargetAndNoStaging) {
  fs::path out = dir_ / "target";
  fs::create_directories(out);
  std::ofstream(out / "old.txt") << "old";
  EXPECT_THROW(write_folder(out, {{"a.hpp", "A"}, {"../escape.hpp", "X"}}), std::runtime_error);
  EXPECT_EQ(read(out / "old.txt"), "old");
  EXPECT_FALSE(fs::exists(out / "a.hpp"));
  EXPECT_FALSE(fs::exists(dir_ / "escape.hpp"));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 1);
}

}  // namespace
}  // namespace ocpgen::cli
