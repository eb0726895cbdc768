/* Two generated solvers in one firmware image, through their C interfaces only: the aircraft and
 * the cart-pole, each in memory this program owns (static arrays: no heap, no globals inside the
 * solvers), taking real-time iterations in turn as a flight computer running two controllers
 * would. The same source runs on the host (tests/firmware), and the test compares the lines.
 *
 * Output, one line per step and solver:
 *   step <solver>:<k> preparation <status> feedback <status> u0 <hex> ...
 * and last `two solvers <bytes> <bytes>`: each solver's memory. Exit status 0 (through semihosting
 * on the target) when every step of both succeeded. */
#include <stdbool.h>

#include "aircraft_c_api.h"
#include "aircraft_trim.h"
#include "cartpole_c_api.h"
#include "text_output.h"

enum { kSteps = 4 };

static _Alignas(AIRCRAFT_SOLVER_ALIGN) unsigned char aircraft_memory[AIRCRAFT_SOLVER_SIZE];
static _Alignas(CARTPOLE_SOLVER_ALIGN) unsigned char cartpole_memory[CARTPOLE_SOLVER_SIZE];

static void print_step(const char* solver, int step, const char* preparation, const char* feedback,
                       const double* u0, int nu) {
  text_write("step ");
  text_write(solver);
  text_write(":");
  text_write_int(step);
  text_write(" preparation ");
  text_write(preparation);
  text_write(" feedback ");
  text_write(feedback);
  text_write(" u0");
  for (int i = 0; i < nu; ++i) {
    text_write(" ");
    text_write_hex(u0[i]);
  }
  text_write("\n");
}

/* The reference of the straight and level flight at step `step`: the trim moving along +x. */
static void aircraft_reference(aircraft_solver* solver, int step) {
  double reference[AIRCRAFT_NX];
  const double dt = 0.5;
  for (int k = 0; k <= AIRCRAFT_N; ++k) {
    aircraft_trim_state(reference, AIRCRAFT_TRIM_SPEED * dt * (step + k));
    aircraft_solver_set_x_ref(solver, k, reference);
  }
}

/* One real-time iteration; the next measurement is the plan's prediction of node 1. */
static bool aircraft_step(aircraft_solver* solver, int step, double x0[AIRCRAFT_NX]) {
  double u0[AIRCRAFT_NU];
  aircraft_reference(solver, step);
  const int prepared = aircraft_solver_preparation(solver);
  const int fed_back = aircraft_solver_feedback(solver, x0, u0);
  print_step("aircraft", step, aircraft_solver_status_text(prepared),
             aircraft_solver_status_text(fed_back), u0, AIRCRAFT_NU);
  aircraft_solver_state(solver, 1, x0);
  aircraft_solver_shift(solver);
  return prepared == AIRCRAFT_STATUS_SUCCESS && fed_back == AIRCRAFT_STATUS_SUCCESS;
}

static bool cartpole_step(cartpole_solver* solver, int step, double x0[CARTPOLE_NX]) {
  double u0[CARTPOLE_NU];
  const int prepared = cartpole_solver_preparation(solver);
  const int fed_back = cartpole_solver_feedback(solver, x0, u0);
  print_step("cartpole", step, cartpole_solver_status_text(prepared),
             cartpole_solver_status_text(fed_back), u0, CARTPOLE_NU);
  cartpole_solver_state(solver, 1, x0);
  cartpole_solver_shift(solver);
  return prepared == CARTPOLE_STATUS_SUCCESS && fed_back == CARTPOLE_STATUS_SUCCESS;
}

int main(void) {
  aircraft_solver* aircraft = aircraft_solver_init(aircraft_memory);
  cartpole_solver* cartpole = cartpole_solver_init(cartpole_memory);
  if (aircraft == NULL || cartpole == NULL) return 1;

  /* The aircraft starts at the trim with the plan flown from it, then is measured 2 m low and
   * 1 m/s to the side, so its first QPs have work to do; the cart-pole hangs at rest and swings
   * up towards its default reference, upright. */
  double aircraft_x[AIRCRAFT_NX];
  const double aircraft_u[AIRCRAFT_NU] = {0, 0, 0, AIRCRAFT_TRIM_THRUST};
  aircraft_trim_state(aircraft_x, 0.0);
  aircraft_solver_initialize(aircraft, aircraft_x, aircraft_u);
  aircraft_x[2] -= 2.0;
  aircraft_x[4] += 1.0;
  double cartpole_x[CARTPOLE_NX] = {0, 0, 0, 0, 0};
  const double cartpole_u[CARTPOLE_NU] = {0};
  cartpole_solver_initialize(cartpole, cartpole_x, cartpole_u);

  bool all_succeeded = true;
  for (int step = 0; step < kSteps; ++step) {
    all_succeeded = aircraft_step(aircraft, step, aircraft_x) && all_succeeded;
    all_succeeded = cartpole_step(cartpole, step, cartpole_x) && all_succeeded;
  }
  text_write("two solvers ");
  text_write_int((long)aircraft_solver_size());
  text_write(" ");
  text_write_int((long)cartpole_solver_size());
  text_write("\n");
  return all_succeeded ? 0 : 1;
}
