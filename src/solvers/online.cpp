// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/online.hpp>

#include "solvers/root_sums.hpp"
#include "core/interval.hpp"


namespace ponyx {

Result solve_online(const Instance& in, const Solve_options& options) {
  require_single_endpoints(in, "online");
  if (in.robots.empty()) throw Input_error("robots: at least one robot is required");
  Result r;
  r.method = "online";
  r.certified = true;  // certified value of Algorithm 4's delivery time (not of the optimum)
  r.guarantee = Guarantee::algorithm_value;
  r.case_label = "online";
  const Rational sd2 = squared_distance(in.source, in.destination);
  if (sd2 == 0) {
    r.case_label = to_string(Two_robot_case::source_is_destination);
    r.delivery_time = Certified_number::from_rational(0);
    return r;
  }
  // T_i = (|p_i S| + |SD|) / v_i. An interval filter (MPFI, 64 bits, sound
  // at any magnitude) discards robots certainly slower than the current
  // best; the rest are compared exactly (CORE::Expr).
  auto enclose = [&](std::size_t i) {
    using internal::Interval;
    const mpfr_prec_t prec = 64;
    Interval a = sqrt_nonneg(Interval(squared_distance(in.robots[i].position, in.source), prec));
    Interval b = sqrt_nonneg(Interval(sd2, prec));
    return (a + b) / Interval(in.robots[i].speed, prec);
  };
  std::size_t best = 0;
  internal::Interval best_T = enclose(0);
  for (std::size_t i = 1; i < in.robots.size(); ++i) {
    internal::Interval Ti = enclose(i);
    if (certainly_less(best_T, Ti)) continue;
    int sign = certainly_less(Ti, best_T)
                   ? -1
                   : internal::compare_root_sums(
                         squared_distance(in.robots[i].position, in.source), sd2,
                         in.robots[i].speed, squared_distance(in.robots[best].position, in.source),
                         sd2, in.robots[best].speed);
    if (sign < 0) {
      best = i;
      best_T = Ti;
    }
  }
  const Robot& w = in.robots[best];
  r.chain = {w.id};
  r.delivery_time = internal::certify_root_sum(squared_distance(w.position, in.source), sd2,
                                               w.speed, options.bits,
                                               options.algebraic == Algebraic_output::all);
  return r;
}

}  // namespace ponyx
