#pragma once
// RiccatiIpm's Newton step: the backward Riccati factorisation, the right-hand side sweep and the
// forward pass (see riccati_ipm_iteration.hpp for why this is a part).
#include "ocpgen/qp/detail/ipm_factorisation.hpp"
#include "ocpgen/qp/detail/ipm_newton.hpp"
#include "ocpgen/qp/detail/ipm_products.hpp"
