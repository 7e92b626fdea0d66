// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx validate: a floating-point baseline against the certified engine,
// written as a report (docs/cli.md "validate").
#include "cli/cli.hpp"

#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/lab/validate.hpp>

#include <nlohmann/json.hpp>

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

/// Answers computed elsewhere, one JSON object a line in the instances'
/// order: "delivery_time" a number or an object with "value" (ponyx's own
/// result lines qualify), optionally "case"; a line with "error", or
/// without delivery_time, is a failure of that instance.
std::vector<Float_result> read_answers(const std::string& path) {
  std::vector<Float_result> answers;
  std::istringstream lines(read_input(path));
  std::size_t n = 0;
  for (std::string line; std::getline(lines, line);) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto bad = [&](const std::string& why) { return Input_error(path + ":" + std::to_string(n) + ": " + why); };
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {
      throw bad("not a JSON object");
    }
    if (!j.is_object()) throw bad("not a JSON object");
    Float_result& a = answers.emplace_back();
    if (j.contains("case") && j["case"].is_string()) a.case_label = j["case"].get<std::string>();
    const nlohmann::json* t = j.contains("delivery_time") ? &j["delivery_time"] : nullptr;
    if (t && t->is_object() && t->contains("value")) t = &(*t)["value"];
    if (j.contains("error")) {
      a.failure = j["error"].is_string() ? j["error"].get<std::string>() : "error";
    } else if (!t || !t->is_number()) {
      a.failure = "no delivery_time number";
    } else {
      a.ok = true;
      a.T = t->get<double>();
    }
  }
  return answers;
}
}  // namespace

Command add_validate(CLI::App& app) {
  struct Flags {
    std::string solver, instances_file, results_file, family = "uniform", output = "validation-report",
        fail_on = "none";
    double wrong_above = 1e-9;
    std::size_t random_count = 0;
    std::uint64_t seed = 1;
    Limits limits;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("validate", "Compare a float-... solver with the certified engine; write a report");
  auto* solver = sub->add_option("--solver", f->solver, "float-closed-form | float-sampling | float-nlopt | float-newton");
  auto* files = sub->add_option("--instances", f->instances_file, "JSON Lines file of instances");
  auto* results = sub->add_option("--results", f->results_file,
                                  "Answers of your own solver, one JSON line per instance of --instances "
                                  "(\"delivery_time\": a number)");
  results->needs(files)->excludes(solver);
  sub->add_option("--wrong-above", f->wrong_above, "An answer is wrong beyond this relative error")
      ->check(ranged(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--fail-on", f->fail_on, "Exit 3 if an answer is wrong, or fails too: none | wrong | failure")
      ->check(CLI::IsMember({"none", "wrong", "failure"}))
      ->capture_default_str();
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
            if (f->solver.empty() == f->results_file.empty())
              throw Input_error("validate: give --solver NAME or --results FILE");
            const Validation_report rep =
                f->results_file.empty()
                    ? validate(instances, f->solver, source, f->wrong_above)
                    : validate_answers(instances, read_answers(f->results_file), f->results_file, source,
                                       f->wrong_above);
            write_report(rep, f->output);
            const auto& s = rep.summary;
            std::cout << "validate: " << s.instances << " instances, " << s.not_applicable << " not applicable, "
                      << s.failures << " failures, " << s.wrong << " wrong (relative error > " << s.wrong_above
                      << "), " << s.case_mismatches << " wrong cases, max relative error " << s.max_rel_error
                      << "; report in " << f->output << ".{json,md,svg}\n";
            if ((f->fail_on != "none" && s.wrong > 0) || (f->fail_on == "failure" && s.failures > 0))
              throw Validation_failed("validate: " + std::to_string(s.wrong) + " wrong answers, " +
                                      std::to_string(s.failures) + " failures (--fail-on " + f->fail_on + ")");
          }};
}

}  // namespace ponyx::cli
