#pragma once
// RiccatiIpm's data checks, loading, cold and warm start, and the residuals of an iterate with
// the infeasibility certificate (see riccati_ipm_iteration.hpp for why this is a part).
#include "ocpgen/qp/detail/ipm_products.hpp"
#include "ocpgen/qp/detail/ipm_residuals.hpp"
#include "ocpgen/qp/detail/ipm_setup.hpp"
