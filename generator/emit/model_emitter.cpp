#include "emit/model_emitter.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "ad/derivatives.hpp"
#include "emit/cpp_function.hpp"
#include "emit/model_types.hpp"
#include "emit/names.hpp"
#include "emit/template_renderer.hpp"
#include "expr/evaluator.hpp"

namespace ocpgen::emit {
namespace {

using expr::Expr;
using expr::Matrix;

std::string integrator_name(ocp::Integrator i) {
  switch (i) {
    case ocp::Integrator::explicit_rk4: return "explicit_rk4";
    case ocp::Integrator::radau_iia: return "radau_iia";
    case ocp::Integrator::gauss_legendre: return "gauss_legendre";
  }
  throw std::invalid_argument("unknown integrator");
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

TemplateData list_of(const std::vector<TemplateData>& items) {
  TemplateData l{TemplateData::type::list};
  for (const TemplateData& i : items) l.push_back(i);
  return l;
}

struct ModelFunction {
  std::string declaration, definition;
};

// Where each function goes: the real-time solver's in <name>_model.cpp, the host's in
// <name>_model_host.cpp; the second derivatives are declared only outside a firmware build (so
// ocpgen::HasSecondDerivatives is false there and no curvature code is compiled), the dense ODE
// Jacobian always (the OcpModel concept asks for it; with the pattern nothing on the firmware
// path calls it).
struct ModelFunctions {
  std::vector<ModelFunction> solver, host_declared_always, host_only;
};

// A vector function of (x, u, p), or of (x, p) at the terminal node, with the structural nonzeros
// of its Jacobians: the generated Model gets its value, its dense Jacobians and their patterns.
struct VectorFunction {
  std::string name, value, what;  // "stage_residual", "r", "r, ny"
  std::vector<Expr> rows;
  bool with_u = false;
  ad::SparseMatrix Jx, Ju;
};

VectorFunction vector_function(const ocp::Problem& problem, std::string name, std::string value, std::string what,
                               const std::vector<Expr>& rows, bool with_u) {
  VectorFunction v{std::move(name), std::move(value), std::move(what), rows, with_u, ad::jacobian(rows, problem.x), {}};
  if (with_u) v.Ju = ad::jacobian(rows, problem.u);
  return v;
}

// The residuals and path constraints, stage and terminal, in the Model's order.
struct VectorFunctions {
  VectorFunction stage_residual, terminal_residual, stage_constraint, terminal_constraint;
};

VectorFunctions vector_functions(const ocp::Problem& problem) {
  return {vector_function(problem, "stage_residual", "r", "r, ny", problem.stage_cost.residual, true),
          vector_function(problem, "terminal_residual", "r", "rN, nyN", problem.terminal_cost.residual, false),
          vector_function(problem, "stage_constraint", "h", "h, nh", problem.stage_constraints.h, true),
          vector_function(problem, "terminal_constraint", "h", "hN, nhN", problem.terminal_constraints.h, false)};
}

// The patterns of every Jacobian the Model defines, as compressed columns.
std::string jacobian_patterns(const ad::SparseMatrix& Jx, const ad::SparseMatrix& Ju, const VectorFunctions& v) {
  std::string out = emit_sparsity("ode_jacobian_x", Jx.pattern, "  ") + emit_sparsity("ode_jacobian_u", Ju.pattern, "  ");
  for (const VectorFunction* f : {&v.stage_residual, &v.terminal_residual, &v.stage_constraint, &v.terminal_constraint}) {
    out += emit_sparsity(f->name + "_jacobian_x", f->Jx.pattern, "  ");
    if (f->with_u) out += emit_sparsity(f->name + "_jacobian_u", f->Ju.pattern, "  ");
  }
  return out;
}

// Everything one model function is made of, in the Model concept's argument order.
class FunctionBuilder {
 public:
  explicit FunctionBuilder(const ocp::Problem& p) : p_(p) {}

  CppInput x() const { return {"x", p_.x}; }
  CppInput u() const { return {"u", p_.u}; }
  CppInput p() const { return {"p", p_.p}; }

  // The declaration inside struct Model and the definition at namespace scope (Model::name).
  ModelFunction emit(std::string name, std::string comment, std::vector<CppInput> in, std::vector<CppOutput> out) const {
    CppFunction f{name, std::move(in), std::move(out), std::move(comment), "static", "  ", p_.precision};
    ModelFunction m;
    m.declaration = emit_declaration(f);
    f.name = "Model::" + name;
    f.qualifiers = "";
    f.indent = "";
    m.definition = emit_function(f);
    return m;
  }

  // name(x, [u,] p, value, Jx, [Ju]) with the dense Jacobians, and name_value(x, [u,] p, value)
  // without them (a line search evaluates trial points without linearising).
  std::vector<ModelFunction> emit_with_value(const VectorFunction& v, const std::string& comment) const {
    std::vector<CppInput> in = {x()};
    if (v.with_u) in.push_back(u());
    in.push_back(p());
    const CppOutput value{v.value, v.rows, v.what};
    const int m = static_cast<int>(v.rows.size());
    std::vector<CppOutput> out = {value};
    out.push_back(dense_output("Jx", v.Jx.to_dense(), fmt::format("d{}/dx, {} x {}, column-major", v.value, m, p_.x.size())));
    if (v.with_u) out.push_back(dense_output("Ju", v.Ju.to_dense(), fmt::format("d{}/du, {} x {}, column-major", v.value, m, p_.u.size())));
    return {emit(v.name, comment, in, std::move(out)), emit(v.name + "_value", fmt::format("the value of {} without the Jacobians: {}", v.name, v.what), in, {value})};
  }

  // A new input vector of n weights named `name`: the c of the weighted Hessians.
  CppInput weights(const std::string& name, std::size_t n) const {
    CppInput in{name, {}};
    for (std::size_t i = 0; i < n; ++i) in.symbols.push_back(p_.graph->variable(fmt::format("{}[{}]", name, i)));
    return in;
  }

  // H = d2(c' rows)/dz2 with z = [x; u] (or x alone), dense: the second derivatives the SQP's
  // constraint curvature and the reference's exact Hessian of the Lagrangian take.
  CppOutput weighted_hessian(const std::vector<Expr>& rows, const CppInput& c, bool with_u) const {
    std::vector<Expr> z = p_.x;
    if (with_u) z.insert(z.end(), p_.u.begin(), p_.u.end());
    const int n = static_cast<int>(z.size());
    // The lower triangle mirrored: exactly symmetric (the two triangles of the Jacobian of the
    // gradient are built along different paths and differ by rounding), half the code.
    Matrix H = ad::hessian(rows, c.symbols, z).to_dense();
    for (int j = 1; j < n; ++j)
      for (int i = 0; i < j; ++i) H(i, j) = H(j, i);
    return dense_output("H", H, fmt::format("{} x {}, column-major, symmetric", n, n));
  }

  // One weighted-Hessian function: name(x, [u,] p, c, H).
  ModelFunction emit_hessian(const std::string& name, const std::string& what, const std::vector<Expr>& rows, bool with_u) const {
    const CppInput c = weights("c", rows.size());
    std::vector<CppInput> in = {x()};
    if (with_u) in.push_back(u());
    in.push_back(p());
    in.push_back(c);
    return emit(name, fmt::format("H = d2(c' {})/d{}2", what, with_u ? "[x; u]" : "x"), std::move(in), {weighted_hessian(rows, c, with_u)});
  }

 private:
  const ocp::Problem& p_;
};

std::vector<int> soft_rows(const ocp::ConstraintRows& rows) {
  std::vector<int> idx;
  for (std::size_t i = 0; i < rows.soft.size(); ++i)
    if (rows.soft[i]) idx.push_back(static_cast<int>(i));
  return idx;
}

std::string ints(const std::vector<int>& v) {
  std::vector<std::string> s;
  for (int i : v) s.push_back(std::to_string(i));
  return join(s);
}

// The product rows of ode_forward: row r of dS^T = sum over the nonzeros fx(r, c) of fx(r, c) times
// row c of S^T, one loop over the nx+nu contiguous columns per row (vectorisable, the sum kept in
// registers). A constant nonzero is written as its literal, so the compiler folds products by 1.
std::string emit_forward_rows(const ad::SparseMatrix& Jx, ocp::Precision precision, const std::string& indent) {
  std::string out;
  for (int r = 0; r < Jx.pattern.rows; ++r) {
    std::vector<std::string> terms;
    for (int c = 0; c < Jx.pattern.cols; ++c) {
      const int k = Jx.pattern.find(r, c);
      if (k < 0) continue;
      const Expr v = Jx.values[static_cast<std::size_t>(k)];
      const std::string factor = v.is_constant() ? cpp_number(v.constant_value(), precision) : fmt::format("jx[{}]", k);
      terms.push_back(fmt::format("{} * St[{} * nw + j]", factor, c));
    }
    std::string sum;
    for (std::size_t t = 0; t < terms.size(); ++t) sum += (t ? " + " : "") + terms[t];
    out += fmt::format("{0}for (int j = 0; j < nw; ++j) dSt[{1} * nw + j] = {2};\n", indent, r, terms.empty() ? cpp_number(0.0, precision) : sum);
  }
  return out;
}


struct BoundSets {
  std::vector<Expr> lbx, ubx, lbu, ubu;
  std::vector<int> idxbx, idxbu;
};

BoundSets bound_sets(const ocp::Problem& problem) {
  BoundSets s;
  for (const ocp::Bound& bd : problem.state_bounds) { s.idxbx.push_back(bd.index); s.lbx.push_back(bd.lower); s.ubx.push_back(bd.upper); }
  for (const ocp::Bound& bd : problem.control_bounds) { s.idxbu.push_back(bd.index); s.lbu.push_back(bd.lower); s.ubu.push_back(bd.upper); }
  return s;
}

// f, its dense Jacobians (host), and its structural nonzeros, which ode_forward (in the template)
// multiplies into the sensitivities.
void add_ode_functions(ModelFunctions& f, const ocp::Problem& problem, const FunctionBuilder& b,
                       const ad::SparseMatrix& Jx, const ad::SparseMatrix& Ju) {
  const int nx = static_cast<int>(problem.x.size()), nu = static_cast<int>(problem.u.size());
  f.solver.push_back(b.emit("ode", "f(x, u, p) = dx/dt", {b.x(), b.u(), b.p()}, {{"f", problem.ode, "f, nx"}}));
  f.host_declared_always.push_back(
      b.emit("ode_jacobian", "f and its Jacobians", {b.x(), b.u(), b.p()},
             {{"f", problem.ode, "f, nx"},
              dense_output("Jx", Jx.to_dense(), fmt::format("df/dx, {} x {}, column-major", nx, nx)),
              dense_output("Ju", Ju.to_dense(), fmt::format("df/du, {} x {}, column-major", nx, nu))}));
  f.solver.push_back(b.emit("ode_jacobian_nonzeros", "f and the structural nonzeros of df/dx and df/du, in pattern order",
                            {b.x(), b.u(), b.p()},
                            {{"f", problem.ode, "f, nx"},
                             nonzeros_output("jx", Jx, fmt::format("df/dx, {} nonzeros", Jx.pattern.nnz())),
                             nonzeros_output("ju", Ju, fmt::format("df/du, {} nonzeros", Ju.pattern.nnz()))}));
}

// The cost, constraint and bound functions the real-time solver calls (each vector function with
// its value-only twin), and the second derivatives (host).
void add_stage_functions(ModelFunctions& f, const ocp::Problem& problem, const FunctionBuilder& b, const BoundSets& bs,
                         const VectorFunctions& v) {
  const auto& sc = problem.stage_constraints;
  const auto& tc = problem.terminal_constraints;
  const auto add = [&](std::vector<ModelFunction> functions) { f.solver.insert(f.solver.end(), functions.begin(), functions.end()); };
  add(b.emit_with_value(v.stage_residual, "stage least-squares residual and its Jacobians"));
  f.solver.push_back(b.emit("stage_weights", "stage weights w(p)", {b.p()}, {{"w", problem.stage_cost.weight, "w, ny"}}));
  add(b.emit_with_value(v.terminal_residual, "terminal residual and its Jacobian"));
  f.solver.push_back(b.emit("terminal_weights", "terminal weights wN(p)", {b.p()}, {{"w", problem.terminal_cost.weight, "wN, nyN"}}));
  add(b.emit_with_value(v.stage_constraint, "stage path constraints and their Jacobians"));
  f.solver.push_back(b.emit("stage_constraint_bounds", "bounds lh(p) <= h <= uh(p)", {b.p()}, {{"lh", sc.lower, ""}, {"uh", sc.upper, ""}}));
  add(b.emit_with_value(v.terminal_constraint, "terminal path constraints and their Jacobian"));
  f.solver.push_back(b.emit("terminal_constraint_bounds", "bounds of the terminal constraints", {b.p()}, {{"lh", tc.lower, ""}, {"uh", tc.upper, ""}}));
  f.host_only.push_back(b.emit_hessian("ode_hessian", "f", problem.ode, true));
  f.host_only.push_back(b.emit_hessian("stage_residual_hessian", "r", problem.stage_cost.residual, true));
  f.host_only.push_back(b.emit_hessian("stage_constraint_hessian", "h", sc.h, true));
  f.host_only.push_back(b.emit_hessian("terminal_residual_hessian", "rN", problem.terminal_cost.residual, false));
  f.host_only.push_back(b.emit_hessian("terminal_constraint_hessian", "hN", tc.h, false));
  f.solver.push_back(b.emit("state_bounds", "lbx(p) <= x[idxbx] <= ubx(p)", {b.p()}, {{"lbx", bs.lbx, ""}, {"ubx", bs.ubx, ""}}));
  f.solver.push_back(b.emit("control_bounds", "lbu(p) <= u[idxbu] <= ubu(p)", {b.p()}, {{"lbu", bs.lbu, ""}, {"ubu", bs.ubu, ""}}));
  f.solver.push_back(b.emit("stage_slack_weights", "slack penalties zl, zu (L1) and Zl, Zu (L2) of the soft stage rows", {b.p()},
                            {{"zl", sc.z_lower, ""}, {"zu", sc.z_upper, ""}, {"Zl", sc.Z_lower, ""}, {"Zu", sc.Z_upper, ""}}));
  f.solver.push_back(b.emit("terminal_slack_weights", "slack penalties of the soft terminal rows", {b.p()},
                            {{"zl", tc.z_lower, ""}, {"zu", tc.z_upper, ""}, {"Zl", tc.Z_lower, ""}, {"Zu", tc.Z_upper, ""}}));
}

TemplateData key_values(const std::vector<std::pair<std::string, std::string>>& items) {
  std::vector<TemplateData> list;
  for (const auto& [k, v] : items) {
    TemplateData d;
    d.set("key", k);
    d.set("value", v);
    list.push_back(d);
  }
  return list_of(list);
}

TemplateData index_sets(const std::vector<std::pair<std::string, std::vector<int>>>& sets) {
  std::vector<TemplateData> list;
  for (const auto& [k, v] : sets) {
    TemplateData d;
    d.set("key", k);
    d.set("size", std::to_string(v.size()));
    d.set("values", ints(v));
    list.push_back(d);
  }
  return list_of(list);
}

TemplateData texts(const std::vector<ModelFunction>& functions, std::string ModelFunction::*part) {
  std::vector<TemplateData> list;
  for (const ModelFunction& f : functions) {
    TemplateData d;
    d.set("text", f.*part);
    list.push_back(d);
  }
  return list_of(list);
}

// The keys of the header: sizes, discretisation, index sets, defaults, sparsity, declarations.
TemplateData header_data(const ocp::Problem& problem, const ModelFunctions& f, const BoundSets& bs,
                         const ad::SparseMatrix& Jx, const ad::SparseMatrix& Ju, const VectorFunctions& v) {
  const auto& sc = problem.stage_constraints;
  const auto& tc = problem.terminal_constraints;
  const std::vector<int> idxsh = soft_rows(sc), idxshN = soft_rows(tc);
  const auto size = [](const auto& v) { return std::to_string(v.size()); };
  std::vector<std::string> defaults;
  for (const ocp::Parameter& par : problem.parameters)
    for (double v : par.default_value) defaults.push_back(cpp_number(v, problem.precision));
  if (defaults.size() != problem.p.size()) throw std::invalid_argument("emit_model: default parameter values do not match np");
  const expr::OperationCount f_ops = expr::count_operations(problem.ode);
  TemplateData data;
  data.set("name", problem.name);
  data.set("firmware_macro", firmware_macro(problem.name));
  data.set("summary", fmt::format("nx = {}, nu = {}, np = {}; f has {} operations, df/dx {} and df/du {} structural nonzeros.",
                                  problem.x.size(), problem.u.size(), problem.p.size(), f_ops.nodes, Jx.pattern.nnz(), Ju.pattern.nnz()));
  data.set("sizes", key_values({{"nx", size(problem.x)}, {"nu", size(problem.u)}, {"np", size(problem.p)},
                                {"N", std::to_string(problem.discretization.N)}, {"ny", size(problem.stage_cost.residual)},
                                {"nyN", size(problem.terminal_cost.residual)}, {"nh", size(sc.h)}, {"nhN", size(tc.h)},
                                {"nbx", size(bs.idxbx)}, {"nbu", size(bs.idxbu)}, {"nsh", size(idxsh)}, {"nshN", size(idxshN)}}));
  data.set("dt", cpp_number(problem.discretization.dt(), problem.precision));
  data.set("scalar", cpp_scalar(problem.precision));
  data.set("integrator", integrator_name(problem.discretization.integrator));
  data.set("integrator_stages", std::to_string(problem.discretization.stages));
  data.set("integrator_steps", std::to_string(problem.discretization.steps));
  data.set("newton_iterations", std::to_string(problem.discretization.newton_iterations));
  data.set("index_sets", index_sets({{"idxbx", bs.idxbx}, {"idxbu", bs.idxbu}, {"idxsh", idxsh}, {"idxshN", idxshN}}));
  data.set("default_parameters", join(defaults));
  data.set("sparsity", jacobian_patterns(Jx, Ju, v));
  std::vector<ModelFunction> always = f.solver;
  always.insert(always.end(), f.host_declared_always.begin(), f.host_declared_always.end());
  data.set("declarations", texts(always, &ModelFunction::declaration));
  data.set("host_declarations", texts(f.host_only, &ModelFunction::declaration));
  add_model_types(data, problem);
  return data;
}

}  // namespace

std::vector<GeneratedFile> emit_model(const ocp::Problem& problem) {
  if (!problem.graph) throw std::invalid_argument("emit_model: problem without a graph");
  const FunctionBuilder b(problem);
  const ad::SparseMatrix Jx = ad::jacobian(problem.ode, problem.x);
  const ad::SparseMatrix Ju = ad::jacobian(problem.ode, problem.u);
  const BoundSets bs = bound_sets(problem);
  const VectorFunctions v = vector_functions(problem);
  ModelFunctions f;
  add_ode_functions(f, problem, b, Jx, Ju);
  add_stage_functions(f, problem, b, bs, v);

  const TemplateData header = header_data(problem, f, bs, Jx, Ju, v);
  TemplateData solver;
  solver.set("name", problem.name);
  solver.set("functions", texts(f.solver, &ModelFunction::definition));
  solver.set("scalar", cpp_scalar(problem.precision));
  solver.set("forward_rows", emit_forward_rows(Jx, problem.precision, "  "));
  TemplateData host;
  host.set("name", problem.name);
  host.set("firmware_macro", firmware_macro(problem.name));
  std::vector<ModelFunction> host_functions = f.host_declared_always;
  host_functions.insert(host_functions.end(), f.host_only.begin(), f.host_only.end());
  host.set("functions", texts(host_functions, &ModelFunction::definition));
  return {{problem.name + "_model.hpp", render_template("model.hpp", header)},
          {problem.name + "_model.cpp", render_template("model.cpp", solver)},
          {problem.name + "_model_host.cpp", render_template("model_host.cpp", host)}};
}

}  // namespace ocpgen::emit
