// models/aircraft.ocp against the spec (docs/spec/aircraft-model.md): the trim table, a zero
// right-hand side at trim, the parameters of docs/architecture.md, Gram-Schmidt force model, and
// `ocpgen check` / `ocpgen eval` on the file itself.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "expr/evaluator.hpp"
#include "model/load.hpp"

namespace ocpgen::model {
namespace {

const std::string model_path = std::string(OCPGEN_SOURCE_DIR) + "/models/aircraft.ocp";

ocp::Problem load_aircraft() {
  SourceFiles files;
  Diagnostics diagnostics;
  std::optional<ocp::Problem> problem = load_model(model_path, files, diagnostics);
  if (!problem) ADD_FAILURE() << diagnostics.render(files);
  return std::move(*problem);
}

const std::vector<expr::Expr>& named(const ocp::Problem& p, const std::string& name) {
  for (const auto& [n, e] : p.named)
    if (n == name) return e;
  throw std::runtime_error("no let named " + name);
}

std::vector<double> default_parameters(const ocp::Problem& p) {
  std::vector<double> values;
  for (const ocp::Parameter& q : p.parameters) values.insert(values.end(), q.default_value.begin(), q.default_value.end());
  return values;
}

// Wings-level flight along +x at airspeed V, pitch theta (= angle of attack: zero flight path).
std::vector<double> level_state(double V, double theta, double u2, double u4) {
  double c = std::cos(theta), s = std::sin(theta);
  return {0, 0, 0, V, 0, 0, c, 0, s, 0, 1, 0, -s, 0, c, 0, 0, 0, 0, u2, 0, u4};
}

struct Trim {
  std::vector<double> x, u;
  double alpha_deg, CL;
};

class AircraftModel : public ::testing::Test {
 protected:
  void SetUp() override {
    inputs_ = problem_.x;
    inputs_.insert(inputs_.end(), problem_.u.begin(), problem_.u.end());
    inputs_.insert(inputs_.end(), problem_.p.begin(), problem_.p.end());
    outputs_ = problem_.ode;
    outputs_.push_back(named(problem_, "alpha")[0]);
    outputs_.push_back(named(problem_, "CL")[0]);
    evaluator_.emplace(outputs_, inputs_);
  }

  std::vector<double> evaluate(const std::vector<double>& x, const std::vector<double>& u) const {
    std::vector<double> values = x;
    values.insert(values.end(), u.begin(), u.end());
    std::vector<double> p = default_parameters(problem_);
    values.insert(values.end(), p.begin(), p.end());
    return (*evaluator_)(values);
  }

  // Newton on (theta, u2, u4) for v_x' = v_z' = omega_y' = 0, with the model's own right-hand
  // side and central-difference Jacobians.
  Trim solve_trim(double V) const {
    std::array<double, 3> z = {0.1, 0.0, 0.2};
    auto residual = [&](const std::array<double, 3>& q) {
      std::vector<double> f = evaluate(level_state(V, q[0], q[1], q[2]), {0, 0, 0, q[2]});
      return std::array<double, 3>{f[3], f[5], f[16]};
    };
    for (int iteration = 0; iteration < 30; ++iteration) {
      std::array<double, 3> r = residual(z);
      double J[3][3];
      for (int j = 0; j < 3; ++j) {
        const double h = 1e-6;
        std::array<double, 3> plus = z, minus = z;
        plus[j] += h;
        minus[j] -= h;
        std::array<double, 3> rp = residual(plus), rm = residual(minus);
        for (int i = 0; i < 3; ++i) J[i][j] = (rp[i] - rm[i]) / (2 * h);
      }
      // Cramer's rule: the 3x3 system is tiny and well conditioned.
      auto det = [](double a[3][3]) {
        return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
      };
      double d = det(J);
      for (int j = 0; j < 3; ++j) {
        double Jj[3][3];
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) Jj[a][b] = b == j ? -r[a] : J[a][b];
        z[j] += det(Jj) / d;
      }
    }
    Trim trim{level_state(V, z[0], z[1], z[2]), {0, 0, 0, z[2]}, 0, 0};
    std::vector<double> f = evaluate(trim.x, trim.u);
    trim.alpha_deg = std::atan(f[22]) * 180 / std::numbers::pi;
    trim.CL = f[23];
    return trim;
  }

