/* The generated C interface, from C11 (-std=c11 -Wall -Wextra -pedantic -Werror): two generated
 * solvers, the aircraft and the cart-pole, linked into one program, each in memory the program
 * owns. The aircraft flies straight and level for 10 s, each measurement the plan's prediction of
 * the next node; the cart-pole takes one real-time iteration. Exit status 0: every check held. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aircraft_c_api.h"
#include "aircraft_trim.h"
#include "cartpole_c_api.h"

static _Alignas(AIRCRAFT_SOLVER_ALIGN) unsigned char aircraft_memory[AIRCRAFT_SOLVER_SIZE];
static _Alignas(CARTPOLE_SOLVER_ALIGN) unsigned char cartpole_memory[CARTPOLE_SOLVER_SIZE];

static int failures = 0;
#define CHECK(condition)                                                     \
  do {                                                                       \
    if (!(condition)) {                                                      \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #condition); \
      ++failures;                                                            \
    }                                                                        \
  } while (0)

static void fly_aircraft(void) {
  const double dt = 0.5, speed = AIRCRAFT_TRIM_SPEED;
  const double u_trim[AIRCRAFT_NU] = {0, 0, 0, AIRCRAFT_TRIM_THRUST};
  const double rates[3] = {10.0, 10.0, 10.0};
  double x[AIRCRAFT_NX], reference[AIRCRAFT_NX], u[AIRCRAFT_NU];
  aircraft_solver* solver = aircraft_solver_init(aircraft_memory);
  CHECK(solver != NULL);
  CHECK(aircraft_solver_init(aircraft_memory + 1) == NULL); /* misaligned */
  CHECK(aircraft_solver_size() <= AIRCRAFT_SOLVER_SIZE);
  /* the bound reserves at most 1.6 times the solver: tight enough to plan a part's memory with */
  CHECK(AIRCRAFT_SOLVER_SIZE <= aircraft_solver_size() / 5 * 8);
  if (solver == NULL) return;
  aircraft_trim_state(x, 0.0);
  aircraft_solver_initialize(solver, x, u_trim);
  aircraft_solver_set_du_max_all(solver, rates);
  CHECK(aircraft_solver_set_Qbeta(solver, AIRCRAFT_N + 1, 1.0) == -1); /* node out of range */
  for (int step = 0; step < 20; ++step) {
    for (int k = 0; k <= AIRCRAFT_N; ++k) {
      aircraft_trim_state(reference, speed * dt * (step + k));
      CHECK(aircraft_solver_set_x_ref(solver, k, reference) == 0);
    }
    const int prepared = aircraft_solver_preparation(solver);
    const int status = aircraft_solver_feedback(solver, x, u);
    if (prepared != AIRCRAFT_STATUS_SUCCESS || status != AIRCRAFT_STATUS_SUCCESS)
      fprintf(stderr, "step %d: %s, %s\n", step, aircraft_solver_status_text(prepared), aircraft_solver_status_text(status));
    CHECK(prepared == AIRCRAFT_STATUS_SUCCESS);
    CHECK(status == AIRCRAFT_STATUS_SUCCESS);
    for (int i = 0; i < 3; ++i) CHECK(isfinite(u[i]) && fabs(u[i]) <= rates[i] + 1e-9);
    CHECK(fabs(u[3] - u_trim[3]) < 0.05); /* the trim's thrust */
    CHECK(aircraft_solver_state(solver, 1, x) == 0); /* the measurement: the plan's next node */
    aircraft_solver_shift(solver);
  }
  CHECK(fabs(x[0] - speed * dt * 20) < 1.0);
  CHECK(fabs(x[1]) < 0.1 && fabs(x[2]) < 0.1);
  CHECK(fabs(x[3] - speed) < 0.1);
}

static void swing_cartpole(void) {
  const double hanging[CARTPOLE_NX] = {0, 0, 0, 0, 0};
  const double no_force[CARTPOLE_NU] = {0};
  double u[CARTPOLE_NU];
  cartpole_solver* solver = cartpole_solver_init(cartpole_memory);
  CHECK(solver != NULL);
  CHECK(cartpole_solver_size() <= CARTPOLE_SOLVER_SIZE && CARTPOLE_SOLVER_SIZE <= cartpole_solver_size() / 5 * 8);
  if (solver == NULL) return;
  cartpole_solver_initialize(solver, hanging, no_force);
  cartpole_solver_set_F_max_all(solver, 20.0);
  CHECK(cartpole_solver_preparation(solver) == CARTPOLE_STATUS_SUCCESS);
  CHECK(cartpole_solver_feedback(solver, hanging, u) == CARTPOLE_STATUS_SUCCESS);
  CHECK(isfinite(u[0]) && fabs(u[0]) <= 200.0 + 1e-9);
}

int main(void) {
  CHECK(strcmp(aircraft_solver_status_text(AIRCRAFT_STATUS_SUCCESS), "success") == 0);
  CHECK(strcmp(cartpole_solver_status_text(CARTPOLE_STATUS_NONFINITE_INPUT), "nonfinite_input") == 0);
  CHECK(strcmp(aircraft_solver_status_text(-1), "unknown") == 0);
  fly_aircraft();
  swing_cartpole();
  printf("%s: %d failed checks\n", failures == 0 ? "pass" : "FAIL", failures);
  return failures == 0 ? 0 : 1;
}
