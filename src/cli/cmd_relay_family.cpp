// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx relay-family: the relay family's instance for n robots, a bad case
// of the online algorithm (docs/cli.md "relay-family", docs/math.md §5.1).
#include "cli/cli.hpp"

#include <ponyx/io.hpp>
#include <ponyx/lab/relay_family.hpp>

#include <iostream>
#include <memory>

namespace ponyx::cli {

Command add_relay_family(CLI::App& app) {
  struct Flags {
    std::size_t robots = 3;
    int digits = 12;
    Limits limits;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand(
      "relay-family", "Print the relay family's instance for n robots (T_online = 1; its relay's exact time on stderr)");
  sub->add_option("--robots", f->robots, "Number of robots (1..256)")->capture_default_str();
  sub->add_option("--digits", f->digits, "Significant digits of the speeds (4..17)")->capture_default_str();
  add_limit_options(*sub, f->limits);
  return {sub, [f] {
            apply_limits(f->limits);
            const Relay_family_result r = optimise_relay_family(f->robots, f->digits);
            std::cout << to_json(r.instance) << '\n';
            const std::size_t n = r.instance.robots.size();
            std::cerr << "ponyx: relay family, " << n << (n == 1 ? " robot" : " robots")
                      << ": T_online = 1, relay time " << to_exact_string(r.schedule.time) << " ("
                      << to_directed_decimal(r.schedule.time, 13, false) << "), so T_online / T_opt >= "
                      << to_directed_decimal(r.ratio_lower, 13, true) << "\n";
          }};
}

}  // namespace ponyx::cli
