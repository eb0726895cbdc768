#pragma once
// Straight-line C++ for a function of expressions: every needed node once, in topological order,
// as a local `const double` (common subexpressions shared, dead nodes dropped), numbers printed
// exactly ({:.17g}; {:.9g}f and `float` throughout for Precision::float_), no heap, noexcept. Output is deterministic: same input, same bytes.
// Outputs are written after every temporary is computed, so an output may alias an input.
#include <string>
#include <vector>

#include "ad/sparsity.hpp"
#include "expr/graph.hpp"
#include "expr/matrix.hpp"
#include "ocp/problem.hpp"

namespace ocpgen::emit {

// `const double* name`, where name[i] is the variable symbols[i].
struct CppInput {
  std::string name;
  std::vector<expr::Expr> symbols;
};

// `double* name`; name[k] = entries[k] for every k (dense column-major, or the structural
// nonzeros of a sparse matrix in pattern order).
struct CppOutput {
  std::string name;
  std::vector<expr::Expr> entries;
  std::string comment;  // e.g. "df/dx, 22 x 22, column-major"
};
CppOutput dense_output(std::string name, const expr::Matrix& m, std::string comment = "");
CppOutput nonzeros_output(std::string name, const ad::SparseMatrix& m, std::string comment = "");

struct CppFunction {
  std::string name;
  std::vector<CppInput> inputs;
  std::vector<CppOutput> outputs;
  std::string comment;            // one line above the definition
  std::string qualifiers = "static";  // e.g. "static" inside a struct, "inline" at namespace scope
  std::string indent = "";        // prefix of every emitted line
  ocp::Precision precision = ocp::Precision::double_;  // the scalar of every argument and local
};

// The whole definition: `<qualifiers> void name(const double* a, ..., double* out, ...) noexcept {...}`.
// Unused inputs are [[maybe_unused]]. Throws std::invalid_argument if an output depends on a
// variable that no input lists.
std::string emit_function(const CppFunction& function);
// Its declaration: the comment and `<qualifiers> void name(const double* a, ..., double* out) noexcept;`.
std::string emit_declaration(const CppFunction& function);

// `static constexpr std::array<int, n> <name>_col_start = {...}; ... <name>_row = {...};`
std::string emit_sparsity(const std::string& name, const ad::Sparsity& pattern, const std::string& indent = "");

// A double as an exact C++ literal: {:.17g}, always a floating literal ("1.0", "1e-20"), negative
// numbers parenthesised, inf / nan through std::numeric_limits. For Precision::float_ the value
// rounded to float, {:.9g} with the suffix f ("0.100000001f"): exact for a float, and no
// promotion to double where it meets a float.
std::string cpp_number(double value, ocp::Precision precision = ocp::Precision::double_);

// "double" or "float".
const char* cpp_scalar(ocp::Precision precision);

// A C++ identifier from a model symbol: "x_ref[3]" -> "x_ref_3".
std::string cpp_identifier(const std::string& name);

}  // namespace ocpgen::emit
