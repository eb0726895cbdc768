#pragma once
// RiccatiIpm's iteration: the predictor-corrector loop, step length, step and export. With
// riccati_ipm_setup.hpp and riccati_ipm_newton_step.hpp it makes the whole solver; the three
// parts are separate so that each can be compiled in a translation unit of its own (explicit
// instantiation of what it defines: the generated <name>_solver_qp*.cpp, each of which would
// otherwise take the compiler over 0.6 GB with everything inlined into solve).
#include "ocpgen/qp/detail/ipm_products.hpp"
#include "ocpgen/qp/detail/ipm_refinement.hpp"
#include "ocpgen/qp/detail/ipm_solve.hpp"
#include "ocpgen/qp/detail/ipm_step.hpp"
