// SPDX-License-Identifier: LGPL-3.0-or-later
// Options of the solvers, one struct per method (docs/cli.md "Commands").
//
// Set fields by name; the defaults are the fast ones for a library caller
// (no defining polynomials). The command line sets every field explicitly.
#ifndef PONYX_OPTIONS_HPP
#define PONYX_OPTIONS_HPP

#include <ponyx/export.hpp>

#include <ponyx/number.hpp>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// Which values get their defining integer polynomial and isolating interval.
enum class Algebraic_output {
  none,       ///< enclosures only (fastest; the filtered fast path of two-robot)
  parameter,  ///< the parameter s or lambda the handover is computed from
  all         ///< every value: times and coordinates too (resultants; degrees up to ~100)
};

/// Method `exact` (n robots, docs/math.md "n robots").
struct Exact_options {
  /// Target relative gap (upper - lower) / upper of the certified interval,
  /// in (0, 1) (the CLI's --gap takes 1e-300 to 0.5). This, not
  /// Solve_options::bits, sets the interval's width; below 2^-58 the
  /// deciding chains are certified in MPFR at about log2(1/gap) bits
  /// (docs/math.md §4.1, "Precision").
  double gap = 1e-9;
  std::size_t max_nodes = 1000000;  ///< branch-and-bound nodes (each one or two chain solves)
  /// Larger instances are refused. Each expanded node scans every robot:
  /// the scans are budgeted too, at most 100 max_nodes robot checks.
  std::size_t max_robots = 1000000;
  /// Anytime answers: when max_nodes or the deadline stops the search after
  /// a schedule was found, return the certified interval reached, [least
  /// bound over the unexplored chains, best schedule's time], with
  /// Result::status "budget" ("optimal" if it has closed to `gap`, or when
  /// the search ran to its end) instead of throwing Budget_error /
  /// Deadline_error. Cancellation still
  /// throws. Point sets and regions of several convex pieces stop as without.
  bool anytime = false;
  /// Threads solving the children of a branch-and-bound node (their chain
  /// programs are independent); 0: all cores. The search visits the same
  /// nodes in the same order whatever the count: the result is identical
  /// (a deadline stop excepted, which comes after more nodes on more threads).
  unsigned threads = 1;
  /// Called on the searching thread after a node that improved the
  /// incumbent, every 4096 nodes and at the end (never twice alike) with
  /// the interval then: the least bound of the open chains read from the
  /// queue's top (indicative; the last call's is the result's), the best
  /// time, the nodes expanded. Empty: not called.
  std::function<void(const Rational& lower, const Rational& upper, std::size_t nodes)> progress;
};

/// Method `grid` (paper Algorithm 3, Theorem 3.2).
struct Grid_options {
  /// ε' of Theorem 3.2 (a time, > 0): the grid spacing is
  /// ε = |SD| / N, N = ceil(n |SD| / (ε' v_min)) (the paper normalises v_min = 1).
  Rational epsilon_prime = Rational(1, 10);
  int neighbours = 4;               ///< 4 (the paper's grid) or 8 (diagonals of length ε√2)
  std::size_t max_nodes = 5000000;  ///< grid vertices the search may label (~200 bytes each)
  bool goal_directed = true;        ///< A* with the admissible L1 (octile) / v_max bound; false: Dijkstra
  /// Leave out the robots that cannot beat the best lone delivery
  /// (docs/math.md §4.2; the delivery time is the same); false searches
  /// every robot, a check of the rule.
  bool leave_out_robots = true;
};

/// What every method reads, plus the options of the methods that have some.
struct Solve_options {
  /// Relative width of every enclosure of a certified value <= 2^-bits
  /// (1..10000). Method `exact` encloses the delivery time to Exact_options::gap.
  int bits = 64;
  Algebraic_output algebraic = Algebraic_output::none;
  /// Add the method's counters to Result::statistics (two-robot:
  /// exact_fallbacks, filter_evaluations). Methods `exact` and `grid`
  /// always report theirs.
  bool statistics = false;
  Exact_options exact;
  Grid_options grid;
  /// The solve gives up with Deadline_error once the clock passes this
  /// (checked at every branch-and-bound node of `exact` and every 256 grid
  /// labels; the other methods take microseconds to milliseconds). Default:
  /// never.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  /// Another thread may set *cancel to stop the solve: it then gives up
  /// with Cancelled_error where it checks the deadline (the Python module's
  /// Ctrl-C). Null: never. The flag must outlive the solve.
  const std::atomic<bool>* cancel = nullptr;
};

/// Default options with enclosures of relative width 2^-bits.
inline Solve_options options_with_bits(int bits) {
  Solve_options o;
  o.bits = bits;
  return o;
}

/// Default options with defining polynomials for `what`:
/// solve(instance, Method::automatic, describing(Algebraic_output::all)).
inline Solve_options describing(Algebraic_output what) {
  Solve_options o;
  o.algebraic = what;
  return o;
}

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
