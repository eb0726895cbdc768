#pragma once
// The solvers a generated solver is made of: ocpgen::RtiSolver (rti/rti_solver.hpp) and
// ocpgen::SqpSolver (sqp/sqp_solver.hpp) on the NLP layer nlp::OcpNlp (nlp/ocp_nlp.hpp), and the
// pair of them on one iterate, ocpgen::RtiWithSqp (rti/rti_with_sqp.hpp).
#include "ocpgen/rti/rti_solver.hpp"
#include "ocpgen/rti/rti_with_sqp.hpp"
#include "ocpgen/sqp/sqp_solver.hpp"
