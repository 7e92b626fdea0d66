// SPDX-License-Identifier: LGPL-3.0-or-later
// Results of the solvers (docs/cli.md "The result").
#ifndef PONYX_RESULT_HPP
#define PONYX_RESULT_HPP

#include <ponyx/export.hpp>

#include <ponyx/certified.hpp>
#include <ponyx/instance.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// The two-robot cases of docs/math.md §2, plus the trivial ones.
enum class Two_robot_case {
  source_is_destination,  ///< S = D: T = 0
  fast_solo,              ///< §2 item 1
  slow_solo,              ///< §2 item 2
  straight,               ///< §2 item 3a: segment KD meets F
  tangent,                ///< §2 item 3b: ellipse tangent to the boundary of F
  single_robot            ///< one robot only: it walks S then D
};
const char* to_string(Two_robot_case c);

/// What a result's delivery_time encloses.
enum class Guarantee {
  optimal,          ///< the optimum T_opt (two-robot, single-robot, exact)
  algorithm_value,  ///< the delivery time of the method's own schedule (online: Algorithm 4)
  approximation     ///< an achieved schedule within the stated bound of T_opt (grid)
};
const char* to_string(Guarantee g);

struct Handover {
  std::string from, to;
  Certified_number time;  ///< both robots are at `point` at this time
  Certified_number x, y;  ///< the handover point
};

/// A robot's route: straight moves between exact waypoints, reached at
/// (enclosed) times; the robot waits where consecutive times differ more
/// than the move takes.
struct Waypoint {
  Point_2 point;
  Certified_number time;
};
struct Trajectory {
  std::string robot;
  std::vector<Waypoint> waypoints;
};

struct Result {
  std::string method;
  bool certified = true;
  std::string case_label;
  Certified_number delivery_time;
  std::vector<std::string> chain;  ///< carriers of the message, in order
  std::vector<Handover> handovers;
  /// Extra, documented facts: e.g. "mirror_optimum" (D on line SK, so the
  /// reflected handover point is optimal too), "equal_speeds".
  std::vector<std::string> notes;
  /// The parameter the certified handover is computed from (docs/math.md §2.2:
  /// s = |SM|; §2 item 3a: lambda with M = K + lambda (D - K)).
  std::string parameter_name;
  std::optional<Certified_number> parameter;
  /// `exact` (n robots): (upper - lower) / upper of delivery_time, the
  /// proved optimality gap of the returned schedule.
  std::optional<double> relative_gap;
  /// What delivery_time encloses. (`certified` says whether that is proved
  /// optimal: true for optimal and algorithm_value, false for approximation.)
  Guarantee guarantee = Guarantee::optimal;
  /// The bound an approximation meets, in words (grid: the paper's
  /// √2 T_opt + ε'); JSON field "guarantee".
  std::string guarantee_bound;
  /// For an instance with point sets: the indices of the source and the
  /// destination point the schedule uses (into Instance::source_points and
  /// destination_points); unset for a single point.
  std::optional<std::size_t> source_choice{}, destination_choice{};
  /// For an instance with a source (destination) region: the exact point of
  /// the region where the message is picked up (delivered).
  std::optional<Point_2> source_point{}, destination_point{};
  /// For point sets: the number of (source, destination) choices, and of
  /// those solved (the others were pruned by a proved lower bound).
  std::size_t point_set_choices = 0, point_set_choices_solved = 0;
  /// With obstacles, or method exact with Exact_options::anytime: "optimal"
  /// when the certified interval is within the target gap, "budget" when it
  /// is not; empty (absent) otherwise.
  std::string status{};
  /// Robots' routes (grid method; with obstacles, every bend).
  std::vector<Trajectory> trajectories;
  /// Counters of the search (e.g. branch-and-bound nodes), for --stats.
  std::vector<std::pair<std::string, std::size_t>> statistics;
};

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
