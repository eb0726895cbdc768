// The README's solver loop as written: examples/quickstart/firmware_loop.cpp compiled into this
// test against the simulator's plant (this file is its board), and the README's code block
// compared with that file, so the two cannot drift apart.
#include <gtest/gtest.h>

#include <aircraft_solver.hpp>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "aircraft_plant.hpp"
#include "board.hpp"
#include "trim.hpp"

void control_loop(int steps);  // examples/quickstart/firmware_loop.cpp

namespace {

using State = aircraft::Solver::State;
using Control = aircraft::Solver::Control;
using idx = flight::StateIndex;
constexpr double dt = aircraft::Model::dt;

// The simulated board: the plant flown with the last applied control, a straight-and-level
// reference at the trim moving along +x.
struct SimulatedBoard {
  flight::Trim trim = flight::wings_level_trim(50.0);
  flight::AircraftPlant plant;
  State x = trim.state;
  Control u = trim.control;
  double t = 0.0;
  std::vector<ocpgen::Status> statuses;
  std::vector<Control> controls;
};
SimulatedBoard& sim() {
  static SimulatedBoard b;
  return b;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every ```cpp block of a markdown text, fences removed.
std::vector<std::string> cpp_blocks(const std::string& markdown) {
  std::vector<std::string> blocks;
  const std::string open = "```cpp\n", close = "```\n";
  for (std::size_t b = markdown.find(open); b != std::string::npos; b = markdown.find(open, b)) {
    const std::size_t start = b + open.size(), end = markdown.find(close, start);
    if (end == std::string::npos) break;
    blocks.push_back(markdown.substr(start, end - start));
    b = end + close.size();
  }
  return blocks;
}

TEST(Quickstart, TheReadmeQuotesFirmwareLoopVerbatim) {
  const std::string loop = read_text(OCPGEN_SOURCE_DIR "/examples/quickstart/firmware_loop.cpp");
  ASSERT_FALSE(loop.empty());
  const std::vector<std::string> blocks = cpp_blocks(read_text(OCPGEN_SOURCE_DIR "/README.md"));
  bool quoted = false;
  for (const std::string& b : blocks) quoted = quoted || b == loop;
  EXPECT_TRUE(quoted) << "README.md has no ```cpp block equal to examples/quickstart/firmware_loop.cpp";
}

TEST(Quickstart, FirmwareLoopFliesStraightAndLevelWithSuccessAndBoundedControls) {
  const int steps = 8;
  control_loop(steps);
  const SimulatedBoard& b = sim();
  ASSERT_EQ(static_cast<int>(b.statuses.size()), steps);
  for (int s = 0; s < steps; ++s) {
    EXPECT_EQ(b.statuses[s], ocpgen::Status::success) << "step " << s;
    const Control& u = b.controls[s];
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(std::isfinite(u[i]));
      EXPECT_LE(std::abs(u[i]), 10.0 + 1e-9) << "surface rate " << i << ", step " << s;
    }
    EXPECT_GE(u[3], -1e-9);
    EXPECT_LE(u[3], 1.0 + 1e-9);
  }
  EXPECT_NEAR(b.x[idx::p], 50.0 * b.t, 1.0);
  EXPECT_NEAR(b.x[idx::p + 2], 0.0, 1.0);
  EXPECT_NEAR(b.x[idx::v], 50.0, 0.5);
}

// A solver nobody initialised: preparation() waits, the first feedback starts at the measured
// state; no NaN, no zero-thrust plan for ever.
TEST(Quickstart, DefaultConstructedSolverStartsAtTheFirstMeasurement) {
  auto solver = std::make_unique<aircraft::Solver>();
  EXPECT_FALSE(solver->initialized());
  const flight::Trim trim = flight::wings_level_trim(50.0);
  Control u{};
  for (int step = 0; step < 4; ++step) {
    State reference = trim.state;
    for (int k = 0; k <= aircraft::Solver::N; ++k) {
      reference[idx::p] = 50.0 * dt * (step + k);
      solver->set_x_ref(k, reference);
    }
    EXPECT_EQ(solver->preparation(), ocpgen::Status::success);
    State x = trim.state;
    x[idx::p] = 50.0 * dt * step;
    EXPECT_EQ(solver->feedback(x, u), ocpgen::Status::success) << "step " << step;
    EXPECT_TRUE(solver->initialized());
    for (double v : u) EXPECT_TRUE(std::isfinite(v));
    EXPECT_NEAR(u[3], trim.control[3], 0.05) << "the thrust of the trim, step " << step;
    solver->shift();
  }
}

}  // namespace

namespace board {

State read_state() { return sim().x; }

State state_reference(int k) {
  State x = sim().trim.state;
  x[idx::p] = 50.0 * (sim().t + dt * (k + 1));  // node 0 is the next measurement
  return x;
}

void wait_for_tick() {
  SimulatedBoard& b = sim();
  const auto rates = [](double) { return flight::Vec3{10.0, 10.0, 10.0}; };
  b.x = b.plant.advance(b.x, b.u, b.t, dt, rates);
  b.t += dt;
}

void apply(const Control& u, ocpgen::Status s) {
  sim().u = u;
  sim().controls.push_back(u);
  sim().statuses.push_back(s);
}

}  // namespace board
