// Competitive ratios (paper Section 4; MATH.md §5) and a search for the
// worst instances of the online algorithm.
#ifndef PONYX_RATIO_HPP
#define PONYX_RATIO_HPP

#include <ponyx/instance.hpp>
#include <ponyx/result.hpp>
#include <ponyx/two_robot.hpp>

#include <cstdint>

namespace ponyx {

struct Ratio_result {
  Certified_number ratio;  ///< T_online / T_opt, a proved enclosure
  Result online, optimum;
};

/// T_on / T_opt with T_opt from the certified solver (one or two robots for
/// now; three or more need the exact n-robot method). Throws Input_error when
/// S = D (the ratio 0/0 is undefined). The ratio is enclosed by
/// [on.lower / opt.upper, on.upper / opt.lower], exact rational arithmetic.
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
/// T_on / T_opt over instances normalised to S = (0, 0), D = (1, 0), slow
/// speed 1 (5 parameters for two robots: the robots in polar coordinates
/// around S and log v). Each objective value is the
/// certified solver's. Two robots only for now.
Worst_case_result worst_case_search(const Worst_case_options& options);

}  // namespace ponyx

#endif
