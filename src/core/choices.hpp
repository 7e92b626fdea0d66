// SPDX-License-Identifier: LGPL-3.0-or-later
// The minimum over finitely many choices (points of a point set, convex
// pieces of a region), each with a proved lower bound: docs/math.md §4.4.
#ifndef PONYX_CORE_CHOICES_HPP
#define PONYX_CORE_CHOICES_HPP

#include <ponyx/error.hpp>
#include <ponyx/options.hpp>
#include <ponyx/result.hpp>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ponyx::internal {

/// Solves the choices 0 … count-1 in the order of `bound(i)` (a proved
/// lower bound of choice i's optimum) and returns the fastest result; a
/// choice whose bound reaches the best time found cannot beat it and is not
/// solved. `solve(i)` returns choice i's result. An optimum's enclosure is
/// widened to [least lower end over the choices solved, best upper end], so
/// choices that tie keep it honest; a schedule's own time (grid, online) is
/// kept. `solved` receives the number of choices solved.
template <class Bound, class Solve>
Result minimum_over_choices(std::size_t count, Bound bound, Solve solve, int bits, std::size_t& solved) {
  std::vector<std::pair<Rational, std::size_t>> order;
  order.reserve(count);
  for (std::size_t i = 0; i < count; ++i) order.push_back({bound(i), i});
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::optional<Result> best;
  Rational least_lower;
  solved = 0;
  for (const auto& [b, i] : order) {
    if (best && b >= best->delivery_time.upper) break;  // neither this nor any later choice beats it
    Result r = solve(i);
    ++solved;
    if (!best || r.delivery_time.lower < least_lower) least_lower = r.delivery_time.lower;
    if (!best || r.delivery_time.upper < best->delivery_time.upper) best = std::move(r);
  }
  if (!best) throw Internal_error("minimum over choices: nothing to choose from");
  Result out = std::move(*best);
  if (out.guarantee == Guarantee::optimal && least_lower < out.delivery_time.lower) {
    out.delivery_time = Certified_number::from_bounds(least_lower, out.delivery_time.upper, bits);
    if (out.relative_gap && out.delivery_time.upper > 0) {
      const Rational gap = (out.delivery_time.upper - out.delivery_time.lower) / out.delivery_time.upper;
      out.relative_gap = gap.get_d();
    }
  }
  return out;
}

/// f(); when `options` asked for anytime answers, which `what` does not
/// give, a budget stop says so in its message (the type is kept).
template <class F>
Result without_anytime(const Solve_options& options, F f, const char* what) {
  if (!options.exact.anytime) return f();
  const std::string note = std::string(" (--anytime does not apply to ") + what + ")";
  try {
    return f();
  } catch (const Cancelled_error&) {
    throw;
  } catch (const Deadline_error& e) {
    throw Deadline_error(e.what() + note);
  } catch (const Budget_error& e) {
    throw Budget_error(e.what() + note);
  }
}

}  // namespace ponyx::internal

#endif
