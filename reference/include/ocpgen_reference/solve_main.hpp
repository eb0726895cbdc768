#pragma once
// The command-line entry of a model's reference solver. The generator emits, per model,
//   int main(int argc, char** argv) { return ocpgen::reference::solve_main<name::Model>(argc, argv); }
// Usage: <name>_reference --x0 "v,v,..." | --x0-file F  [--params F] [--param "node index value..."]
//          [--guess F.csv] [--output F.csv|F.json|-] [--format csv|json] [--tol T] [--max-iter K]
//          [--print-level L] [--hessian auto|exact|limited-memory|finite-difference]
//          [--check-derivatives [--second-order]]
// Exit status: 0 solved (or no derivative errors), 1 Ipopt did not converge (the solution is still
// written) or the checker found errors, 2 bad usage or input, 3 any other failure.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <ocpgen_reference/input_files.hpp>
#include <ocpgen_reference/solution_io.hpp>
#include <ocpgen_reference/solve.hpp>
#include <string>
#include <vector>

namespace ocpgen::reference {

namespace detail {

// What the command line gave, before any of it is read or checked.
struct MainArguments {
  std::string x0_list, x0_file, params_file, guess_file, output = "-", format, hessian = "auto";
  std::vector<std::string> param_lines;
  Options options;
  bool check = false, second_order = false;
};

inline void add_main_options(CLI::App& cli, MainArguments& a) {
  cli.add_option("--x0", a.x0_list, "initial state, nx numbers");
  cli.add_option("--x0-file", a.x0_file, "file holding the initial state");
  cli.add_option("--params", a.params_file, "parameter overrides, lines 'node index value...' (node * = all)");
  cli.add_option("--param", a.param_lines, "one parameter override line");
  cli.add_option("--guess", a.guess_file, "initial guess, a CSV with x_i and u_i columns (write_csv's layout)");
  cli.add_option("--output,-o", a.output, "solution file, '-' for standard output");
  cli.add_option("--format", a.format, "csv or json (default: from the output's extension, else csv)")
      ->check(CLI::IsMember({"csv", "json"}));
  cli.add_option("--tol", a.options.tol, "Ipopt's tol");
  cli.add_option("--max-iter", a.options.max_iter, "Ipopt's max_iter");
  cli.add_option("--print-level", a.options.print_level, "Ipopt's print_level (0 = silent)");
  cli.add_option("--hessian", a.hessian,
                 "auto (default: exact if the model has second derivatives, else limited-memory), exact, "
                 "limited-memory or finite-difference")
      ->check(CLI::IsMember({"auto", "exact", "limited-memory", "finite-difference"}));
  cli.add_flag("--check-derivatives", a.check,
               "run Ipopt's first-order derivative checker at the guess instead");
  cli.add_flag("--second-order", a.second_order,
               "with --check-derivatives: Ipopt's second-order test of the --hessian chosen "
               "(auto: exact if the model has second derivatives, else finite-difference)")
      ->needs("--check-derivatives");
}

inline Hessian hessian_named(const std::string& hessian) {
  return hessian == "exact"               ? Hessian::exact
         : hessian == "limited-memory"    ? Hessian::limited_memory
         : hessian == "finite-difference" ? Hessian::finite_difference
                                          : Hessian::automatic;
}

template <OcpModel M>
std::array<double, M::nx> read_x0(const MainArguments& a) {
  if (a.x0_list.empty() == a.x0_file.empty())
    throw std::invalid_argument("give exactly one of --x0, --x0-file");
  const std::vector<double> x0_values = parse_numbers(a.x0_file.empty() ? a.x0_list : read_text_file(a.x0_file));
  if (x0_values.size() != static_cast<std::size_t>(M::nx))
    throw std::invalid_argument(
        fmt::format("x0 has {} numbers, the model {} states", x0_values.size(), M::nx));
  std::array<double, M::nx> x0{};
  std::copy(x0_values.begin(), x0_values.end(), x0.begin());
  return x0;
}

// The defaults, then the --params file, then each --param line in order.
template <OcpModel M>
Parameters<M> read_parameters(const MainArguments& a) {
  Parameters<M> params = default_parameters<M>();
  if (!a.params_file.empty())
    apply_overrides<M>(params, parse_parameter_overrides(read_text_file(a.params_file)));
  for (const std::string& line : a.param_lines) apply_overrides<M>(params, parse_parameter_overrides(line));
  return params;
}

template <OcpModel M>
void write_solution(const MainArguments& a, const Solution<M>& solution) {
  const bool json = a.format.empty() ? a.output.ends_with(".json") : a.format == "json";
  std::ofstream file;
  if (a.output != "-") {
    file.open(a.output);
    if (!file) throw std::invalid_argument("cannot write " + a.output);
  }
  std::ostream& out = a.output == "-" ? std::cout : file;
  if (json)
    write_json<M>(out, solution);
  else
    write_csv<M>(out, solution);
}

// The work after parsing; throws std::invalid_argument on bad input, for exit status 2.
template <OcpModel M>
int run_main(MainArguments& a) {
  resolve_hessian<M>(a.options.hessian);  // exact on a model without second derivatives is bad usage
  const std::array<double, M::nx> x0 = read_x0<M>(a);
  const Parameters<M> params = read_parameters<M>(a);
  const Guess<M> guess = a.guess_file.empty() ? constant_guess<M>(x0)
                                              : guess_from_table<M>(parse_table(read_text_file(a.guess_file)));
  if (a.check) {
    const DerivativeCheck result =
        check_derivatives<M>(x0, params, guess, {.second_order = a.second_order, .hessian = a.options.hessian});
    std::cout << result.log;
    return result.errors == 0 ? 0 : 1;
  }
  const Solution<M> solution = solve<M>(x0, params, guess, a.options);
  write_solution<M>(a, solution);
  if (!solution.converged) std::cerr << "Ipopt did not converge: " << solution.status_name << "\n";
  return solution.converged ? 0 : 1;
}

}  // namespace detail

template <OcpModel M>
int solve_main(int argc, char** argv) {
  CLI::App cli{fmt::format("Solve the model's OCP (nx = {}, nu = {}, np = {}, N = {}) with Ipopt", M::nx,
                           M::nu, M::np, M::N)};
  detail::MainArguments arguments;
  detail::add_main_options(cli, arguments);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    cli.exit(e);
    return 2;
  }
  arguments.options.hessian = detail::hessian_named(arguments.hessian);
  try {
    return detail::run_main<M>(arguments);
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace ocpgen::reference
