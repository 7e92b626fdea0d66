// SPDX-License-Identifier: LGPL-3.0-or-later
// The online algorithm (paper Algorithm 4; docs/math.md §5): every robot walks to
// S, then to D, ignoring the others; T_on = min_i (|p_i S| + |SD|) / v_i.
#ifndef PONYX_ONLINE_HPP
#define PONYX_ONLINE_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>
#include <ponyx/result.hpp>
#include <ponyx/options.hpp>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// Algorithm 4's delivery time, exact: the minimum is chosen by exact
/// comparisons of sums of square roots, the value enclosed (and described
/// by its polynomial when options.algebraic is `all`). `chain` is the robot
/// that arrives first; ties go to the first listed.
Result solve_online(const Instance& instance, const Solve_options& options = {});

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
