// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/lab/relay_family.hpp>

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

namespace ponyx {

namespace {

void check_speeds(const std::vector<Rational>& v) {
  if (v.empty()) throw Input_error("relay family: no speeds");
  if (v[0] != 1) throw Input_error("relay family: the first speed must be 1");
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i - 1] < v[i])) throw Input_error("relay family: the speeds must increase strictly");
}

// The relay of math.md §5.1 over any ordered field (double for the search,
// Rational for the bound). Robot i at p_i = v_i - 1 walks towards S at v_i;
// the message, carried at v_{i-1} from x_{i-1} at t_{i-1}, meets it at
// t_i = (p_i - x_{i-1} + v_{i-1} t_{i-1}) / (v_{i-1} + v_i). Returns the
// delivery time of the best prefix and its number of carriers.
template <class FT, class Visit>
std::pair<FT, std::size_t> relay_time(const std::vector<FT>& v, Visit&& visit) {
  FT x = 0, t = 0;
  FT best = 1 / v[0];  // robot 0 alone
  std::size_t carriers = 1;
  for (std::size_t i = 1; i < v.size(); ++i) {
    FT ti = (v[i] - 1 - x + v[i - 1] * t) / (v[i - 1] + v[i]);
    FT xi = x + v[i - 1] * (ti - t);
    if (ti < t || !(xi < 1)) break;  // robot i is no use: the chain ends
    t = ti;
    x = xi;
    visit(i, t, x);
    FT done = t + (1 - x) / v[i];
    if (done < best) {
      best = done;
      carriers = i + 1;
    }
  }
  return {best, carriers};
}

}  // namespace

Instance relay_family_instance(const std::vector<Rational>& speeds) {
  check_speeds(speeds);
  Instance in{{0, 0}, {1, 0}, {}};
  for (std::size_t i = 0; i < speeds.size(); ++i)
    in.robots.push_back({"r" + std::to_string(i), {speeds[i] - 1, 0}, speeds[i]});
  return in;
}

Relay_schedule relay_family_schedule(const std::vector<Rational>& speeds) {
  check_speeds(speeds);
  Relay_schedule s;
  std::tie(s.time, s.carriers) =
      relay_time<Rational>(speeds, [&](std::size_t, const Rational& t, const Rational& x) {
        s.handover_time.push_back(t);
        s.handover_x.push_back(x);
      });
  // Keep the handovers of the prefix that attains the minimum.
  s.handover_time.resize(s.carriers - 1);
  s.handover_x.resize(s.carriers - 1);
  s.time.canonicalize();
  return s;
}

Relay_family_result optimise_relay_family(std::size_t n, int digits) {
  if (n < 1 || n > 256)
    throw Input_error("--robots: must be between 1 and 256 (the optimisation grows like n^3: 256 take about a "
                      "minute), got " + std::to_string(n));
  if (digits < 4 || digits > 17)
    throw Input_error("--digits: must be between 4 and 17, got " + std::to_string(digits));
  auto speeds_of = [](const std::vector<double>& z) {
    std::vector<double> v{1.0};
    for (double zi : z) v.push_back(v.back() * std::exp(zi));
    return v;
  };
  std::vector<double> z;
  // The continuous relay (math.md §5.1): the carrier at time t in [0, 1/2)
  // has speed 1 / (1 - t)^2; n robots carrying 1/(2n) each.
  for (std::size_t k = 1; k < n; ++k) {
    double a = 1 - (k - 1) / (2.0 * n), b = 1 - k / (2.0 * n);
    z.push_back(2 * std::log(a / b));
  }
  if (n > 1) {
    auto objective = [&](const std::vector<double>& zz) {
      return relay_time<double>(speeds_of(zz), [](std::size_t, double, double) {}).first;
    };
    nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n - 1));
    opt.set_lower_bounds(std::vector<double>(n - 1, 1e-9));
    opt.set_upper_bounds(std::vector<double>(n - 1, 5.0));
    opt.set_initial_step(std::vector<double>(n - 1, 0.05 / std::sqrt(double(n))));
    opt.set_xtol_rel(1e-13);
    opt.set_ftol_abs(1e-16);
    opt.set_maxeval(static_cast<int>(std::min<std::size_t>(200000, 4000 + 400 * n)));
    opt.set_min_objective(
        [](const std::vector<double>& x, std::vector<double>&, void* data) {
          return (*static_cast<decltype(objective)*>(data))(x);
        },
        &objective);
    double value = 0;
    std::vector<double> x = z;
    try {
      opt.optimize(x, value);
      z = x;
    } catch (const std::exception&) {  // roundoff-limited: x holds the best point
      if (objective(x) <= objective(z)) z = x;
    }
  }
  Relay_family_result r;
  r.speeds.push_back(1);
  const std::vector<double> v = speeds_of(z);
  for (std::size_t i = 1; i < v.size(); ++i) {
    // The nearest decimal of `digits` significant digits.
    const Rational exact = exact_rational(v[i]);
    const Rational down = round_to_decimal(exact, digits, true), up = round_to_decimal(exact, digits, false);
    Rational q = exact - down <= up - exact ? down : up;
    if (!(r.speeds.back() < q))
      throw Input_error("--digits: " + std::to_string(digits) + " digits do not separate the speeds of robots " +
                        std::to_string(i - 1) + " and " + std::to_string(i) + "; ask for more");
    r.speeds.push_back(q);
  }
  r.instance = relay_family_instance(r.speeds);
  r.schedule = relay_family_schedule(r.speeds);
  r.ratio_lower = 1 / r.schedule.time;
  r.ratio_lower.canonicalize();
  return r;
}

}  // namespace ponyx
