// One real-time iteration of the generated oscillator solver; prints its status and the control.
#include <oscillator_solver.hpp>

#include <cstdio>

int main() {
  static oscillator::Solver solver;
  const oscillator::Solver::State x0{1.0, 0.0};
  solver.initialize(x0, solver.default_control());
  oscillator::Solver::Control u{};
  solver.preparation();
  const ocpgen::Status s = solver.feedback(x0, u);
  std::printf("status %s, u0 = %.6f, np = %d\n", ocpgen::to_string(s), u[0], oscillator::Model::np);
  return s == ocpgen::Status::success && u[0] < 0.0 ? 0 : 1;
}
