// SPDX-License-Identifier: LGPL-3.0-or-later
// Competitive ratios (paper Section 4; docs/math.md §5) and a search for the
// worst instances of the online algorithm.
#ifndef PONYX_RATIO_HPP
#define PONYX_RATIO_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>
#include <ponyx/result.hpp>
#include <ponyx/options.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

struct Ratio_result {
  Certified_number ratio;  ///< T_online / T_opt, a proved enclosure
  Result online, optimum;
};

/// T_on / T_opt with T_opt from the certified solver (`auto`: two-robot for
/// n = 2, the exact n-robot bounds for n >= 3). Throws Input_error when
/// S = D (the ratio 0/0 is undefined). The ratio is enclosed by
/// [on.lower / opt.upper, on.upper / opt.lower], exact rational arithmetic.
/// options.bits: 1 to 9998 (the two solves use bits + 2), else Input_error.
Ratio_result competitive_ratio(const Instance& instance, const Solve_options& options = {});

/// How worst_case_search explores (NLopt's algorithms; docs/math.md §5.2).
enum class Search_algorithm {
  multistart,  ///< best of 64 random samples, then local BOBYQA, per trial
  crs2,        ///< controlled random search with local mutation (GN_CRS2_LM)
  isres,       ///< improved stochastic ranking evolution strategy (GN_ISRES)
  mlsl         ///< multi-level single-linkage (G_MLSL_LDS) with local BOBYQA
};

/// Where each trial starts.
enum class Search_start {
  random,       ///< a random point (multistart: the best of 64)
  relay_family  ///< trial 0 at the relay family's instance (relay_family.hpp),
                ///< trial t > 0 at that point randomly perturbed; the family's
                ///< exact instance is reported when no instance found beats it
};

struct Worst_case_options {
  std::size_t robots = 2;
  std::size_t trials = 20;          ///< restarts (each a run of the algorithm)
  std::uint64_t seed = 1;
  std::size_t evaluations = 300;    ///< objective evaluations per trial (multistart: plus 64 samples)
  Search_algorithm algorithm = Search_algorithm::multistart;
  Search_start start = Search_start::random;
};

struct Worst_case_result {
  Instance instance;         ///< the worst instance found (exact rationals)
  Ratio_result ratio;        ///< its certified ratio (64 bits)
  std::size_t evaluations = 0;
  Worst_case_options options;  ///< what was asked
  /// (evaluations so far, best objective value) at each improvement: the
  /// objective is the midpoint of a certified ratio at 24 bits (gap 1e-7);
  /// the last one reported is recertified at 64 bits in `ratio`.
  std::vector<std::pair<std::size_t, double>> convergence;
};

/// Maximises T_on / T_opt over instances normalised to S = (0, 0),
/// D = (1, 0), robot 0 of speed 1 and the others at least as fast
/// (2 + 3(n - 1) parameters: the robots in polar coordinates around S and
/// log v_i in [0, 3]). Each objective value is the certified solver's
/// (two-robot for n = 2, exact for n = 3..8). Deterministic for a seed
/// (the NLopt algorithms draw from NLopt's generator, seeded per trial under
/// a lock, so concurrent searches stay reproducible).
Worst_case_result worst_case_search(const Worst_case_options& options);

/// "multistart", "crs2", "isres", "mlsl"; "random", "relay-family".
const char* to_string(Search_algorithm algorithm);
const char* to_string(Search_start start);
/// The inverses, in any case; Input_error naming --algorithm / --start and
/// the choices otherwise.
Search_algorithm search_algorithm_named(const std::string& name);
Search_start search_start_named(const std::string& name);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
