// SPDX-License-Identifier: LGPL-3.0-or-later
// Two robots, exactly (paper Section 2; docs/math.md §2 with the errata fixed).
//
// Conventions: the slow robot starts at L with speed u_s, the fast one at K
// with speed u_f >= u_s, v = u_f / u_s; a = |LS|. Internally times are in
// slow-robot units (slow speed 1); reported times are real times.
//
// Thread safety: every function is reentrant (per-thread scratch only).
// Precision: every enclosure of solve_two_robot has relative width
// <= 2^-options.bits; rational values are exact (lower == upper).
#ifndef PONYX_TWO_ROBOT_HPP
#define PONYX_TWO_ROBOT_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>
#include <ponyx/options.hpp>
#include <ponyx/result.hpp>

#include <cstddef>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// The two-robot problem in the paper's naming.
struct Two_robot_configuration {
  Point_2 S, D;        ///< source, destination
  Point_2 L, K;        ///< slow and fast robot starts
  Rational slow_speed, fast_speed;
  std::string slow_id, fast_id;
  Rational v() const { return fast_speed / slow_speed; }
};

/// Picks the slow and the fast robot of a two-robot instance (equal speeds:
/// the robot nearer to S plays the fast one, so docs/math.md §2 item 1 applies).
/// Throws Unsupported_error unless there are exactly two robots.
Two_robot_configuration make_two_robot_configuration(const Instance& instance);

// ---- constructions -------------------------------------------------------

/// Lemma 2.2: the Apollonius circle {P : |PK| = v |PS|}, v > 1:
/// C = S + (S - K)/(v^2 - 1), R^2 = v^2 |SK|^2 / (v^2 - 1)^2 (both rational).
struct Apollonius_circle_2 {
  Point_2 center;
  Rational squared_radius;
};
Apollonius_circle_2 apollonius_circle(const Point_2& S, const Point_2& K, const Rational& v);

// ---- predicates (exact) --------------------------------------------------

/// Sign of (arrival time of the message carried by the slow robot at M) -
/// (arrival time of the fast robot at M) = (a + |SM|) - |KM|/v: negative
/// when the slow robot brings the message first. M in F iff the sign is not positive.
Sign compare_arrival(const Two_robot_configuration& c, const Point_2& M);

/// M in F = {M : |KM| >= v (a + |SM|)} (docs/math.md §2 item 3).
bool has_on_region_F(const Two_robot_configuration& c, const Point_2& M);

/// docs/math.md §2 item 1: |KS| / v <= a (fast robot reaches S no later).
bool fast_solo_is_optimal(const Two_robot_configuration& c);

/// docs/math.md §2 item 2 (erratum fixed): |KD| / v >= a + |SD|.
bool slow_solo_is_optimal(const Two_robot_configuration& c);

/// docs/math.md §2 item 3a: segment KD meets F (only meaningful in case 3).
bool segment_KD_meets_region_F(const Two_robot_configuration& c);

/// The case of docs/math.md §2, decided by exact predicates.
Two_robot_case classify(const Two_robot_configuration& c);

// ---- the solver ------------------------------------------------------------

/// Certified optimal delivery with two robots (every case of docs/math.md §2).
Result solve_two_robot(const Instance& instance, const Solve_options& options = {});
Result solve_two_robot(const Two_robot_configuration& c, const Solve_options& options = {});

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
