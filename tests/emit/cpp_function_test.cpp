// The C++ function emitter's text: exact numbers, determinism, dead-node removal, shared
// subexpressions, readable names, and errors for missing inputs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>

#include "emit/cpp_function.hpp"
#include "emit/model_emitter.hpp"
#include "test_functions.hpp"

namespace ocpgen::emit {
namespace {

using expr::Expr;
using expr::Graph;

TEST(CppNumber, PrintsEveryDoubleExactlyAsAFloatingLiteral) {
  EXPECT_EQ(cpp_number(2.0), "2.0");
  EXPECT_EQ(cpp_number(0.1), "0.10000000000000001");
  EXPECT_EQ(cpp_number(1e-20), "9.9999999999999995e-21");  // fixed-point would print 0
  EXPECT_EQ(cpp_number(-1.5), "(-1.5)");
  EXPECT_EQ(cpp_number(std::numeric_limits<double>::infinity()), "std::numeric_limits<double>::infinity()");
  for (double v : {0.1, 1.0 / 3.0, 6.02214076e23, 4.9e-324}) {
    const std::string s = cpp_number(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
  }
}

// Float: the value rounded to float, nine significant digits (exact for every float) and the
// suffix f, so a constant never widens a float expression to double.
TEST(CppNumber, PrintsEveryFloatExactlyWithTheSuffixF) {
  constexpr auto single = ocp::Precision::float_;
  EXPECT_EQ(cpp_number(2.0, single), "2.0f");
  EXPECT_EQ(cpp_number(0.1, single), "0.100000001f");
  EXPECT_EQ(cpp_number(1e-20, single), "9.99999968e-21f");
  EXPECT_EQ(cpp_number(-1.5, single), "(-1.5f)");
  EXPECT_EQ(cpp_number(1e39, single), "std::numeric_limits<float>::infinity()");  // beyond float's range
  EXPECT_EQ(cpp_number(-std::numeric_limits<double>::infinity(), single), "(-std::numeric_limits<float>::infinity())");
  for (double v : {0.1, 1.0 / 3.0, 6.02214076e23, 1.4e-45}) {
    std::string s = cpp_number(v, single);
    s.pop_back();  // the suffix
    EXPECT_EQ(std::strtof(s.c_str(), nullptr), static_cast<float>(v)) << s;
  }
}

TEST(CppIdentifier, SanitisesModelSymbols) {
  EXPECT_EQ(cpp_identifier("x_ref[3]"), "x_ref_3");
  EXPECT_EQ(cpp_identifier("obstacle_center[0,2]"), "obstacle_center_0_2");
  EXPECT_EQ(cpp_identifier("3d"), "v3d");
}

CppFunction small(Graph& g) {
  const Expr x = g.variable("x0"), y = g.variable("x1");
  const Expr s = sin(x * y);
  g.set_name(s, "lift");
  [[maybe_unused]] const Expr dead = exp(x) * 12345.0;
  return {"small", {{"x", {x, y}}, {"unused", {g.variable("q")}}}, {{"out", {s + s * s, 0.25, x}, ""}}, "", "inline", ""};
}

TEST(EmitFunction, SharesSubexpressionsDropsDeadNodesAndNamesTemporaries) {
  Graph g;
  const std::string text = emit_function(small(g));
  EXPECT_NE(text.find("inline void small(const double* x, [[maybe_unused]] const double* unused, double* out) noexcept {"),
            std::string::npos) << text;
  EXPECT_EQ(text.find("12345"), std::string::npos) << "dead node emitted:\n" << text;
  EXPECT_EQ(text.find("std::exp"), std::string::npos);
  EXPECT_NE(text.find("const double t_lift = std::sin("), std::string::npos) << text;
  EXPECT_NE(text.find("(t_lift * t_lift)"), std::string::npos) << text;
  EXPECT_NE(text.find("out[1] = 0.25;"), std::string::npos) << text;
  EXPECT_NE(text.find("out[2] = x[0];"), std::string::npos) << text;
  // sin appears once: the subexpression is shared, not repeated.
  EXPECT_EQ(text.find("std::sin"), text.rfind("std::sin"));
}

// Every argument and local is a float, every literal a float literal, comparisons' results too.
TEST(EmitFunction, FloatPrecisionSpellsEveryScalarAsFloat) {
  Graph g;
  CppFunction f = small(g);
  const Expr x = f.inputs[0].symbols[0];  // x0
  f.outputs[0].entries.push_back(lt(x, 0.5));
  f.precision = ocp::Precision::float_;
  const std::string text = emit_function(f);
  EXPECT_NE(text.find("inline void small(const float* x, [[maybe_unused]] const float* unused, float* out) noexcept {"),
            std::string::npos) << text;
  EXPECT_NE(text.find("const float t_lift = std::sin("), std::string::npos) << text;
  EXPECT_NE(text.find("out[1] = 0.25f;"), std::string::npos) << text;
  EXPECT_NE(text.find("< 0.5f ? 1.0f : 0.0f)"), std::string::npos) << text;
  EXPECT_EQ(text.find("double"), std::string::npos) << text;
  EXPECT_EQ(emit_declaration(f).find("double"), std::string::npos);
}

TEST(EmitFunction, IsDeterministic) {
  Graph g1, g2;
  EXPECT_EQ(emit_function(small(g1)), emit_function(small(g2)));
  Graph a, b;
  const test::TestFunctions ta = test::build_test_functions(a), tb = test::build_test_functions(b);
  for (std::size_t k = 0; k < ta.functions.size(); ++k) EXPECT_EQ(emit_function(ta.functions[k]), emit_function(tb.functions[k]));
}

TEST(EmitModel, IsDeterministicAndNamesTheModel) {
  const std::vector<GeneratedFile> a = emit_model(test::aircraft_problem()), b = emit_model(test::aircraft_problem());
  // The declarations, the firmware functions and the host-only functions.
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(a[0].path, "aircraft_test_model.hpp");
  EXPECT_EQ(a[1].path, "aircraft_test_model.cpp");
  EXPECT_EQ(a[2].path, "aircraft_test_model_host.cpp");
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].content, b[i].content) << a[i].path;
    EXPECT_NE(a[i].content.find("namespace aircraft_test {"), std::string::npos) << a[i].path;
    EXPECT_EQ(a[i].content.find("&amp;"), std::string::npos) << a[i].path;
  }
}

TEST(EmitFunction, RejectsAVariableNoInputProvides) {
  Graph g;
  const Expr x = g.variable("x"), y = g.variable("y");
  EXPECT_THROW(emit_function({"f", {{"x", {x}}}, {{"out", {x + y}, ""}}, "", "inline", ""}), std::invalid_argument);
}

TEST(EmitSparsity, WritesCompressedColumnsAsConstexprArrays) {
  ad::Sparsity s{3, 2, {0, 2, 3}, {0, 2, 1}};
  EXPECT_EQ(emit_sparsity("J", s),
            "// J: 3 x 2, 3 structural nonzeros, compressed columns\n"
            "static constexpr std::array<int, 3> J_col_start = {0, 2, 3};\n"
            "static constexpr std::array<int, 3> J_row = {0, 2, 1};\n");
}

}  // namespace
}  // namespace ocpgen::emit
