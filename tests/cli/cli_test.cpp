// The ocpgen program: exit statuses (0 ok, 1 bad model, 2 bad usage), compiler-style reports,
// eval's JSON, and all-or-nothing output of generate.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "commands/output_folder.hpp"

namespace ocpgen::cli {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string out, err;
};

// Runs ocpgen with `arguments` (in folder `cwd` if given).
Result run(const std::string& arguments, const fs::path& cwd = {}) {
  fs::path err_file = fs::temp_directory_path() / fmt::format("ocpgen_cli_test_{}.err", ::getpid());
  std::string command = (cwd.empty() ? "" : "cd " + cwd.string() + " && ") + std::string(OCPGEN_EXE) + " " +
                        arguments + " 2>" + err_file.string();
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

TEST_F(Cli, AMisspeltCommandGetsASuggestion) {
  Result r = run("chek " + good().string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown command 'chek' (did you mean 'check'?)"), std::string::npos) << r.err;
  Result far = run("frobnicate");
  EXPECT_EQ(far.status, 2);
  EXPECT_NE(far.err.find("unknown command 'frobnicate'; the commands are generate, check, eval"), std::string::npos)
      << far.err;
}

TEST_F(Cli, AnUnreadableModelSaysWhy) {
  const fs::path missing = dir_ / "missing.ocp";
  Result r = run("check " + missing.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(missing.string() + ": error: cannot read '" + missing.string() + "': No such file or directory"),
            std::string::npos) << r.err;
  fs::create_directories(dir_ / "folder.ocp");
  Result folder = run("check " + (dir_ / "folder.ocp").string());
  EXPECT_EQ(folder.status, 1);
  EXPECT_NE(folder.err.find("it is a folder, not a model file"), std::string::npos) << folder.err;
  EXPECT_EQ(folder.err.find("empty model"), std::string::npos) << folder.err;
}

TEST_F(Cli, AModelWhoseDerivativesExceedTheLimitsIsAModelError) {
  // The model checks (5000 states), its 5000 x 5000 Jacobian is past the matrix limit.
  fs::path model = write("wide.ocp", "state x[5000]\ncontrol u\nder x = x * u\n");
  Result r = run("check " + model.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("ocpgen: error: the model is too large: a 5000 x 5000 matrix is larger than the limit"),
            std::string::npos) << r.err;
}

TEST_F(Cli, ClassAsTheNamespaceIsAUsageError) {
  Result r = run("generate " + good().string() + " -o " + (dir_ / "out").string() + " --name class");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--name 'class' is a C++ keyword"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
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
  write_folder(out, {{"earlier.hpp", "earlier"}});
  Result r = run("generate " + bad().string() + " -o " + out.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(read(out / "earlier.hpp"), "earlier");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 2);  // bad.ocp and generated: nothing staged is left behind
}

TEST_F(Cli, WriteFolderReplacesItsOwnEarlierOutput) {
  fs::path out = dir_ / "target";
  write_folder(out, {{"a.hpp", "A1"}, {"sub/b.hpp", "B1"}, {"sub/c.hpp", "C1"}});
  EXPECT_TRUE(fs::exists(out / "ocpgen_manifest.txt"));
  write_folder(out, {{"a.hpp", "A2"}, {"sub/b.hpp", "B2"}});
  EXPECT_EQ(read(out / "a.hpp"), "A2");
  EXPECT_EQ(read(out / "sub" / "b.hpp"), "B2");
  EXPECT_FALSE(fs::exists(out / "sub" / "c.hpp"));  // written by ocpgen, no longer generated
}

TEST_F(Cli, WriteFolderRefusesAFolderWithOtherFiles) {
  fs::path out = dir_ / "target";
  fs::create_directories(out);
  std::ofstream(out / "old.txt") << "old";
  EXPECT_THROW(write_folder(out, {{"a.hpp", "A"}}), OutputRefused);
  EXPECT_EQ(read(out / "old.txt"), "old");
  EXPECT_FALSE(fs::exists(out / "a.hpp"));
}

TEST_F(Cli, WriteFolderRefusesAFileAddedOrEditedAfterGenerate) {
  fs::path out = dir_ / "target";
  write_folder(out, {{"a.hpp", "A"}, {"sub/b.hpp", "B"}});
  std::ofstream(out / "sub" / "mine.cpp") << "mine";
  EXPECT_THROW(write_folder(out, {{"a.hpp", "A"}}), OutputRefused);
  EXPECT_EQ(read(out / "sub" / "mine.cpp"), "mine");
  fs::remove(out / "sub" / "mine.cpp");
  std::ofstream(out / "a.hpp", std::ios::app) << " edited";
  try {
    write_folder(out, {{"a.hpp", "A"}});
    ADD_FAILURE() << "an edited file was overwritten";
  } catch (const OutputRefused& e) {
    EXPECT_NE(std::string(e.what()).find("a.hpp (edited since ocpgen wrote it)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(out / "a.hpp"), "A edited");
}

TEST_F(Cli, WriteFolderFailureLeavesTargetAndNoStaging) {
  fs::path out = dir_ / "target";
  write_folder(out, {{"old.txt", "old"}});
  EXPECT_THROW(write_folder(out, {{"a.hpp", "A"}, {"../escape.hpp", "X"}}), std::runtime_error);
  EXPECT_EQ(read(out / "old.txt"), "old");
  EXPECT_FALSE(fs::exists(out / "a.hpp"));
  EXPECT_FALSE(fs::exists(dir_ / "escape.hpp"));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 1);
}

std::map<std::string, std::string> contents(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) files[fs::relative(e.path(), folder).string()] = read(e.path());
  return files;
}

// `generate` refused with exit 2, naming `shown` and `what`; `folder` is as it was.
void expect_refused(const Result& r, const std::string& shown, const std::string& what, const fs::path& folder,
                    const std::map<std::string, std::string>& before) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("'" + shown + "'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(nothing written)"), std::string::npos) << r.err;
  EXPECT_EQ(contents(folder), before);
}

TEST_F(Cli, GenerateReplacesItsEarlierOutputByteIdentical) {
  fs::path model = good();
  fs::path out = dir_ / "generated";
  ASSERT_EQ(run("generate " + model.string() + " -o " + out.string()).status, 0);
  std::map<std::string, std::string> first = contents(out);
  ASSERT_TRUE(first.count("ocpgen_manifest.txt"));
  ASSERT_GE(first.size(), 4u);
  ASSERT_EQ(run("generate " + model.string() + " -o " + out.string()).status, 0);
  EXPECT_EQ(contents(out), first);
}

// --precision float: the model's scalar is float, no file mentions double, the Ipopt reference
// (double only) is not written; the same model gives the same bytes twice; other values are usage
// errors.
TEST_F(Cli, GeneratePrecisionFloatWritesAFloatSolver) {
  fs::path model = good();
  fs::path out = dir_ / "float";
  ASSERT_EQ(run("generate " + model.string() + " -o " + out.string() + " --precision float").status, 0);
  const std::map<std::string, std::string> files = contents(out);
  ASSERT_TRUE(files.count("good_model.hpp"));
  EXPECT_NE(files.at("good_model.hpp").find("using Scalar = float;"), std::string::npos);
  EXPECT_FALSE(files.count("good_reference.cpp"));
  for (const auto& [name, text] : files) EXPECT_EQ(text.find("double"), std::string::npos) << name;
  ASSERT_EQ(run("generate " + model.string() + " -o " + out.string() + " --precision float").status, 0);
  EXPECT_EQ(contents(out), files);
  EXPECT_EQ(run("generate " + model.string() + " -o " + (dir_ / "half").string() + " --precision half").status, 2);
}

TEST_F(Cli, GenerateRefusesAFolderHoldingOtherFiles) {
  fs::path model = good();
  fs::path out = dir_ / "src";
  fs::create_directories(out);
  std::ofstream(out / "main.cpp") << "int main() {}";
  auto before = contents(dir_);
  expect_refused(run("generate " + model.string() + " -o " + out.string()), out.string(), "main.cpp", dir_, before);
}

TEST_F(Cli, GenerateNeverTouchesTheModelOrItsIncludes) {
  write("constants.ocp", "param k = 2\n");
  fs::path model = write("model.ocp", "include \"constants.ocp\"\nstate x\ncontrol u\nder x = k * u\n");
  auto before = contents(dir_);
  expect_refused(run("generate " + model.string() + " -o " + dir_.string()), dir_.string(), "holds the model file",
                 dir_, before);
  // A folder ocpgen wrote, with the model and its include moved in: still refused.
  fs::path sub = dir_ / "sub";
  ASSERT_EQ(run("generate " + model.string() + " -o " + sub.string()).status, 0);
  fs::path include = write("sub/constants.ocp", "param k = 2\n");
  fs::path moved = write("sub/model.ocp", read(model));
  before = contents(dir_);
  expect_refused(run("generate " + moved.string() + " -o " + sub.string()), sub.string(), "holds the model file", dir_,
                 before);
  EXPECT_TRUE(fs::exists(include));
}

TEST_F(Cli, GenerateRefusesTheCurrentFolder) {
  fs::path model = good();
  std::ofstream(dir_ / "main.cpp") << "int main() {}";
  auto before = contents(dir_);
  expect_refused(run("generate " + model.string() + " -o .", dir_), ".", "the current folder", dir_, before);
  fs::path empty = dir_ / "empty";
  fs::create_directories(empty);
  // Even an empty one: replacing it would leave the shell standing in a deleted folder.
  expect_refused(run("generate " + model.string() + " -o .", empty), ".", "the current folder", dir_, before);
}

TEST_F(Cli, GenerateRefusesAFileGivenAsTheFolder) {
  fs::path model = good();
  fs::path file = write("notes.txt", "mine");
  auto before = contents(dir_);
  expect_refused(run("generate " + model.string() + " -o " + file.string()), file.string(), "is a file, not a folder",
                 dir_, before);
  expect_refused(run("generate " + model.string() + " -o " + model.string()), model.string(),
                 "is a file, not a folder", dir_, before);
}

TEST_F(Cli, GenerateRefusesAFolderWhoseParentCannotBeWritten) {
  // Permission bits do not stop root, who runs these tests in CI; a parent that is a regular file
  // stops every user.
  fs::path model = good();
  fs::path file = write("plain", "mine");
  auto before = contents(dir_);
  for (const fs::path& out : {file / "generated", file / "a" / "b"})
    expect_refused(run("generate " + model.string() + " -o " + out.string()), out.string(), "is not a folder", dir_,
                   before);
}

}  // namespace
}  // namespace ocpgen::cli
