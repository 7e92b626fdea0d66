// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx generate: instances of a validation family as JSON Lines
// (docs/cli.md "generate").
#include "cli/cli.hpp"

#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/lab/validate.hpp>

#include <iostream>
#include <memory>

namespace ponyx::cli {

Command add_generate(CLI::App& app) {
  struct Flags {
    std::string family = "uniform";
    std::size_t random_count = 0;
    std::uint64_t seed = 1;
    Limits limits;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand(
      "generate", "Print generated two-robot instances of a validation family as JSON Lines");
  sub->add_option("--family", f->family, "Family (see validate --help)")->capture_default_str();
  sub->add_option("--random", f->random_count, "Number of instances")->required();
  sub->add_option("--seed", f->seed, "Seed")->capture_default_str();
  add_limit_options(*sub, f->limits);
  return {sub, [f] {
            apply_limits(f->limits);
            if (f->random_count > 10000000) throw Input_error("--random: at most 10^7");
            for (const Instance& in : make_family(f->family, f->random_count, f->seed))
              if (!(std::cout << to_json(in, -1) << '\n')) return;  // main reports the failure
          }};
}

}  // namespace ponyx::cli