  ocp::Problem problem_ = load_aircraft();
  std::vector<expr::Expr> inputs_, outputs_;
  std::optional<expr::Evaluator> evaluator_;
};

// |value - printed| within half a unit of the printed last digit.
void expect_printed(double value, double printed, int decimals, const char* what, double V) {
  EXPECT_LE(std::abs(value - printed), 0.5 * std::pow(10.0, -decimals) + 1e-12)
      << what << " at " << V << " m/s: " << value << " does not print as " << printed;
}

struct TableRow {
  double V, alpha_deg, u2, u4, CL;
};
// The spec's trim table ("Facts to test against").
constexpr TableRow trim_table[] = {
    {30, 15.44, -10.39, 0.167, 1.055},
    {40, 8.86, -0.16, 0.160, 0.596},
    {50, 5.70, 4.60, 0.193, 0.382},
    {60, 3.97, 7.19, 0.249, 0.265},
};

TEST_F(AircraftModel, HasTheSpecsSizesAndDiscretization) {
  EXPECT_EQ(problem_.x.size(), 22u);
  EXPECT_EQ(problem_.u.size(), 4u);
  EXPECT_EQ(problem_.discretization.N, 20);
  EXPECT_DOUBLE_EQ(problem_.discretization.horizon, 10.0);
  EXPECT_EQ(problem_.discretization.integrator, ocp::Integrator::radau_iia);
  EXPECT_EQ(problem_.discretization.stages, 2);
  EXPECT_EQ(problem_.discretization.steps, 3);
  EXPECT_EQ(problem_.discretization.newton_iterations, 2);
  // 7 envelope rows + 3 obstacles soft, the thrust rate hard
  int soft = 0;
  for (bool s : problem_.stage_constraints.soft) soft += s;
  EXPECT_EQ(soft, 10);
  EXPECT_EQ(problem_.stage_constraints.h.size(), 11u);
  EXPECT_EQ(problem_.state_bounds.size(), 4u);
  EXPECT_EQ(problem_.control_bounds.size(), 4u);
  EXPECT_EQ(problem_.stage_cost.residual.size(), 22u + 4u + 1u);
  EXPECT_EQ(problem_.terminal_cost.residual.size(), 22u);
}

TEST_F(AircraftModel, ParametersAreThoseOfTheArchitecture) {
  const std::map<std::string, std::pair<int, int>> expected = {
      {"x_ref", {22, 1}}, {"u_ref", {4, 1}}, {"Q", {22, 1}}, {"R", {4, 1}}, {"Q_N", {22, 1}}, {"Qbeta", {1, 1}},
      {"W_env_l1", {7, 1}}, {"W_env_l2", {7, 1}}, {"W_obs_l1", {3, 1}}, {"W_obs_l2", {3, 1}}, {"du_max", {3, 1}},
      {"obstacle_center", {3, 3}}, {"obstacle_radius", {3, 1}}, {"obstacle_active", {3, 1}}, {"wind", {3, 1}}};
  ASSERT_EQ(problem_.parameters.size(), expected.size());
  std::map<std::string, const ocp::Parameter*> by_name;
  for (const ocp::Parameter& p : problem_.parameters) by_name[p.name] = &p;
  for (const auto& [name, shape] : expected) {
    ASSERT_TRUE(by_name.count(name)) << name;
    EXPECT_EQ(by_name[name]->rows, shape.first) << name;
    EXPECT_EQ(by_name[name]->cols, shape.second) << name;
  }
  EXPECT_EQ(by_name["R"]->default_value, (std::vector<double>{0.1, 0.1, 0.1, 1}));
  EXPECT_EQ(by_name["du_max"]->default_value, (std::vector<double>{10, 10, 10}));
  // u_ref defaults to the trim's controls: surfaces still, the thrust setpoint at the trim thrust
  EXPECT_EQ(by_name["u_ref"]->default_value, (std::vector<double>{0, 0, 0, by_name["x_ref"]->default_value[21]}));
  EXPECT_EQ(by_name["obstacle_active"]->default_value, std::vector<double>(3, 0.0));
  EXPECT_EQ(by_name["obstacle_radius"]->default_value, std::vector<double>(3, 1.0));
  EXPECT_EQ(by_name["Q_N"]->default_value, by_name["Q"]->default_value);
  const std::vector<double>& Q = by_name["Q"]->default_value;
  EXPECT_EQ(Q[0], 0.1);
  EXPECT_EQ(Q[2], 1.0);
  EXPECT_EQ(Q[6], 10.0);
  EXPECT_EQ(Q[21], 0.0);
  // x_ref defaults to the 50 m/s trim: the right-hand side there is zero (but p' = v)
  std::vector<double> f = evaluate(by_name["x_ref"]->default_value, {0, 0, 0, by_name["x_ref"]->default_value[21]});
  for (int i = 3; i < 22; ++i) EXPECT_NEAR(f[static_cast<std::size_t>(i)], 0.0, 1e-6) << i;
}

TEST_F(AircraftModel, ReproducesTheSpecsTrimTable) {
  for (const TableRow& row : trim_table) {
    Trim trim = solve_trim(row.V);
    expect_printed(trim.alpha_deg, row.alpha_deg, 2, "alpha", row.V);
    expect_printed(trim.x[19], row.u2, 2, "elevator", row.V);
    expect_printed(trim.x[21], row.u4, 3, "thrust", row.V);
    expect_printed(trim.CL, row.CL, 3, "CL", row.V);
    std::vector<double> f = evaluate(trim.x, trim.u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(f[static_cast<std::size_t>(i)], trim.x[3 + static_cast<std::size_t>(i)]);
    for (int i = 3; i < 22; ++i) EXPECT_NEAR(f[static_cast<std::size_t>(i)], 0.0, 1e-6) << "state " << i << " at " << row.V;
  }
}

TEST_F(AircraftModel, ForcesUseOrthonormalisedAxes) {
  // Stretch and skew the attitude off SO(3): with the Gram-Schmidt force model, v' and omega' do
  // not change, because the projected axes are the same.
  std::vector<double> x = level_state(50, 0.1, 4.6, 0.19);
  std::vector<double> stretched = x;
  for (int i = 6; i < 9; ++i) stretched[static_cast<std::size_t>(i)] *= 1.5;
  for (int i = 9; i < 12; ++i) stretched[static_cast<std::size_t>(i)] = 0.7 * x[static_cast<std::size_t>(i)] + 0.2 * x[static_cast<std::size_t>(i - 3)];
  std::vector<double> f = evaluate(x, {0, 0, 0, 0.19}), g = evaluate(stretched, {0, 0, 0, 0.19});
  for (int i : {3, 4, 5, 15, 16, 17}) EXPECT_NEAR(f[static_cast<std::size_t>(i)], g[static_cast<std::size_t>(i)], 1e-9) << i;
}

// Runs the ocpgen program, returning its exit status and standard output.
std::pair<int, std::string> run(const std::string& arguments) {
  std::string command = std::string(OCPGEN_EXE) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

// The number (or the numbers of the list) after "key": in ocpgen eval's JSON, in its "ode" or its
// "print" object.
std::vector<double> json_values(const std::string& json, const std::string& key, bool printed = false) {
  std::size_t print = json.find("\"print\"");
  std::size_t at = json.find("\"" + key + "\": ", printed ? print : 0);
  if (!printed && at > print) return {};
  if (at == std::string::npos) return {};
  const char* p = json.c_str() + at + key.size() + 4;
  std::vector<double> values;
  bool list = *p == '[';
  if (list) ++p;
  do {
    char* end = nullptr;
    values.push_back(std::strtod(p, &end));
    p = end;
    while (*p == ',' || *p == ' ') ++p;
  } while (list && *p != ']');
  return values;
}

TEST_F(AircraftModel, EvalCommandReproducesTheTrimTable) {
  for (const TableRow& row : trim_table) {
    Trim trim = solve_trim(row.V);
    std::string state, control;
    for (double v : trim.x) state += fmt::format("{}{:.17g}", state.empty() ? "" : ",", v);
    for (double v : trim.u) control += fmt::format("{}{:.17g}", control.empty() ? "" : ",", v);
    auto [status, json] = run(fmt::format("eval {} --state {} --control {} --print alpha,CL,u2,u4", model_path, state, control));
    ASSERT_EQ(status, 0) << json;
    ASSERT_EQ(json_values(json, "alpha", true).size(), 1u) << json;
    expect_printed(std::atan(json_values(json, "alpha", true)[0]) * 180 / std::numbers::pi, row.alpha_deg, 2, "alpha", row.V);
    expect_printed(json_values(json, "CL", true)[0], row.CL, 3, "CL", row.V);
    expect_printed(json_values(json, "u2", true)[0], row.u2, 2, "elevator", row.V);
    expect_printed(json_values(json, "u4", true)[0], row.u4, 3, "thrust", row.V);
    for (const char* key : {"v", "e1", "e2", "e3", "omega", "u1", "u2", "u3", "u4"}) {
      std::vector<double> f = json_values(json, key);
      ASSERT_FALSE(f.empty()) << key;
      for (double fi : f) EXPECT_NEAR(fi, 0.0, 1e-6) << key << " at " << row.V;
    }
  }
}

TEST(AircraftFile, PassesOcpgenCheck) {
  auto [status, out] = run("check " + model_path);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("sizes: nx = 22, nu = 4, np = 116, N = 20"), std::string::npos) << out;
  EXPECT_NE(out.find("stage constraints: 11 rows (1 linear hard, 0 nonlinear hard, 10 soft)"), std::string::npos) << out;
}

TEST(CartpoleFile, PassesOcpgenCheck) {
  auto [status, out] = run("check " + std::string(OCPGEN_SOURCE_DIR) + "/models/cartpole.ocp");
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("sizes: nx = 5, nu = 1"), std::string::npos) << out;
}

}  // namespace
}  // namespace ocpgen::model
