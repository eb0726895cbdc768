#pragma once
// ocpgen::qp::RiccatiIpm, the interior-point QP solver (riccati_ipm_class.hpp), with every
// member function.
#include "ocpgen/qp/riccati_ipm_iteration.hpp"
#include "ocpgen/qp/riccati_ipm_newton_step.hpp"
#include "ocpgen/qp/riccati_ipm_setup.hpp"
