#include "model/cpp_names.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <regex>

namespace ocpgen::model {

namespace {

// C++20 [lex.key] and the alternative tokens of [lex.digraph]; import and module are not keywords
// but are refused as well, since they start module declarations.
constexpr std::string_view keywords[] = {
    "alignas", "alignof", "asm", "auto", "bool", "break", "case", "catch", "char", "char8_t", "char16_t",
    "char32_t", "class", "concept", "const", "consteval", "constexpr", "constinit", "const_cast", "continue",
    "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast",
    "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if", "inline",
    "int", "long", "mutable", "namespace", "new", "noexcept", "nullptr", "operator", "private", "protected",
    "public", "register", "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static",
    "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local", "throw", "true",
    "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual", "void", "volatile",
    "wchar_t", "while", "and", "and_eq", "bitand", "bitor", "compl", "not", "not_eq", "or", "or_eq", "xor",
    "xor_eq", "import", "module"};

// Macros of the C and C++ standard headers the generated code includes (directly or through
// Eigen), and those GCC predefines in its default GNU mode (linux, unix).
constexpr std::string_view macros[] = {
    "assert", "errno", "NULL", "EOF", "stdin", "stdout", "stderr", "INFINITY", "NAN", "HUGE_VAL", "HUGE_VALF",
    "HUGE_VALL", "EXIT_SUCCESS", "EXIT_FAILURE", "RAND_MAX", "MB_CUR_MAX", "MB_LEN_MAX", "BUFSIZ", "FILENAME_MAX",
    "FOPEN_MAX", "TMP_MAX", "L_tmpnam", "SEEK_SET", "SEEK_CUR", "SEEK_END", "CLOCKS_PER_SEC", "offsetof",
    "setjmp", "va_arg", "va_copy", "va_end", "va_start", "EDOM", "ERANGE", "EILSEQ", "NDEBUG", "CHAR_BIT",
    "CHAR_MIN", "CHAR_MAX", "MATH_ERRNO", "MATH_ERREXCEPT", "math_errhandling", "DECIMAL_DIG", "SIGABRT",
    "SIGFPE", "SIGILL", "SIGINT", "SIGSEGV", "SIGTERM", "SIG_DFL", "SIG_ERR", "SIG_IGN", "WEOF",
    "ENOENT", "EINVAL", "ENOMEM", "EAGAIN", "EINTR", "EIO", "EPERM", "EACCES", "EEXIST", "EBUSY", "linux",
    "unix", "i386"};

// Families of macros from <climits>, <cfloat>, <cstdint>, <cfenv>, <cmath> (POSIX M_PI, ...).
const std::regex macro_families(
    "(S?CHAR|U?CHAR|U?SHRT|U?INT|U?LONG|U?LLONG|SIZE|PTRDIFF|WCHAR|WINT|SIG_ATOMIC)_(MAX|MIN|WIDTH)|"
    "U?INT(8|16|32|64|MAX|PTR|_LEAST(8|16|32|64)|_FAST(8|16|32|64))_(MAX|MIN|C|WIDTH)|"
    "(FLT|DBL|LDBL)_[A-Z0-9_]+|FP_[A-Z0-9_]+|FE_[A-Z0-9_]+|M_[A-Z0-9_]+|EIGEN_[A-Za-z0-9_]*");

// ocpgen::RtiSolver's public members (runtime/include/ocpgen/rti/rti_solver.hpp), the names the solver
// template adds, the types the model template declares beside Model and NodeData's functions,
// and the namespaces generated code names inside its own namespace.
const std::vector<std::string_view> api_names = {
    "N", "nx", "nu", "np", "nh", "nhN", "dims", "State", "Control", "Parameters", "Qp", "QpSolution",
    "RtiSolver", "parameters", "set_state_guess", "set_control_guess", "state", "control", "multipliers",
    "constraint_values", "terminal_constraint_values", "qp", "options", "qp_options", "stats", "preparation",
    "feedback", "shift", "sqp", "kkt_residual", "Nlp", "nlp", "sqp_options", "sqp_stats", "sqp_", "initialize", "initialized", "initialized_", "default_control",
    "start_at", "Base",
    "Model", "Solver", "StateIndex", "ControlIndex", "SoftRowIndex", "TerminalSoftRowIndex", "NodeData",
    "to_parameters", "from_parameters", "Scalar", "ocpgen", "std", "Eigen"};

template <std::size_t n>
bool among(const std::string_view (&list)[n], const std::string& name) {
  return std::find(std::begin(list), std::end(list), name) != std::end(list);
}

std::optional<std::string> clash(const std::string& name) {
  if (among(keywords, name)) return "is a C++ keyword";
  if (among(macros, name) || std::regex_match(name, macro_families)) return "is a standard C/C++ macro";
  if (name.find("__") != std::string::npos || (name.size() > 1 && name[0] == '_' && std::isupper(name[1]) != 0))
    return "is reserved in C++ (a double underscore, or an underscore and a capital letter first)";
  if (std::find(api_names.begin(), api_names.end(), name) != api_names.end())
    return "is taken by the generated solver's API";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> cpp_name_clash(const std::string& name, bool parameter) {
  if (std::optional<std::string> reason = clash(name)) return reason;
  if (!parameter) return std::nullopt;
  for (const std::string& derived : {"set_" + name, "set_" + name + "_all", name + "_block"}) {
    if (std::find(api_names.begin(), api_names.end(), derived) != api_names.end())
      return fmt::format("gives the setter '{}', which is taken by the generated solver's API", derived);
  }
  return std::nullopt;
}

const std::vector<std::string_view>& generated_api_names() { return api_names; }

}  // namespace ocpgen::model
