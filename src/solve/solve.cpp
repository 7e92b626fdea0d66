// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/grid.hpp>
#include <ponyx/n_robot.hpp>
#include <ponyx/obstacles.hpp>
#include <ponyx/online.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/two_robot.hpp>

#include "core/choices.hpp"
#include "core/interval.hpp"
#include "core/polygon.hpp"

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
  if (!in.obstacles.empty())  // docs/math.md §4.5 (§4.2 for the grid)
    return method == Method::grid ? solve_grid(in, options) : solve_with_obstacles(in, options);
  if (in.has_regions()) {  // the chain program takes regions (docs/math.md §4.4)
    if (method == Method::grid || method == Method::online)
      throw Unsupported_error(std::string(method == Method::grid ? "grid" : "online") +
                              ": takes no regions (the exact method does: --method auto or exact)");
    if (method == Method::two_robot && in.robots.size() != 2)
      throw Unsupported_error("method two-robot needs exactly 2 robots, the instance has " +
                              std::to_string(in.robots.size()));
    return solve_exact(in, options);  // its method field says so
  }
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
  Solve_options each = options;  // a choice stopped by the budget stops the whole (Exact_options::anytime)
  each.exact.anytime = false;
  each.exact.progress = nullptr;
  std::size_t solved = 0;
  auto one = [&](std::size_t c) { return with_endpoints(in, c / nd, c % nd); };
  Result out = internal::minimum_over_choices(
      ns * nd, [&](std::size_t c) { return internal::delivery_lower_bound(one(c)); },
      [&](std::size_t c) {
        Result r = internal::without_anytime(
            options,
            [&] {
              try {
                return solve_one(one(c), method, each);
              } catch (const Input_error& e) {  // which choice (among obstacles: a walled-in point, say)
                if (in.obstacles.empty()) throw;
                std::string where;
                if (!in.source_points.empty()) where = "source.points[" + std::to_string(c / nd) + "]";
                if (!in.destination_points.empty())
                  where += (where.empty() ? "" : " with ") + std::string("destination.points[") +
                           std::to_string(c % nd) + "]";
                std::string what = e.what();
                for (const char* own : {"source: ", "destination: "})
                  if (what.rfind(own, 0) == 0) what.erase(0, std::string(own).size());
                throw Input_error(where + ": " + what);
              }
            },
            "point sets");
        if (!in.source_points.empty()) r.source_choice = c / nd;
        if (!in.destination_points.empty()) r.destination_choice = c % nd;
        return r;
      },
      options.bits, solved);
  out.point_set_choices = ns * nd;
  out.point_set_choices_solved = solved;
  // Among obstacles the interval may be open: its status follows the
  // widened interval (docs/math.md §4.5).
  if (!in.obstacles.empty() && !out.status.empty())
    out.status = Rational(out.delivery_time.upper - out.delivery_time.lower) <=
                         out.delivery_time.upper * exact_rational(options.exact.gap)
                     ? "optimal"
                     : "budget";
  return out;
}
}  // namespace

Result solve(const Instance& in, Method method, const Solve_options& options) {
  validate(in);
  if (options.bits < 1 || options.bits > 10000)
    throw Input_error("--bits: must be between 1 and 10000");
  if (!in.obstacles.empty()) {  // docs/math.md §4.5
    if (method != Method::automatic && method != Method::exact && method != Method::grid)
      throw Unsupported_error("obstacles: only --method auto, exact or grid take them");
    if (!in.has_point_sets() || in.has_regions())
      return method == Method::grid ? solve_grid(in, options) : solve_with_obstacles(in, options);
  }
  if (in.has_point_sets()) return solve_point_sets(in, method, options);
  return solve_one(in, method, options);
}

}  // namespace ponyx
