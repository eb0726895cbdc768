// The host twin of the firmware image (firmware/aircraft_steps_main.cpp): the same RTI steps from
// the same state (firmware/aircraft_steps_case.hpp), each step's statuses and u0 as exact hex
// doubles, in the image's line format without the ticks. compare_with_qemu.py sets the two side
// by side.
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

#include "aircraft_steps_case.hpp"

int main() {
  auto solver = std::make_unique<steps_solver::Solver>();
  bool all_succeeded = true;
  auto out = [&](const firmware::StepResult& r) {
    all_succeeded = all_succeeded && r.preparation == ocpgen::Status::success &&
                    r.feedback == ocpgen::Status::success;
    std::printf("step %d preparation %s feedback %s qp_iterations %d u0", r.step,
                ocpgen::to_string(r.preparation), ocpgen::to_string(r.feedback), r.qp_iterations);
    for (double v : r.u0) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      std::printf(" %016" PRIx64, bits);
    }
    std::printf("\n");
  };
  firmware::run_steps(*solver, out, [](int, auto&& work) { work(); });
  return all_succeeded ? 0 : 1;
}
