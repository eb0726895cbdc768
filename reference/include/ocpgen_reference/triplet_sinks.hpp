#pragma once
// Receivers for one walk over a sparse matrix's entries: the first records Ipopt's (row, column)
// pattern, the second the values, so that pattern and values come from the same code.
#include <coin/IpTNLP.hpp>

namespace ocpgen::reference {

struct PatternSink {
  static constexpr bool wants_values = false;
  Ipopt::Index* rows;
  Ipopt::Index* cols;
  int count = 0;
  void put(int row, int col, double) {
    rows[count] = row;
    cols[count] = col;
    ++count;
  }
};

struct ValueSink {
  static constexpr bool wants_values = true;
  Ipopt::Number* values;
  int count = 0;
  void put(int, int, double value) { values[count++] = value; }
};

}  // namespace ocpgen::reference
