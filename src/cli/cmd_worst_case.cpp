// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx worst-case: search instances for a large T_online / T_opt
// (docs/cli.md "worst-case").
#include "cli/cli.hpp"

#include <ponyx/lab/json.hpp>
#include <ponyx/lab/ratio.hpp>

#include <iostream>
#include <memory>

namespace ponyx::cli {

Command add_worst_case(CLI::App& app) {
  struct Flags {
    Worst_case_options search;
    std::string algorithm = "multistart", start = "random";
    Limits limits;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand(
      "worst-case", "Search instances for the largest ratio T_online / T_opt (NLopt: multistart BOBYQA, CRS2, ISRES or MLSL)");
  sub->add_option("--robots", f->search.robots, "Number of robots (2..8)")->capture_default_str();
  sub->add_option("--trials", f->search.trials, "Random restarts")->capture_default_str();
  sub->add_option("--seed", f->search.seed, "Random seed")->capture_default_str();
  sub->add_option("--evaluations", f->search.evaluations, "Objective evaluations per restart")
      ->capture_default_str();
  sub->add_option("--algorithm", f->algorithm,
                  "multistart (random samples + BOBYQA), crs2, isres or mlsl (NLopt's global methods)")
      ->capture_default_str();
  sub->add_option("--start", f->start,
                  "random, or relay-family (run 0 at the relay family's instance, later runs near it)")
      ->capture_default_str();
  add_limit_options(*sub, f->limits);
  return {sub, [f] {
            apply_limits(f->limits);
            f->search.algorithm = search_algorithm_named(f->algorithm);
            f->search.start = search_start_named(f->start);
            std::cout << to_json(worst_case_search(f->search)) << '\n';
          }};
}

}  // namespace ponyx::cli
