// The command-line entry: it reads x0, parameter overrides and a guess, and writes exactly the
// solution the C++ API gives, as CSV or JSON; bad input is a usage error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ocpgen_reference/input_files.hpp>
#include <ocpgen_reference/solve.hpp>
#include <ocpgen_reference/solve_main.hpp>
#include <string>
#include <vector>

#include "models/pendulum.hpp"

namespace {

using M = ipopt_test_models::Pendulum<>;
namespace ref = ocpgen::reference;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(OCPGEN_BINARY_DIR) / "tests" / "ipopt" / "solve_main_files";
  fs::create_directories(dir);
  return dir / name;
}

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

int run(std::vector<std::string> args) {
  args.insert(args.begin(), "pendulum_reference");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return ref::solve_main<M>(static_cast<int>(argv.size()), argv.data());
}

TEST(SolveMain, CsvHoldsTheSolutionOfTheApiWithOverriddenParameters) {
  write_file(scratch("x0.txt"), "# theta omega\n0.2, -0.1\n");
  write_file(scratch("params.txt"), "# node index value\n* 0 3.0\n40 0 3.1\n");
  const fs::path out = scratch("solution.csv");
  ASSERT_EQ(run({"--x0-file", scratch("x0.txt").string(), "--params", scratch("params.txt").string(), "-o",
                 out.string()}),
            0);

  auto params = ref::default_parameters<M>();
  for (auto& p : params) p[0] = 3.0;
  params[M::N][0] = 3.1;
  const auto expected = ref::solve<M>({0.2, -0.1}, params);
  ASSERT_TRUE(expected.converged);

  const ref::Table table = ref::parse_table(ref::read_text_file(out.string()));
  ASSERT_EQ(table.rows.size(), static_cast<std::size_t>(M::N + 1));
  for (int k = 0; k <= M::N; ++k) {
    EXPECT_EQ(table.rows[k][table.column("k")], k);
    EXPECT_EQ(table.rows[k][table.column("x_0")], expected.x[k][0]) << "node " << k;
    EXPECT_EQ(table.rows[k][table.column("x_1")], expected.x[k][1]) << "node " << k;
    EXPECT_EQ(table.rows[k][table.column("pi_1")], expected.pi[k][1]) << "node " << k;
    if (k < M::N) {
      EXPECT_EQ(table.rows[k][table.column("u_0")], expected.u[k][0]) << "node " << k;
      EXPECT_EQ(table.rows[k][table.column("su_0")], expected.su[k][0]) << "node " << k;
      EXPECT_EQ(table.rows[k][table.column("lam_h_1")], expected.lam_h[k][1]) << "node " << k;
    }
  }
  EXPECT_TRUE(std::isnan(table.rows[M::N][table.column("u_0")]));
  EXPECT_EQ(table.rows[M::N][table.column("su_0")], expected.suN[0]);
}

TEST(SolveMain, JsonReportsStatusAndObjective) {
  const fs::path out = scratch("solution.json");
  ASSERT_EQ(run({"--x0", "0.1,0", "-o", out.string()}), 0);
  const std::string json = ref::read_text_file(out.string());
  const auto expected = ref::solve<M>({0.1, 0.0}, ref::default_parameters<M>());
  EXPECT_NE(json.find("\"status\": \"Solve_Succeeded\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"converged\": true"), std::string::npos);
  EXPECT_NE(json.find(fmt::format("\"objective\": {:.17g},", expected.objective)), std::string::npos);
  EXPECT_NE(json.find(fmt::format("\"x\": [\n    [{:.17g}, {:.17g}]", expected.x[0][0], expected.x[0][1])),
            std::string::npos);
}

TEST(SolveMain, HessianChoiceGivesTheSameSolution) {
  const fs::path a = scratch("lbfgs.csv"), b = scratch("newton.csv");
  ASSERT_EQ(run({"--x0", "0.1,0", "-o", a.string()}), 0);
  ASSERT_EQ(run({"--x0", "0.1,0", "--hessian", "finite-difference", "-o", b.string()}), 0);
  const ref::Table ta = ref::parse_table(ref::read_text_file(a.string()));
  const ref::Table tb = ref::parse_table(ref::read_text_file(b.string()));
  for (int k = 0; k < M::N; ++k)
    EXPECT_NEAR(ta.rows[k][ta.column("u_0")], tb.rows[k][tb.column("u_0")], 1e-7) << "node " << k;
  EXPECT_EQ(run({"--x0", "0.1,0", "--hessian", "exact"}), 2);
}

TEST(SolveMain, AGuessFileIsReadBack) {
  const fs::path first = scratch("first.csv"), second = scratch("second.csv");
  ASSERT_EQ(run({"--x0", "0.1 0", "-o", first.string()}), 0);
  // Starting at the optimum, Ipopt returns it again.
  ASSERT_EQ(run({"--x0", "0.1 0", "--guess", first.string(), "-o", second.string()}), 0);
  const ref::Table a = ref::parse_table(ref::read_text_file(first.string()));
  const ref::Table b = ref::parse_table(ref::read_text_file(second.string()));
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t k = 0; k < a.rows.size(); ++k)
    EXPECT_NEAR(a.rows[k][a.column("x_0")], b.rows[k][b.column("x_0")], 1e-6) << "node " << k;
}

TEST(SolveMain, DerivativeCheckModeReportsNoErrors) {
  EXPECT_EQ(run({"--x0", "0.1,0", "--check-derivatives"}), 0);
  // The pendulum has no second derivatives: the second-order test checks the differenced Hessian.
  EXPECT_EQ(run({"--x0", "0.1,0", "--check-derivatives", "--second-order"}), 0);
  EXPECT_EQ(run({"--x0", "0.1,0", "--check-derivatives", "--second-order", "--hessian", "limited-memory"}), 2);
  EXPECT_EQ(run({"--x0", "0.1,0", "--second-order"}), 2);  // only with --check-derivatives
}

TEST(SolveMain, BadInputIsAUsageError) {
  EXPECT_EQ(run({}), 2);                                    // no x0
  EXPECT_EQ(run({"--x0", "1,2,3"}), 2);                     // wrong size
  EXPECT_EQ(run({"--x0", "1,x"}), 2);                       // not a number
  EXPECT_EQ(run({"--x0", "0,0", "--param", "41 0 1"}), 2);  // no node 41
  EXPECT_EQ(run({"--x0", "0,0", "--param", "0 1 1"}), 2);   // np = 1
  EXPECT_EQ(run({"--x0", "0,0", "--format", "xml"}), 2);
  EXPECT_EQ(run({"--x0", "0,0", "--unknown"}), 2);
}

TEST(SolveMain, TheGeneratedEntryRunsAsAProgram) {
  const fs::path out = scratch("program.csv");
  const std::string program = std::string(OCPGEN_BINARY_DIR) + "/tests/ipopt/pendulum_reference";
  EXPECT_EQ(std::system((program + " --x0 0.1,0 -o " + out.string()).c_str()), 0);
  EXPECT_EQ(ref::parse_table(ref::read_text_file(out.string())).rows.size(),
            static_cast<std::size_t>(M::N + 1));
  EXPECT_NE(std::system((program + " --x0 0.1 2>/dev/null").c_str()), 0);
}

}  // namespace
