// The firmware image of the tests: the aircraft solver's RTI steps on a Cortex-M7 (QEMU
// mps2-an500), each step's statuses and u0 (as exact hex doubles) through semihosting, and the
// APB timer's ticks per phase (instructions under `qemu -icount shift=0`: apb_timer.hpp).
//
// Output, one line per step:
//   step <k> preparation <status> feedback <status> qp_iterations <n> u0 <hex> <hex> <hex> <hex>
//   ticks <preparation> <feedback>
// and first a calibration line: the ticks of a loop of exactly 2,000,000 instructions, which
// checks the 40 instructions per tick of apb_timer.hpp on the QEMU that runs the test.
#include "aircraft_steps_case.hpp"
#include "apb_timer.hpp"
#include "semihosting.hpp"

namespace {

// The solver is a static object: its ~1 MB would never fit a stack, and a function-local static
// would need a thread-safe guard (__cxa_guard_acquire).
steps_solver::Solver solver;

#define OCPGEN_NAME_OF(solver) #solver
#define OCPGEN_SOLVER_NAME(solver) OCPGEN_NAME_OF(solver)
#if defined(OCPGEN_STEPS_SOLVER)
constexpr const char* solver_name = OCPGEN_SOLVER_NAME(OCPGEN_STEPS_SOLVER);
#else
constexpr const char* solver_name = "aircraft";
#endif

// 1,000,000 iterations of `subs; bne`: 2,000,000 instructions (plus the two that set up r0)
std::uint32_t calibration_ticks(const firmware::ApbTimer& timer) noexcept {
  const std::uint32_t t0 = timer.ticks();
  std::uint32_t n = 1'000'000;
  asm volatile(
      "1: subs %0, %0, #1\n\t"
      "bne 1b"
      : "+r"(n)
      :
      : "cc");
  return timer.ticks() - t0;
}

}  // namespace

int main() {
  namespace sh = firmware::semihosting;
  firmware::ApbTimer timer;
  std::uint32_t ticks[2] = {0, 0};
  bool all_succeeded = true;
  sh::write("calibration instructions 2000000 ticks ");
  sh::write_int(static_cast<long>(calibration_ticks(timer)));
  sh::write("\n");
  auto time = [&](int phase, auto&& work) {
    const std::uint32_t t0 = timer.ticks();
    work();
    ticks[phase] = timer.ticks() - t0;
  };
  auto out = [&](const firmware::StepResult& r) {
    all_succeeded = all_succeeded && r.preparation == ocpgen::Status::success &&
                    r.feedback == ocpgen::Status::success;
    sh::write("step ");
    sh::write_int(r.step);
    sh::write(" preparation ");
    sh::write(ocpgen::to_string(r.preparation));
    sh::write(" feedback ");
    sh::write(ocpgen::to_string(r.feedback));
    sh::write(" qp_iterations ");
    sh::write_int(r.qp_iterations);
    sh::write(" u0");
    for (double v : r.u0) {
      sh::write(" ");
      sh::write_hex(v);
    }
    sh::write(" ticks ");
    sh::write_int(static_cast<long>(ticks[0]));
    sh::write(" ");
    sh::write_int(static_cast<long>(ticks[1]));
    sh::write("\n");
  };
  firmware::run_steps(solver, out, time);
  sh::write("sizeof(");
  sh::write(solver_name);
  sh::write("::Solver) ");
  sh::write_int(static_cast<long>(sizeof(steps_solver::Solver)));
  sh::write("\n");
  return all_succeeded ? 0 : 1;
}
