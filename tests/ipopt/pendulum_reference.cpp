// What the generator emits as <name>_reference.cpp, here for the hand-written pendulum.
#include <ocpgen_reference/solve_main.hpp>

#include "models/pendulum.hpp"

int main(int argc, char** argv) {
  return ocpgen::reference::solve_main<ipopt_test_models::Pendulum<>>(argc, argv);
}
