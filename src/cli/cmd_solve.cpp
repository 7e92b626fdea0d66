// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx solve FILE: one instance, one JSON result (docs/cli.md "solve").
#include "cli/cli.hpp"

#include <ponyx/error.hpp>

#include <ponyx/io.hpp>
#include <ponyx/lab/float_solvers.hpp>
#include <ponyx/lab/json.hpp>
#include <ponyx/svg.hpp>

#include <iostream>
#include <memory>

#include <unistd.h>

namespace ponyx::cli {

Command add_solve(CLI::App& app) {
  struct Flags {
    Solver_flags solver;
    std::string file, svg_out, algebraic = "all";
    bool stats = false, progress = false;
    unsigned threads = 0;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("solve", "Solve one JSON instance; print the JSON result");
  sub->add_option("FILE", f->file, "Instance file (JSON), or - for standard input")->required();
  sub->add_option("--svg", f->svg_out, "Also draw the solution into OUT.svg");
  add_solver_options(*sub, f->solver);
  sub->add_option("--algebraic", f->algebraic, "Defining polynomials for: all values, the parameter only, or none")
      ->check(CLI::IsMember({"all", "parameter", "none"}))
      ->capture_default_str();
  sub->add_flag("--stats", f->stats,
                "Add each method's counters to the result (two-robot: exact_fallbacks, "
                "filter_evaluations); batch: a summary line on stderr");
  sub->add_option("--threads", f->threads,
                  "Method exact: threads solving a node's children (0: all cores); the same result for the same "
                  "--max-nodes (a --timeout stop gets further with more)")
      ->check(ranged(0u, 1024u))
      ->capture_default_str();
  sub->add_flag("--progress", f->progress,
                "Method exact: the interval [lower, upper] on standard error as the search narrows it");
  return {sub, [f] {
            apply_limits(f->solver.limits, f->solver.anytime ? answer_grace(f->solver.limits) : 0);
            const Method m = method_of(f->solver, true);
            if (f->svg_out == "-")
              throw Input_error("--svg: '-' would mix the picture into the JSON on standard output (use plot -o -)");
            check_bits(f->solver.bits);
            const Instance instance = parse_instance(read_input(f->file));
            if (is_float_method(f->solver)) {
              std::cout << to_json(solve_float(f->solver.method, instance), f->solver.method) << '\n';
              return;
            }
            Solve_options options = solve_options_of(f->solver);
            options.algebraic = algebraic_level(f->algebraic);
            options.statistics = f->stats;
            options.exact.threads = f->threads;
            if (f->progress)
              options.exact.progress = [](const Rational& lower, const Rational& upper, std::size_t nodes) {
                // for watching only: a lost standard error does not fail the run
                const std::string line = "ponyx: exact: " + std::to_string(nodes) + " nodes, T in [" +
                                         to_directed_decimal(lower, 12, true) + ", " +
                                         to_directed_decimal(upper, 12, false) + "]\n";
                ssize_t ignored = ::write(2, line.data(), line.size());
                (void)ignored;
              };
            const Result r = solve(instance, m, options);
            if (!f->svg_out.empty()) write_svg(f->svg_out, render_svg(instance, r), "--svg");
            std::cout << to_json(r) << '\n';
          }};
}

}  // namespace ponyx::cli
