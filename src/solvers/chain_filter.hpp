// SPDX-License-Identifier: LGPL-3.0-or-later
// The filter of the exact n-robot method (docs/math.md §4.1, "The filter"):
// the fixed-chain program solved in double precision on its banded
// structure (O(k) work per Newton step for a chain of k robots), then the
// dual bound and the schedule's time certified in double intervals. The
// barrier proves nothing itself: its tolerances decide only how tight the
// proved bounds are and how fast.
#ifndef PONYX_INTERNAL_CHAIN_BARRIER_HPP
#define PONYX_INTERNAL_CHAIN_BARRIER_HPP

#include <ponyx/export.hpp>
#include <ponyx/n_robot.hpp>

#include <optional>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// A chain in a frame where S is the origin and lengths and speeds are O(1):
/// robot j (0-based, speeds w[j] strictly increasing) starts at (qx[j],
/// qy[j]) and carries leg j + 1 at speed e[j] (e[j] = w[j], except that a
/// prefix bound's last leg may be faster); D = (Dx, Dy).
struct Chain_frame {
  std::vector<double> qx, qy, w, e;
  double Dx = 0, Dy = 0;
  std::size_t k() const { return w.size(); }
};

/// The barrier's last central point: handover points M_1..M_{k-1}, the dual
/// weights lambda_0..lambda_{k-1} of the pieces f_i (docs/math.md §4.1; they
/// sum to ~1), the chain legs' duals y_1..y_k, and the epigraph value T (the
/// float optimum, within about central_gap of it). `newton_steps` counts the
/// Newton systems solved; `ok` is false when the method broke down (a
/// non-finite value, a system not positive definite): the caller then uses
/// another solver.
struct Chain_central_point {
  std::vector<double> mx, my, lambda, yx, yy;
  double value = 0;
  int newton_steps = 0;
  bool ok = false;
};

/// The path-following barrier method on (0-based robots: robot j reaches
/// M_j, robot j - 1 carries leg j)
///   min T  s.t.  h_j >= h_{j-1} + dc_j/e_{j-1},  h_j >= dp_j/w_j  (j = 1..k-1),
///                dc_j >= |M_j - M_{j-1}|,  dp_j >= |M_j - q_j|,
///                T = h_{k-1} + dc_k/e_{k-1},  h_0 = |q_0|/w_0,
/// whose variables ordered by stage make every Newton system banded (half
/// bandwidth 6), factored in O(k). Stops when the central point is within
/// relative gap `central_gap` of optimal (nu/s <= central_gap · T). Needs
/// k >= 2.
Chain_central_point chain_central_point(const Chain_frame& c, double central_gap);

/// The chain's float optimum as the filter takes it: where every robot
/// carries (k <= 12), the barrier to a rough central point (gap 1e-2) and
/// Newton's method on the optimality conditions; otherwise, or where that
/// fails, the barrier on along its path to 1e-11 (docs/math.md §4.1).
Chain_central_point chain_optimum(const Chain_frame& c);

/// Certified bounds of one chain (indices into in.robots, at least two,
/// speeds strictly increasing; no regions, no obstacles) with the last leg
/// at `last_leg_speed` when it is not 0, as solve_chain's: the barrier above
/// on the data's midpoints in a frame scaled by powers of two, then the dual
/// bound of docs/math.md §4.1 and the schedule's time through the barrier's
/// points evaluated in double intervals. Their gap is about 1e-11 of T,
/// wider at degenerate optima (legs of length 0, robots that carry
/// nothing), where the full solve's polish collapses the legs. nullopt
/// where the filter cannot tell (an enclosure not finite, the barrier
/// broken down): the caller solves the chain in full.
std::optional<Chain_bound> filtered_chain(const Instance& in, const std::vector<std::size_t>& chain,
                                          const Rational& last_leg_speed);

}  // namespace ponyx::internal
PONYX_END_EXPORTS

#endif
