#pragma once
// Counts every call of the global operator new in the test executable that links
// allocation_counter.cpp (which replaces the global allocation functions), so a test can assert
// that a region allocates nothing, in any build type (unlike EIGEN_NO_MALLOC, compiled out in
// release builds).
namespace ocpgen::testing {

long allocation_count() noexcept;

}  // namespace ocpgen::testing
