// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx plot FILE -o OUT.svg: solve and draw (docs/cli.md "plot").
#include "cli/cli.hpp"

#include <ponyx/io.hpp>
#include <ponyx/svg.hpp>

#include <iostream>
#include <memory>

namespace ponyx::cli {

Command add_plot(CLI::App& app) {
  struct Flags {
    Solver_flags solver;
    std::string file, out, title;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("plot", "Solve a JSON instance and draw it: ponyx plot FILE -o OUT.svg");
  sub->add_option("FILE", f->file, "Instance file (JSON), or - for standard input")->required();
  sub->add_option("-o,--output", f->out, "SVG file to write, or - for standard output")->required();
  sub->add_option("--title", f->title, "Heading of the picture");
  add_solver_options(*sub, f->solver);
  return {sub, [f] {
            apply_limits(f->solver.limits);
            const Method m = method_of(f->solver, false);
            check_bits(f->solver.bits);
            const Instance instance = parse_instance(read_input(f->file));
            Solve_options options = solve_options_of(f->solver);
            options.algebraic = Algebraic_output::none;
            const Result r = solve(instance, m, options);
            write_svg(f->out, render_svg(instance, r, {f->title}), "--output");
            std::cerr << "ponyx: wrote " << (f->out == "-" ? std::string("standard output") : f->out) << " ("
                      << r.method << ", T = " << r.delivery_time.value << ")\n";
          }};
}

}  // namespace ponyx::cli
