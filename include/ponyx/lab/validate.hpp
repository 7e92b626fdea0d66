// SPDX-License-Identifier: LGPL-3.0-or-later
// Validation runs: the certified engine as the oracle for
// floating-point solvers, on random or adversarial instance families.
#ifndef PONYX_VALIDATE_HPP
#define PONYX_VALIDATE_HPP

#include <ponyx/export.hpp>

#include <ponyx/lab/float_solvers.hpp>
#include <ponyx/instance.hpp>
#include <ponyx/result.hpp>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// Names of the instance families (uniform and the adversarial ones).
std::vector<std::string> validation_families();

/// n two-robot instances of a family, deterministic in the seed.
std::vector<Instance> make_family(const std::string& family, std::size_t n, std::uint64_t seed);

/// A random instance with `robots` robots (ids r0, r1, ...): S, D and the
/// robots' coordinates uniform in [lo, hi] / den, speeds in
/// [speed_lo, speed_hi] / den, all exact; drawn in the order S, D, then
/// each robot's x, y, speed.
Instance random_instance(std::mt19937_64& g, std::size_t robots, long lo, long hi, long speed_lo,
                         long speed_hi, long den = 100);

struct Validation_record {
  std::size_t index = 0;
  Instance instance;
  std::string exact_case;
  Certified_number exact_T;
  Float_result approx;
  double abs_error = 0, rel_error = 0;
  bool case_mismatch = false;   ///< the float solver's case differs from the exact one
  bool side_mismatch = false;   ///< handover on the other side of line SK
  bool outside_enclosure = false;  ///< the double lies outside the proved enclosure
  bool wrong = false;              ///< rel_error above the report's wrong_above
};

/// Counts over the instances: not applicable (the method does not cover
/// them: not counted as failures), failures (applicable, no answer), wrong
/// (an answer with relative error > wrong_above), and outside_enclosure (an
/// answer outside the proved enclosure at all: every double but the nearest
/// few is, so this flags rounding as much as error).
struct Validation_summary {
  std::size_t instances = 0, not_applicable = 0, failures = 0, wrong = 0, case_mismatches = 0,
              side_mismatches = 0, outside_enclosure = 0, above_1e12 = 0, above_1e9 = 0, above_1e6 = 0;
  double wrong_above = 1e-9;
  double max_rel_error = 0, median_rel_error = 0;
};

struct Validation_report {
  std::string solver, source;  ///< float solver name; family or file the instances came from
  std::vector<Validation_record> records;
  Validation_summary summary;
};

/// Runs the certified two-robot solver and the float solver on every
/// instance; answers with relative error above wrong_above are wrong.
Validation_report validate(const std::vector<Instance>& instances, const std::string& solver,
                           const std::string& source, double wrong_above = 1e-9);

/// The same for answers computed elsewhere: answers[i] is instance i's
/// (Float_result::ok false for a missing one), named `solver` in the report.
Validation_report validate_answers(const std::vector<Instance>& instances,
                                   const std::vector<Float_result>& answers, const std::string& solver,
                                   const std::string& source, double wrong_above = 1e-9);

/// Writes PREFIX.json (every record), PREFIX.md (summary and worst cases) and
/// PREFIX.svg (histogram of log10 relative errors).
void write_report(const Validation_report& report, const std::string& prefix);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
