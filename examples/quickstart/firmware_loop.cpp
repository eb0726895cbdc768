// examples/quickstart/firmware_loop.cpp: the solver in a fixed-rate loop (the tests compile and run it).
#include <aircraft_solver.hpp>

#include "board.hpp"  // read_state, state_reference, wait_for_tick, apply: the application's

static aircraft::Solver solver;  // all memory inside, no heap: keep it static

void control_loop(int steps) {
  aircraft::Solver::Control u = solver.u_ref(0);  // the model's default: the trim's controls
  solver.initialize(board::read_state(), u);      // every node: the measured state and u
  solver.set_du_max_all({10.0, 10.0, 10.0});      // one typed setter per model parameter
  for (int step = 0; step < steps; ++step) {      // firmware: for (;;)
    for (int k = 0; k <= aircraft::Solver::N; ++k) solver.set_x_ref(k, board::state_reference(k));
    solver.preparation();                         // integrate, linearise, QP at the predicted x0
    board::wait_for_tick();
    const ocpgen::Status s = solver.feedback(board::read_state(), u);  // x0 in, u0 out in microseconds
    board::apply(u, s);                           // s != success: u is the safe control
    solver.shift();                               // the plan one interval on
  }
}
