#pragma once
// What the quickstart's control loop (firmware_loop.cpp) needs from the application: the state
// estimate, the reference, the sampling clock and the actuators. A board implements these; the
// test suite implements them with the simulator's plant (tests/generated/quickstart_test.cpp).
#include <aircraft_solver.hpp>

namespace board {

aircraft::Solver::State read_state();            // the state estimate, now
aircraft::Solver::State state_reference(int k);  // where it should be k intervals after the next tick
void wait_for_tick();                            // until the next sampling instant (every 0.5 s)
void apply(const aircraft::Solver::Control& u, ocpgen::Status s);  // u to the actuators

}  // namespace board
