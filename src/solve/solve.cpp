// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/grid.hpp>
#include <ponyx/n_robot.hpp>
#include <ponyx/online.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/two_robot.hpp>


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
}  // namespace

Result solve(const Instance& in, Method method, const Solve_options& options) {
  validate(in);
  if (options.bits < 1 || options.bits > 10000)
    throw Input_error("--bits: must be between 1 and 10000");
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

}  // namespace ponyx
