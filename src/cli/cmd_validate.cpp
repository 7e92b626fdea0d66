// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx validate: a floating-point baseline against the certified engine,
// written as a report (docs/cli.md "validate").
#include "cli/cli.hpp"

#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/lab/validate.hpp>

#include <iostream>
#include <memory>
#include <sstream>

namespace ponyx::cli {

namespace {
/// One instance a line (blank lines skipped); a bad line names FILE:LINE.
std::vector<Instance> read_instances(const std::string& path) {
  std::vector<Instance> instances;
  std::istringstream lines(read_input(path));
  std::size_t n = 0;
  for (std::string line; std::getline(lines, line);) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      instances.push_back(parse_instance(line));
    } catch (const Input_error& e) {
      throw Input_error(path + ":" + std::to_string(n) + ": " + e.what());
    }
  }
  return instances;
}
}  // namespace

Command add_validate(CLI::App& app) {
  struct Flags {
    std::string solver, instances_file, family = "uniform", output = "validation-report";
    std::size_t random_count = 0;
    std::uint64_t seed = 1;
    Limits limits;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("validate", "Compare a float-... solver with the certified engine; write a report");
  sub->add_option("--solver", f->solver, "float-closed-form | float-sampling | float-nlopt | float-newton")->required();
  auto* files = sub->add_option("--instances", f->instances_file, "JSON Lines file of instances");
  auto* randoms = sub->add_option("--random", f->random_count, "Number of generated instances");
  files->excludes(randoms);
  sub->add_option("--seed", f->seed, "Seed of the generated instances")->capture_default_str();
  sub->add_option("--family", f->family,
                  "uniform | fast-solo-boundary | slow-solo-boundary | tangency | v-near-1 | "
                  "v-large | large-offset | tiny-scale | near-coincident | near-line")
      ->capture_default_str();
  sub->add_option("--output", f->output, "Report prefix: PREFIX.json, PREFIX.md, PREFIX.svg")->capture_default_str();
  add_limit_options(*sub, f->limits);
  return {sub, [f] {
            apply_limits(f->limits);
            std::vector<Instance> instances;
            std::string source;
            if (!f->instances_file.empty()) {
              instances = read_instances(f->instances_file);
              source = f->instances_file;
            } else {
              if (f->random_count == 0 || f->random_count > 10000000)
                throw Input_error("validate: give --instances FILE or --random N (1..10^7)");
              instances = make_family(f->family, f->random_count, f->seed);
              source = "family " + f->family + ", seed " + std::to_string(f->seed);
            }
            const Validation_report rep = validate(instances, f->solver, source);
            write_report(rep, f->output);
            const auto& s = rep.summary;
            std::cout << "validate: " << s.instances << " instances, " << s.failures << " failures, "
                      << s.case_mismatches << " wrong cases, max relative error " << s.max_rel_error
                      << "; report in " << f->output << ".{json,md,svg}\n";
          }};
}

}  // namespace ponyx::cli
