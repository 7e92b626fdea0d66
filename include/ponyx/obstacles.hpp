// SPDX-License-Identifier: LGPL-3.0-or-later
// Deliveries among polygonal obstacles (docs/math.md §4.5): robots travel
// along geodesics that avoid the interiors of the obstacles whose kinds they
// do not pass. The optimum is enclosed in a certified interval: its lower
// end is proved (the obstacle-free optimum, the bound "someone reaches S,
// then the message moves at most at the top speed around the obstacles no
// robot passes", and a branch and bound over handover points with geodesic
// bounds on boxes), its upper end is the time of a real schedule whose every
// path is checked against the obstacles with exact predicates.
#ifndef PONYX_OBSTACLES_HPP
#define PONYX_OBSTACLES_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>
#include <ponyx/options.hpp>
#include <ponyx/result.hpp>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// The certified interval for an instance with obstacles (source and
/// destination points or regions; point sets: Unsupported_error, solve()
/// takes them). Regions: [the obstacle-free optimum over the regions, the
/// best schedule from a few points of them] (docs/math.md §4.5). One robot: the exact
/// geodesic time, enclosed to ~2^-120. Several: [proved lower bound, the
/// best of the schedules tried] — every robot alone along its geodesics, the
/// obstacle-free optimal chain and every pair of robots (both orders: among
/// obstacles a slower robot may usefully take over) timed along geodesics,
/// each also after a compass search of the handover points; then, up to 5
/// robots, a branch and bound over boxes of handover points with proved
/// geodesic bounds closes the interval and finds better schedules
/// (docs/math.md §4.5, "Closing the interval"; at most 200 000 boxes, or
/// options.exact.max_nodes when it is not its default; until
/// options.deadline).
/// `status` is "optimal" when the relative gap is at most options.exact.gap,
/// else "budget". Throws Input_error when a robot starts strictly inside an
/// obstacle it cannot pass, or when no robot can deliver.
Result solve_with_obstacles(const Instance& instance, const Solve_options& options = {});

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
