// SPDX-License-Identifier: LGPL-3.0-or-later
// The paper's √2-approximation (Section 3, Algorithm 3; docs/math.md §4.2) on an
// implicit exact grid: the ε-grid aligned with S and D (D - S along the
// x-axis of the grid), never materialised; fast delivery with handovers at
// grid vertices by a goal-directed search; a real schedule in the plane
// whose delivery time is evaluated exactly.
#ifndef PONYX_GRID_HPP
#define PONYX_GRID_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>
#include <ponyx/result.hpp>
#include <ponyx/options.hpp>

#include <cstddef>

PONYX_BEGIN_EXPORTS
namespace ponyx {

struct Grid_stats {
  Integer N;                       ///< |SD| / ε
  std::size_t nodes_labelled = 0;  ///< grid vertices the search touched
  std::size_t labels_settled = 0;  ///< (vertex, carrier) labels settled
  std::size_t handover_checks = 0; ///< faster robots tried at settled labels
  std::size_t robots_left_out = 0; ///< robots that cannot beat the best lone delivery (not searched)
  std::size_t work = 0;            ///< operations on times, weighted by their words (the budget's measure)
  Integer box_nodes;               ///< vertices of the bounding box (the grid the paper builds)
  bool big_integers = false;       ///< times needed GMP integers (beyond the 128-bit path)
  std::size_t walk_vertices = 0;   ///< among obstacles: vertices settled by the robots' walks
};

/// Algorithm 3: phase 1 moves each robot to the nearest vertex of its cell
/// (axis-parallel in the grid frame, then it waits for a whole time tick);
/// phase 2 is the fastest delivery on the grid graph with handovers at
/// vertices to strictly faster robots (relay-chain lemma, docs/math.md §1).
/// The Result: method "grid", certified false (not optimal), delivery_time
/// the exact achieved time of the returned schedule (enclosed; its closed
/// form is in notes), chain, handovers at exact grid points, trajectories.
/// Obstacles: each robot uses only the grid edges that avoid what it cannot
/// pass and walks shortest paths on them; the result is a feasible
/// schedule with no bound claimed (docs/math.md §4.2, "Obstacles").
/// Throws Budget_error (--max-nodes exceeded) or Input_error (bad options;
/// among obstacles also a robot that reaches no corner of its cell, or no
/// grid delivery at all).
Result solve_grid(const Instance& instance, const Solve_options& options = {},
                  Grid_stats* stats = nullptr);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
