// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx paper-claims: the paper's numeric claims recomputed, as a Markdown
// report (docs/cli.md "paper-claims").
#include "cli/cli.hpp"

#include <ponyx/lab/paper_claims.hpp>

#include <iostream>
#include <memory>

namespace ponyx::cli {

Command add_paper_claims(CLI::App& app) {
  struct Flags {
    Paper_claims_options claims;
    std::string out;  // none: the report goes to standard output;
    Limits limits;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("paper-claims", "Recompute the paper's numeric claims; write a Markdown report");
  sub->add_option("--random", f->claims.random_two_robot, "Random two-robot instances for Theorem 4.1")
      ->capture_default_str();
  sub->add_option("--random-n", f->claims.random_n_robot, "Random instances per n for Theorem 4.3")
      ->capture_default_str();
  sub->add_option("--seed", f->claims.seed, "Seed")->capture_default_str();
  sub->add_option("--worst-cases", f->claims.worst_cases_dir,
                  "Directory of worst-case-n<N>.json for \"Theorem 4.4 revisited\" (e.g. data/paper/online)");
  sub->add_option("--output", f->out, "Write the report to this file (default: standard output)");
  add_limit_options(*sub, f->limits);
  return {sub, [f] {
            apply_limits(f->limits);
            const std::string md = paper_claims_markdown(check_paper_claims(f->claims), f->claims) +
                                   theorem44_markdown(theorem44_revisited(f->claims), f->claims);
            if (f->out.empty()) {
              std::cout << md;
            } else {
              write_file(f->out, md, "--output");
              std::cerr << "ponyx: wrote " << f->out << "\n";
            }
          }};
}

}  // namespace ponyx::cli
