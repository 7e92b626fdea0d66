// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx worst-case: search instances for a large T_online / T_opt
// (docs/cli.md "worst-case").
#include "cli/cli.hpp"

#include <ponyx/lab/json.hpp>
#include <ponyx/lab/ratio.hpp>

#include <iostream>
#include <map>
#include <memory>

namespace ponyx::cli {

Command add_worst_case(CLI::App& app) {
  struct Flags {
    Worst_case_options search;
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
  sub->add_option("--algorithm", f->search.algorithm,
                  "multistart (random samples + BOBYQA), crs2, isres or mlsl (NLopt's global methods)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, Search_algorithm>{{"multistart", Search_algorithm::multistart},
                                                  {"crs2", Search_algorithm::crs2},
                                                  {"isres", Search_algorithm::isres},
                                                  {"mlsl", Search_algorithm::mlsl}},
          CLI::ignore_case))
      ->default_str("multistart");
  sub->add_option("--start", f->search.start,
                  "random, or relay-family (trial 0 at the relay family's instance, later trials near it)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, Search_start>{{"random", Search_start::random},
                                              {"relay-family", Search_start::relay_family}},
          CLI::ignore_case))
      ->default_str("random");
  add_limit_options(*sub, f->limits);
  return {sub, [f] {
            apply_limits(f->limits);
            std::cout << to_json(worst_case_search(f->search)) << '\n';
          }};
}

}  // namespace ponyx::cli
