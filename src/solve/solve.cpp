// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/grid.hpp>
#include <ponyx/n_robot.hpp>
#include <ponyx/online.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/two_robot.hpp>

#include "core/interval.hpp"

#include <algorithm>
#include <numeric>
#include <utility>
#include <vector>

namespace ponyx {

Method parse_method(const std::string& name) {
  if (name == "auto") return Method::automatic;
  if (name == "two-robot") return Method::two_robot;
  if (name == "exact") return Method::exact;
  if (name == "grid") return Method::grid;
  if (name == "online") return Method::online;
  throw Input_error("--method: unknown method '" + name +
                    "' (expected auto, two-robot, exact, grid or online)");
}

namespace {
// One robot: it walks to S, then to D (any delivery is such a walk).
Result solve_single(const Instance& in, const Solve_options& options) {
  Two_robot_configuration c{in.source, in.destination, in.robots[0].position,
                            in.robots[0].position, in.robots[0].speed, in.robots[0].speed,
                            in.robots[0].id, in.robots[0].id};
  Result r = solve_two_robot(c, options);  // both "robots" coincide: a solo
  r.method = "single-robot";
  r.notes.clear();
  if (c.S != c.D) r.case_label = to_string(Two_robot_case::single_robot);
  return r;
}

Result solve_one(const Instance& in, Method method, const Solve_options& options) {
  switch (method) {
    case Method::automatic:
      if (in.robots.size() == 1) return solve_single(in, options);
      if (in.robots.size() == 2) return solve_two_robot(in, options);
      return solve_exact(in, options);
    case Method::two_robot:
      return solve_two_robot(in, options);
    case Method::online:
      return solve_online(in, options);
    case Method::exact:
      return solve_exact(in, options);
    case Method::grid:
      return solve_grid(in, options);
  }
  throw Internal_error("unknown method");
}

// A proved lower bound of every delivery from s to d: some robot must reach
// s, and the message travels from s to d no faster than the fastest robot.
Rational delivery_lower_bound(const Instance& in, const Point_2& s, const Point_2& d) {
  constexpr mpfr_prec_t prec = 64;
  Rational fastest = 0, reach = -1;
  for (const Robot& r : in.robots) {
    fastest = std::max(fastest, r.speed);
    const Rational t = sqrt_nonneg(internal::Interval(squared_distance(r.position, s), prec)).lower() / r.speed;
    if (reach < 0 || t < reach) reach = t;
  }
  const Rational carry = sqrt_nonneg(internal::Interval(squared_distance(s, d), prec)).lower() / fastest;
  return std::max(reach, carry);
}

// Point sets: the minimum over the (source, destination) choices, in the
// order of their lower bounds; a choice whose bound reaches the best
// schedule's time cannot beat it and is not solved. The enclosure is
// [least lower end over the choices, best schedule's upper end].
Result solve_point_sets(const Instance& in, Method method, const Solve_options& options) {
  if (method == Method::online)
    throw Unsupported_error("online: Algorithm 4 takes a single source and destination (the instance has point sets)");
  const std::size_t ns = std::max<std::size_t>(1, in.source_points.size());
  const std::size_t nd = std::max<std::size_t>(1, in.destination_points.size());
  if (ns * nd > 1000000)
    throw Unsupported_error("point sets: " + std::to_string(ns) + " x " + std::to_string(nd) +
                            " choices, more than the limit of 10^6");
  std::vector<std::pair<Rational, std::pair<std::size_t, std::size_t>>> order;
  order.reserve(ns * nd);
  for (std::size_t i = 0; i < ns; ++i)
    for (std::size_t j = 0; j < nd; ++j) {
      const Instance one = with_endpoints(in, i, j);
      order.push_back({delivery_lower_bound(in, one.source, one.destination), {i, j}});
    }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::optional<Result> best;
  Rational least_lower;
  std::size_t solved = 0;
  for (const auto& [bound, choice] : order) {
    if (best && bound >= best->delivery_time.upper) break;  // neither this nor any later choice beats it
    Result r = solve_one(with_endpoints(in, choice.first, choice.second), method, options);
    ++solved;
    if (!in.source_points.empty()) r.source_choice = choice.first;
    if (!in.destination_points.empty()) r.destination_choice = choice.second;
    if (!best || r.delivery_time.lower < least_lower) least_lower = r.delivery_time.lower;
    if (!best || r.delivery_time.upper < best->delivery_time.upper) best = std::move(r);
  }
  Result out = std::move(*best);
  // An optimum's enclosure: widened when another choice may be as fast. (A
  // grid or online schedule's enclosure is its own time: kept.)
  if (out.guarantee == Guarantee::optimal && least_lower < out.delivery_time.lower) {
    out.delivery_time = Certified_number::from_bounds(least_lower, out.delivery_time.upper, options.bits);
    if (out.relative_gap && out.delivery_time.upper > 0) {
      const Rational gap = (out.delivery_time.upper - out.delivery_time.lower) / out.delivery_time.upper;
      out.relative_gap = gap.get_d();
    }
  }
  out.point_set_choices = ns * nd;
  out.point_set_choices_solved = solved;
  return out;
}
}  // namespace

Result solve(const Instance& in, Method method, const Solve_options& options) {
  validate(in);
  if (options.bits < 1 || options.bits > 10000)
    throw Input_error("--bits: must be between 1 and 10000");
  if (in.has_point_sets()) return solve_point_sets(in, method, options);
  return solve_one(in, method, options);
}

}  // namespace ponyx
