// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx compare: online and grid against the exact optimum on random
// instances, as a Markdown report (docs/cli.md "compare").
#include "cli/cli.hpp"

#include <ponyx/error.hpp>
#include <ponyx/lab/compare.hpp>

#include <iostream>
#include <memory>

namespace ponyx::cli {

Command add_compare(CLI::App& app) {
  struct Flags {
    Compare_options compare;
    std::string out, epsilon = "1";  // out: none, the report goes to standard output
    Limits limits;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand(
      "compare", "Online and grid against the exact n-robot optimum on random instances; write a Markdown report");
  sub->add_option("--robots", f->compare.robots, "Values of n")->capture_default_str();
  sub->add_option("--random", f->compare.instances, "Instances per n")->capture_default_str();
  sub->add_option("--seed", f->compare.seed, "Seed")->capture_default_str();
  sub->add_option("--epsilon", f->epsilon, "eps' of the grid runs")->capture_default_str();
  sub->add_option("--output", f->out, "Write the report to this file (default: standard output)");
  add_limit_options(*sub, f->limits);
  return {sub, [f] {
            apply_limits(f->limits);
            std::string why;
            if (!parse_rational(f->epsilon, f->compare.epsilon_prime, why))
              throw Input_error("--epsilon: expected a number, got '" + f->epsilon + "'");
            const std::string md = compare_markdown(compare_methods(f->compare), f->compare);
            if (f->out.empty()) {
              std::cout << md;
            } else {
              write_file(f->out, md, "--output");
              std::cerr << "ponyx: wrote " << f->out << "\n";
            }
          }};
}

}  // namespace ponyx::cli
