// SPDX-License-Identifier: LGPL-3.0-or-later
// The paper's Section 5 adversary games (lower bounds on the competitive
// ratio of any online algorithm for two robots), modelled as the paper
// describes them and evaluated with the engine: the optima of the
// adversary's instances are certified (two-robot solver), the online side
// is a minimisation over the meeting point X (NLopt, multi-start).
#ifndef PONYX_LOWER_BOUNDS_HPP
#define PONYX_LOWER_BOUNDS_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>

PONYX_BEGIN_EXPORTS
namespace ponyx {

struct Game_value {
  double v = 0, alpha = 0;   ///< the adversary's parameters
  double value = 0;          ///< min over meeting points X of the worse ratio
  double x = 0, y = 0;       ///< the best meeting point found
  double ratio_a = 0, ratio_b = 0;  ///< both adversary branches at X
  double opt_a = 0, opt_b = 0;      ///< certified optima of the two instances
  Instance instance_a, instance_b;  ///< the adversary's instances (exact)
  // Helper games only (helper_position_game):
  double helper_speed = 0, helper_x = 0, helper_y = 0;  ///< the third robot r_m
  bool helper_used = false;  ///< the best plan hands the message to r_m at (x, y)
  double bend_x = 0, bend_y = 0;  ///< ... which carries it through this point to D
  double walk_bend_x = 0, walk_bend_y = 0;  ///< r_1's walk from S turns here (to H, or to D alone)
};

/// Theorem 5.1: r_1 at S with speed 1 or 0 (unknown to r_v), r_v at K,
/// |SK| = 1, speed v; D at |CK| (cos 2 alpha, sin 2 alpha) from the
/// Apollonius centre C. Online: both head for X; if r_1 is not there when
/// it would be (speed 0), r_v goes on to S, then D.
/// T_1(X) = max(|KX|/v, |SX|) + |XD|/v,  T_0(X) = max(|KX|/v, |SX|) + (|XS| + |SD|)/v.
Game_value speed_game(double v, double alpha);

/// Theorem 5.2: r_1 (speed 1) at S, r_v (speed v) at K_1 or K_2 =
/// (-cos beta, ±sin beta) (unknown to r_1), D on the x-axis at
/// sqrt(1 + v^4 - 2 v^2 cos 2 alpha)/(v^2 - 1), beta from |SC| = 1/(v^2 - 1),
/// |CD| = v^2/(v^2 - 1). Online: r_1 and r_v meet at X;
/// T_K(X) = max(|SX|, |KX|/v) + |XD|/v. Throws Input_error when beta does
/// not exist for (v, alpha) (cos beta = (1 - v^2 cos 2 alpha)/sqrt(1 + v^4 - 2 v^2 cos 2 alpha):
/// it always does for v > 1 and alpha != 0) or v <= 1.
Game_value position_game(double v, double alpha);

/// The adversary's best parameters (NLopt from the paper's values and
/// random restarts; v in (1, 4], alpha in (0, pi/2)).
Game_value optimise_speed_game(unsigned restarts = 4);
Game_value optimise_position_game(unsigned restarts = 4);

/// Theorem 5.2's game with a third robot (docs/math.md §7, "A third
/// robot"): the instances of position_game(v, alpha) plus a helper r_m of
/// speed m (0 < m < v) at Q = (qx, qy), known to every robot. r_1 and r_m
/// do not know where r_v is, so they commit to moving the message: r_1
/// carries it S -> C -> H while r_m walks Q -> H, and r_m carries it
/// H -> B -> D (or r_1 carries it S -> C -> E -> D alone). r_v, which knows
/// its own start and the plan, intercepts the message at the earliest time
/// it can reach it and carries it straight to D. value = min over the plans
/// of max over K_1, K_2 of T_online / T_opt (the min found by Nelder–Mead
/// from many starts), the optima certified (3 robots); (x, y) = H (E when
/// alone), bend = B, walk_bend = C. Throws Input_error outside 1 < v,
/// 0 < m < v or when beta does not exist.
Game_value helper_position_game(double v, double alpha, double m, double qx, double qy);

/// The adversary's best (v, alpha, m, Q) for helper_position_game:
/// Nelder–Mead (`evaluations` each) from Theorem 5.2's alpha, v = 2.7169
/// or 3, the helper at three places beside S, and from the best `restarts` of
/// 100 * restarts random samples; v in [1.02, 4], m / v in [0.02, 0.98],
/// Q within [-d, 2d] x [-d, d], d = |SD|. Deterministic.
Game_value optimise_helper_position_game(unsigned restarts = 4, unsigned evaluations = 1500);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
