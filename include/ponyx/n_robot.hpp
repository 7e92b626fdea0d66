// SPDX-License-Identifier: LGPL-3.0-or-later
// The exact optimum for n robots (docs/math.md §4.1, beyond the paper): an optimal
// delivery is a relay chain with strictly increasing speeds (docs/math.md §1);
// for a fixed chain the delivery time is a convex function of the handover
// points (a second-order cone program). Each chain is solved by a barrier
// method in floating point and then *certified* in exact rational
// arithmetic: an upper bound (the returned schedule re-evaluated with
// outward-rounded intervals: it is a real schedule) and a lower bound (a
// Lagrangian dual certificate whose feasibility is checked exactly). The
// optimum over chains comes from a best-first branch and bound whose
// pruning bounds are certified the same way.
//
// Precision: delivery_time is [proved lower bound, time of the returned
// schedule]; its relative width is Exact_options::gap (not bits). Thread
// safety: reentrant.
#ifndef PONYX_N_ROBOT_HPP
#define PONYX_N_ROBOT_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>
#include <ponyx/result.hpp>
#include <ponyx/options.hpp>

#include <cstddef>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// A fixed chain's certified answer. `lower <= min over handover points of
/// T <= upper`; `upper` is achieved by the schedule `points` (exact
/// rationals: robot chain[j+1] takes the message at points[j]).
struct Chain_bound {
  std::vector<std::size_t> chain;  ///< robot indices, speeds strictly increasing
  std::vector<Point_2> points;     ///< chain.size() - 1 handover points
  /// Where chain[0] picks the message up and the last robot delivers it:
  /// the instance's source and destination, or points of its regions.
  Point_2 source, destination;
  Rational lower, upper;           ///< in the instance's time unit
  double value = 0;                ///< the floating-point optimum found
};

/// Options of the chain solver. `last_leg_speed`, when > 0, replaces the speed
/// of the final leg to D (it must be at least the last robot's speed): the
/// result is then a lower bound for every chain that extends `chain`
/// (a faster robot can carry the last part, never faster than that speed).
struct Chain_options {
  Rational last_leg_speed = 0;
  /// When > 0, the solution is also refined and certified at this many
  /// bits (MPFR): the relative gap upper/lower reaches about 2^-precision
  /// where the chain's optimality system is regular and there are no
  /// regions (docs/math.md §4.1, "Precision"). 0: long double, gap ~1e-19.
  unsigned precision = 0;
};

/// Solves and certifies one chain (indices into instance.robots, speeds
/// strictly increasing; throws Input_error otherwise). Regions must be
/// convex (Unsupported_error otherwise): the source and destination points
/// are then variables of the convex program (docs/math.md §4.4).
Chain_bound solve_chain(const Instance& instance, const std::vector<std::size_t>& chain,
                        const Chain_options& options = {});

/// The delivery time of the schedule "chain, handing over at points" (robots
/// walk straight, wait when early), enclosed with outward rounding.
/// A certified evaluation: the basis of the upper bounds.
Certified_number schedule_time(const Instance& instance, const std::vector<std::size_t>& chain,
                               const std::vector<Point_2>& points, int bits = 64);

struct Exact_stats {
  std::size_t nodes = 0;           ///< prefixes bounded
  std::size_t chains_solved = 0;   ///< fixed chains solved and certified
  std::size_t pruned = 0;          ///< prefixes discarded by their certified bound
  std::size_t pruned_cheaply = 0;  ///< of those, by the closed-form bound (no convex program)
  std::size_t max_chain = 0;       ///< longest prefix looked at
  std::size_t chains_filtered = 0;    ///< of chains_solved, bounded by the double-interval filter
  std::size_t chains_recertified = 0; ///< solved again in full at the end (docs/math.md §4.1)
};

/// The optimum over all relay chains: `delivery_time` is the certified
/// interval [lower, upper] (relative gap <= options.gap unless the node
/// budget ran out, which throws Budget_error), the chain and handover
/// points are those of the best schedule found (exact points, enclosed
/// times). `certified` is true: both bounds are proved.
Result solve_exact(const Instance& instance, const Solve_options& options = {},
                   Exact_stats* stats = nullptr);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
