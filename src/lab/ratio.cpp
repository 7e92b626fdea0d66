// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/online.hpp>
#include <ponyx/lab/ratio.hpp>
#include <ponyx/lab/relay_family.hpp>
#include <ponyx/solve.hpp>

#include <nlopt.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <mutex>
#include <optional>
#include <random>

namespace ponyx {

Ratio_result competitive_ratio(const Instance& in, const Solve_options& options) {
  if (options.bits < 1 || options.bits > 9998)
    throw Input_error("--bits: ratio takes 1 to 9998 (its two solves use bits + 2), got " +
                      std::to_string(options.bits));
  if (in.source == in.destination)
    throw Input_error("ratio: undefined when source = destination (both times are 0)");
  Solve_options finer = options;
  finer.bits = options.bits + 2;  // the quotient's width is about the sum of both
  // three or more robots: the exact optimum's gap follows the bits too
  finer.exact.gap = std::min(finer.exact.gap, std::max(1e-300, std::ldexp(1.0, -finer.bits)));
  Ratio_result r;
  r.online = solve_online(in, finer);
  r.optimum = solve(in, Method::automatic, finer);
  const Certified_number& on = r.online.delivery_time;
  const Certified_number& opt = r.optimum.delivery_time;
  if (opt.lower <= 0) throw Internal_error("ratio: optimum enclosure touches 0");
  r.ratio = Certified_number::from_bounds(on.lower / opt.upper, on.upper / opt.lower, options.bits);
  return r;
}

namespace {

// x = (a, phi, r_1, theta_1, log v_1, ...): robot 0 (speed 1) at a (cos phi,
// sin phi), robot i >= 1 (speed v_i) at r_i (cos theta_i, sin theta_i).
// Polar coordinates put the extremal configurations (a = 0: a robot at S;
// theta = 0: D on line SK, as in Example 4.2) on bounds or in reach. Two
// robots keep the names slow and fast.
Instance make_instance(const std::vector<double>& x) {
  Instance in;
  in.source = {0, 0};
  in.destination = {1, 0};
  const std::size_t n = 1 + (x.size() - 2) / 3;
  in.robots.push_back({n == 2 ? "slow" : "r0", {exact_rational(x[0] * std::cos(x[1])), exact_rational(x[0] * std::sin(x[1]))}, 1});
  for (std::size_t i = 1; i < n; ++i) {
    const double* y = &x[2 + 3 * (i - 1)];
    in.robots.push_back({n == 2 ? "fast" : "r" + std::to_string(i),
                         {exact_rational(y[0] * std::cos(y[1])), exact_rational(y[0] * std::sin(y[1]))},
                         exact_rational(std::exp(y[2]))});
  }
  return in;
}

// The point of make_instance's parameter space that is the relay family's
// instance (robot 0 at S, every robot on the ray SD).
std::vector<double> relay_family_point(const Relay_family_result& fam) {
  std::vector<double> x{0, 0};
  for (std::size_t i = 1; i < fam.speeds.size(); ++i) {
    const double v = fam.speeds[i].get_d();
    x.insert(x.end(), {v - 1, 0, std::log(v)});
  }
  return x;
}

std::mutex nlopt_seed_lock;  // NLopt's generator is one per process

}  // namespace

const char* to_string(Search_algorithm a) {
  switch (a) {
    case Search_algorithm::multistart: return "multistart";
    case Search_algorithm::crs2: return "crs2";
    case Search_algorithm::isres: return "isres";
    case Search_algorithm::mlsl: return "mlsl";
  }
  return "?";
}

const char* to_string(Search_start s) {
  return s == Search_start::random ? "random" : "relay-family";
}

namespace {
std::string lower_case(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

Search_algorithm search_algorithm_named(const std::string& name) {
  const std::string n = lower_case(name);
  for (Search_algorithm a : {Search_algorithm::multistart, Search_algorithm::crs2, Search_algorithm::isres,
                             Search_algorithm::mlsl})
    if (n == to_string(a)) return a;
  throw Input_error("--algorithm: '" + name + "' is not multistart, crs2, isres or mlsl");
}

Search_start search_start_named(const std::string& name) {
  const std::string n = lower_case(name);
  for (Search_start s : {Search_start::random, Search_start::relay_family})
    if (n == to_string(s)) return s;
  throw Input_error("--start: '" + name + "' is not random or relay-family");
}

Worst_case_result worst_case_search(const Worst_case_options& o) {
  if (o.robots < 2 || o.robots > 8)
    throw Input_error("--robots: must be between 2 and 8 (each evaluation is an exact solve)");
  if (o.trials == 0 || o.trials > 1000000) throw Input_error("--trials: must be between 1 and 10^6");
  if (o.evaluations == 0 || o.evaluations > 1000000)
    throw Input_error("--evaluations: must be between 1 and 10^6");
  Solve_options quick;
  quick.bits = 24;
  quick.exact.gap = 1e-7;  // the objective needs no more; the result is recertified
  Worst_case_result r;
  std::size_t evaluations = 0;
  double best = -1;
  std::vector<double> best_x;
  auto ratio_of = [&](const std::vector<double>& x) {
    ++evaluations;
    const double v = competitive_ratio(make_instance(x), quick).ratio.value;
    if (v > best) {
      best = v;
      best_x = x;
      r.convergence.emplace_back(evaluations, v);
    }
    return v;
  };
  const double pi = std::acos(-1.0);
  std::vector<double> lo{0, -pi}, hi{3, pi};
  for (std::size_t i = 1; i < o.robots; ++i) {
    lo.insert(lo.end(), {0, -pi, 0.0});
    hi.insert(hi.end(), {4, pi, 3.0});
  }
  const std::size_t dim = lo.size();
  std::mt19937_64 g(o.seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  std::optional<Relay_family_result> fam;
  if (o.start == Search_start::relay_family) fam = optimise_relay_family(o.robots);
  const std::vector<double> family = fam ? relay_family_point(*fam) : std::vector<double>{};
  const auto objective = [](const std::vector<double>& x, std::vector<double>&, void* data) {
    return (*static_cast<decltype(ratio_of)*>(data))(x);
  };
  for (std::size_t t = 0; t < o.trials; ++t) {
    std::vector<double> x(dim), sample(dim);
    if (o.start == Search_start::relay_family) {
      // Trial 0 at the family's point, then ever wider perturbations of it.
      const double sigma = t == 0 ? 0.0 : 0.02 * std::min<double>(t, 25);
      for (std::size_t i = 0; i < dim; ++i)
        x[i] = std::clamp(family[i] + sigma * (hi[i] - lo[i]) * gauss(g), lo[i], hi[i]);
    } else if (o.algorithm == Search_algorithm::multistart) {
      // Much of instance space is a plateau at ratio 1 (the online robot is
      // optimal), where a local method cannot start: begin at the best of
      // 64 random samples.
      double start = -1;
      for (int k = 0; k < 64; ++k) {
        for (std::size_t i = 0; i < dim; ++i) sample[i] = lo[i] + (hi[i] - lo[i]) * u(g);
        double v = ratio_of(sample);
        if (v > start) {
          start = v;
          x = sample;
        }
      }
    } else {
      for (std::size_t i = 0; i < dim; ++i) x[i] = lo[i] + (hi[i] - lo[i]) * u(g);
    }
    const unsigned d = static_cast<unsigned>(dim);
    nlopt::opt opt;
    nlopt::opt local(nlopt::LN_BOBYQA, d);
    switch (o.algorithm) {
      case Search_algorithm::multistart: opt = nlopt::opt(nlopt::LN_BOBYQA, d); break;
      case Search_algorithm::crs2: opt = nlopt::opt(nlopt::GN_CRS2_LM, d); break;
      case Search_algorithm::isres: opt = nlopt::opt(nlopt::GN_ISRES, d); break;
      case Search_algorithm::mlsl:
        opt = nlopt::opt(nlopt::G_MLSL_LDS, d);
        local.set_xtol_rel(1e-6);
        local.set_maxeval(static_cast<int>(std::max<std::size_t>(20, o.evaluations / 10)));
        opt.set_local_optimizer(local);
        break;
    }
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    // BOBYQA moves a start that lies within its initial step of a bound (the
    // family's robot 0 is at a = 0): the start itself is evaluated first, and
    // family starts take small steps.
    if (o.start == Search_start::relay_family) ratio_of(x);
    if (o.algorithm == Search_algorithm::multistart)
      opt.set_initial_step(o.start == Search_start::relay_family ? 0.02 : 0.25);
    opt.set_maxeval(static_cast<int>(o.evaluations));
    opt.set_xtol_rel(1e-10);
    opt.set_max_objective(objective, &ratio_of);
    std::unique_lock<std::mutex> seeded;
    if (o.algorithm != Search_algorithm::multistart) {
      seeded = std::unique_lock<std::mutex>(nlopt_seed_lock);
      nlopt::srand(o.seed * 1000003 + t);
    }
    double value = 0;
    try {
      opt.optimize(x, value);
    } catch (const Input_error&) {
      throw;
    } catch (const std::exception&) {  // roundoff-limited or forced stop: the best is kept
    }
  }
  // The reported instance has 15-digit decimals (readable); its ratio is
  // certified for exactly those numbers.
  r.instance = make_instance(best_x);
  for (Robot& rb : r.instance.robots) {
    for (Rational* c : {&rb.position.x, &rb.position.y, &rb.speed}) {
      std::string why;
      parse_rational(to_directed_decimal(*c, 15, true), *c, why);
    }
  }
  r.ratio = competitive_ratio(r.instance);
  // The family's own instance (exact rationals, not a 15-digit image of the
  // parameters) is a candidate too: the better certified one is reported.
  if (fam) {
    Ratio_result at_family = competitive_ratio(fam->instance);
    if (at_family.ratio.lower > r.ratio.ratio.lower) {
      r.instance = fam->instance;
      r.ratio = std::move(at_family);
    }
  }
  r.evaluations = evaluations;
  r.options = o;
  return r;
}

}  // namespace ponyx
