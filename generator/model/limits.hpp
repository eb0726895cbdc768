#pragma once
// The front end's limits (docs/language.md, "Limits"): a hostile or mistaken model file gets an
// error at the place it exceeds one, instead of a stack overflow or an exhausted machine. Each is
// far above what a real-time NMPC model needs (the aircraft uses a few thousand graph nodes).
#include <cstddef>

namespace ocpgen::model {

// Bytes of one model file (checked before it is read).
constexpr std::size_t max_file_bytes = std::size_t{16} << 20;
// Files open at once through include (a chain a -> b -> c counts 3).
constexpr int max_include_depth = 32;
// Nesting of expressions (parentheses, brackets, unary operators, calls), the length of one chain
// of binary operators, and the depth of lets defined through other lets.
constexpr int max_nesting = 256;
// Entries of one state, control or parameter, and each of its dimensions.
constexpr int max_size = 100000;
// Loop bodies unrolled in all (nested loops multiply).
constexpr long max_unrolled = 100000;
// Cost and constraint rows and bounds in all.
constexpr std::size_t max_rows = 100000;
// Nodes of the expression graph (model, derivatives and all), and entries of one matrix value.
constexpr int max_graph_nodes = 2000000;

}  // namespace ocpgen::model
