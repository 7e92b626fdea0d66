// SPDX-License-Identifier: LGPL-3.0-or-later
// The relay family: bad instances for the online algorithm with any number
// of robots (docs/math.md §5.1). Every robot alone needs time 1, while a
// relay of all of them, each walking towards S until it meets the message,
// delivers in about 1/2 + 1/(4n).
#ifndef PONYX_RELAY_FAMILY_HPP
#define PONYX_RELAY_FAMILY_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>

#include <cstddef>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// S = (0, 0), D = (1, 0) and, for speeds 1 = v_0 < v_1 < ... < v_{n-1},
/// robot i (id "r<i>") of speed v_i at (v_i - 1, 0). Robot i alone walks
/// v_i - 1 to S and 1 on to D: time 1 for every robot, so T_online = 1.
/// Throws Input_error unless speeds[0] = 1 and the speeds increase strictly.
Instance relay_family_instance(const std::vector<Rational>& speeds);

/// The backward relay of a relay-family instance: robot 0 carries the
/// message from S at time 0; robot i walks towards S from time 0 and takes
/// the message where it meets its carrier, if that is before D and not
/// before the previous handover. All quantities are exact rationals.
struct Relay_schedule {
  Rational time;                       ///< delivery time of the best prefix
  std::size_t carriers = 0;            ///< robots 0 .. carriers - 1 carry
  std::vector<Rational> handover_time; ///< robot i takes over at time [i - 1]
  std::vector<Rational> handover_x;    ///< ... at (handover_x[i - 1], 0)
};

/// The schedule is feasible, so time is a proved upper bound of T_opt and
/// 1 / time a proved lower bound of the instance's competitive ratio.
Relay_schedule relay_family_schedule(const std::vector<Rational>& speeds);

struct Relay_family_result {
  std::vector<Rational> speeds;  ///< v_0 = 1 < v_1 < ... (decimals of `digits` digits)
  Instance instance;             ///< relay_family_instance(speeds)
  Relay_schedule schedule;
  Rational ratio_lower;          ///< 1 / schedule.time: T_on / T_opt >= this, exactly
};

/// The speeds that minimise the relay's time for n robots (n = 1 .. 256; about a minute for 256):
/// a local search (NLopt BOBYQA over log(v_i / v_{i-1}), from the
/// continuous relay v(t) = 1 / (1 - t)^2), rounded to the nearest decimals
/// of `digits` significant digits (4 .. 17); the bound is exact for the
/// rounded speeds. The relay time is flat at its minimum: the speeds are
/// optimal to about 1e-8, so digits beyond 9 or so do not raise the bound.
/// Deterministic. Input_error for n or digits out of range, or when the
/// digits do not separate two speeds.
Relay_family_result optimise_relay_family(std::size_t robots, int digits = 12);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
