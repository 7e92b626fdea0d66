// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx ratio FILE: the certified competitive ratio T_online / T_opt
// (docs/cli.md "ratio").
#include "cli/cli.hpp"

#include <ponyx/io.hpp>
#include <ponyx/lab/json.hpp>
#include <ponyx/lab/ratio.hpp>

#include <iostream>
#include <memory>

namespace ponyx::cli {

Command add_ratio(CLI::App& app) {
  struct Flags {
    std::string file;
    int bits = 64;
    Limits limits;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("ratio", "Certified competitive ratio T_online / T_opt");
  sub->add_option("FILE", f->file, "Instance file (JSON), or - for standard input")->required();
  sub->add_option("--bits", f->bits, "Relative width of the enclosures <= 2^-BITS")->capture_default_str();
  add_limit_options(*sub, f->limits);
  return {sub, [f] {
            apply_limits(f->limits);
            check_bits(f->bits);
            Solve_options options;
            options.bits = f->bits;
            options.algebraic = Algebraic_output::none;
            std::cout << to_json(competitive_ratio(parse_instance(read_input(f->file)), options)) << '\n';
          }};
}

}  // namespace ponyx::cli
