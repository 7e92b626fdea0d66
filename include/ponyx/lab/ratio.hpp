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

struct Worst_case_options {
  std::size_t robots = 2;
  std::size_t trials = 20;          ///< random restarts
  std::uint64_t seed = 1;
  std::size_t evaluations = 300;    ///< objective evaluations per local search
};

struct Worst_case_result {
  Instance instance;         ///< the worst instance found (exact rationals)
  Ratio_result ratio;        ///< its certified ratio (64 bits)
  std::size_t evaluations = 0;
};

/// Random restarts plus local derivative-free optimisation (NLopt BOBYQA) of
/// T_on / T_opt over instances normalised to S = (0, 0), D = (1, 0), robot 0
/// of speed 1 (2 + 3(n - 1) parameters: the robots in polar coordinates
/// around S and log v_i). Each objective value is the certified solver's
/// (two-robot for n = 2, exact for n = 3..8).
Worst_case_result worst_case_search(const Worst_case_options& options);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
