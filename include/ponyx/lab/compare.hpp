// SPDX-License-Identifier: LGPL-3.0-or-later
// A comparison run: the online algorithm and the grid
// approximation against the certified exact n-robot optimum on random
// instances.
#ifndef PONYX_COMPARE_HPP
#define PONYX_COMPARE_HPP

#include <ponyx/export.hpp>

#include <ponyx/number.hpp>

#include <cstdint>
#include <string>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

struct Compare_options {
  std::vector<std::size_t> robots{3, 4, 5, 6};  ///< values of n
  std::size_t instances = 50;                   ///< per n
  std::uint64_t seed = 1;
  Rational epsilon_prime = 1;                   ///< of the grid runs
};

/// Per n: ratios T_method / T_opt (T_opt: the exact solver's upper bound, a
/// real schedule within a relative gap of 1e-9 of the optimum).
struct Compare_row {
  std::size_t robots = 0, instances = 0;
  double online_mean = 0, online_max = 0;
  double grid4_mean = 0, grid4_max = 0;
  double grid8_mean = 0, grid8_max = 0;
  double worst_gap = 0;            ///< of the exact intervals
  std::size_t grid4_bound_violations = 0, grid8_bound_violations = 0;  ///< T > stretch T_opt + eps'
};

std::vector<Compare_row> compare_methods(const Compare_options& options);
std::string compare_markdown(const std::vector<Compare_row>& rows, const Compare_options& options);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
