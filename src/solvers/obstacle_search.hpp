// SPDX-License-Identifier: LGPL-3.0-or-later
// The branch and bound over handover points among obstacles
// (docs/math.md §4.5, "Closing the interval").
#ifndef PONYX_SOLVERS_OBSTACLE_SEARCH_HPP
#define PONYX_SOLVERS_OBSTACLE_SEARCH_HPP

#include <ponyx/instance.hpp>
#include <ponyx/number.hpp>

#include "solvers/geodesic.hpp"

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace ponyx::internal {

/// Chains (ordered sequences of distinct robots) the search covers at most;
/// larger fleets are not searched.
constexpr std::size_t max_searched_chains = 400;
/// Boxes the search bounds at most by default (an Exact_options::max_nodes
/// other than its default replaces it).
constexpr std::size_t max_obstacle_search_nodes = 200000;

struct Obstacle_search_options {
  double gap = 1e-9;            ///< stop when (upper - lower) <= gap upper
  std::size_t max_nodes = 200000;
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  std::function<void()> check_cancel;  ///< throws to cancel; may be empty
};

struct Obstacle_search_result {
  Rational lower;               ///< a proved lower bound of the optimum among the obstacles
  std::size_t nodes = 0;        ///< boxes bounded
  std::size_t chains = 0;       ///< chains searched
  std::size_t proposals = 0;    ///< schedules handed to `propose`
  bool complete = false;        ///< every box closed (lower within gap/2 of the final upper end)
};

/// Proposes the schedule of `chain` through `points` along geodesics: returns
/// its time's upper end when it is feasible (the caller keeps the best).
/// `screen`: the points come from a relaxation that may differ from the real
/// geodesics, so a cheap estimate may decide first whether to time them.
using Schedule_proposer = std::function<std::optional<Rational>(
    const std::vector<std::size_t>& chain, const std::vector<Point_2>& points, bool screen)>;

/// Lower bound of the optimum over every chain of distinct robots (at most
/// max_searched_chains of them), by a best-first branch and bound over boxes
/// of handover points: `world(i)` is robot i's geodesic map, `upper` the time
/// of the best schedule known, improved by the search's proposals.
Obstacle_search_result search_obstacles(const Instance& in,
                                        const std::function<const Geodesic_map&(std::size_t)>& world,
                                        Rational upper, const Schedule_proposer& propose,
                                        const Obstacle_search_options& options);

}  // namespace ponyx::internal
#endif
