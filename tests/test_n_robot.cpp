// SPDX-License-Identifier: LGPL-3.0-or-later
// The exact n-robot solver (docs/math.md §4) against independent paths:
//  - n = 2: the certified two-robot solver (docs/math.md §2, a different method);
//  - n = 3..6: exhaustive enumeration of every relay chain, each minimised by
//    NLopt's derivative-free Sbplx on the delivery-time recursion in double
//    from several starts (no barrier, no duality, no branch and bound);
//  - the chain lemma: orders with decreasing speeds never beat the optimum;
//  - degenerate inputs and a public grid-DP peer's reported value.
#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/n_robot.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/two_robot.hpp>
#include <ponyx/lab/validate.hpp>

#include "fixtures.hpp"
#include "solvers/chain_filter.hpp"

#include <gtest/gtest.h>
#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

namespace ponyx {
namespace {

Solve_options with_exact(double gap, std::size_t max_nodes) {
  Solve_options o;
  o.exact.gap = gap;
  o.exact.max_nodes = max_nodes;
  return o;
}

double d(const Rational& q) { return q.get_d(); }

// Points in [0, 100]^2, speeds in [1, 10], two decimals (src/validate.cpp).
Instance random_instance(std::mt19937_64& g, std::size_t n) {
  return ponyx::random_instance(g, n, 0, 10000, 100, 1000);
}

// The delivery time of an ordered chain (any order) through handover points
// x = (M_1, ..., M_{k-1}), in double, straight from the model of docs/math.md §1:
// the next robot walks to M_j, the message waits for it.
double chain_time(const Instance& in, const std::vector<std::size_t>& c, const double* x) {
  auto px = [&](std::size_t j) { return d(in.robots[c[j]].position.x); };
  auto py = [&](std::size_t j) { return d(in.robots[c[j]].position.y); };
  auto v = [&](std::size_t j) { return d(in.robots[c[j]].speed); };
  double cx = d(in.source.x), cy = d(in.source.y);  // where the message is
  double t = std::hypot(px(0) - cx, py(0) - cy) / v(0);
  for (std::size_t j = 1; j < c.size(); ++j) {
    double mx = x[2 * (j - 1)], my = x[2 * (j - 1) + 1];
    t += std::hypot(mx - cx, my - cy) / v(j - 1);
    t = std::max(t, std::hypot(px(j) - mx, py(j) - my) / v(j));
    cx = mx, cy = my;
  }
  return t + std::hypot(d(in.destination.x) - cx, d(in.destination.y) - cy) / v(c.size() - 1);
}

// The unrolled form of docs/math.md §4 (T = max_i f_i, src/n_robot.cpp (*)):
// f_i = |p_{i+1} M_i|/v_{i+1} + sum_{j>i} |M_{j-1} M_j|/v_j, with gradients.
// The test checks it against chain_time before using it.
double piece(const Instance& in, const std::vector<std::size_t>& c, std::size_t i, const double* x,
             double* grad) {
  const std::size_t k = c.size();
  auto P = [&](std::size_t j, int a) {  // M_j, M_0 = S, M_k = D
    if (j == 0) return d(a == 0 ? in.source.x : in.source.y);
    if (j == k) return d(a == 0 ? in.destination.x : in.destination.y);
    return x[2 * (j - 1) + static_cast<std::size_t>(a)];
  };
  auto v = [&](std::size_t j) { return d(in.robots[c[j]].speed); };
  if (grad) std::fill(grad, grad + 2 * (k - 1), 0.0);
  const Point_2& q = in.robots[c[i]].position;
  double zx = P(i, 0) - d(q.x), zy = P(i, 1) - d(q.y), l = std::hypot(zx, zy);
  double f = l / v(i);
  if (grad && i > 0 && l > 0) grad[2 * (i - 1)] += zx / l / v(i), grad[2 * (i - 1) + 1] += zy / l / v(i);
  for (std::size_t j = i + 1; j <= k; ++j) {
    double ax = P(j, 0) - P(j - 1, 0), ay = P(j, 1) - P(j - 1, 1), len = std::hypot(ax, ay);
    f += len / v(j - 1);
    if (!grad || len == 0) continue;
    if (j < k) grad[2 * (j - 1)] += ax / len / v(j - 1), grad[2 * (j - 1) + 1] += ay / len / v(j - 1);
    if (j - 1 >= 1) grad[2 * (j - 2)] -= ax / len / v(j - 1), grad[2 * (j - 2) + 1] -= ay / len / v(j - 1);
  }
  return f;
}

struct Chain_context {
  const Instance* in;
  const std::vector<std::size_t>* c;
  std::size_t i;
};

// Independent minimisation of one chain: Sbplx on the recursion from three
// starts, then NLopt's SLSQP on the epigraph form min t s.t. f_i(M) <= t
// (a sequential quadratic program: no barrier, no duality) from the best.
double minimise_chain(const Instance& in, const std::vector<std::size_t>& c) {
  if (c.size() == 1) return chain_time(in, c, nullptr);
  const unsigned dim = static_cast<unsigned>(2 * (c.size() - 1));
  double best = INFINITY;
  std::vector<double> best_x;
  for (int start = 0; start < 3; ++start) {
    std::vector<double> x(dim);
    for (std::size_t j = 1; j < c.size(); ++j) {
      double f = static_cast<double>(j) / static_cast<double>(c.size());
      const Point_2& p = in.robots[c[j]].position;
      double ax = d(in.source.x) + f * (d(in.destination.x) - d(in.source.x));
      double ay = d(in.source.y) + f * (d(in.destination.y) - d(in.source.y));
      double w = start == 0 ? 0.0 : start == 1 ? 1.0 : 0.5;  // segment SD, robot, between
      x[2 * (j - 1)] = (1 - w) * ax + w * d(p.x);
      x[2 * (j - 1) + 1] = (1 - w) * ay + w * d(p.y);
    }
    nlopt::opt opt(nlopt::LN_SBPLX, dim);
    auto obj = [](unsigned, const double* y, double*, void* data) {
      auto* ctx = static_cast<Chain_context*>(data);
      return chain_time(*ctx->in, *ctx->c, y);
    };
    Chain_context ctx{&in, &c, 0};
    opt.set_min_objective(obj, &ctx);
    opt.set_xtol_abs(1e-10);
    opt.set_maxeval(4000);
    opt.set_initial_step(5.0);
    double f = 0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      f = chain_time(in, c, x.data());
    }
    if (f < best) best = f, best_x = x;
  }
  // SLSQP on (M, t).
  std::vector<double> y = best_x;
  y.push_back(best);
  nlopt::opt sqp(nlopt::LD_SLSQP, dim + 1);
  sqp.set_min_objective(
      [](unsigned n, const double* z, double* g, void*) {
        if (g) std::fill(g, g + n, 0.0), g[n - 1] = 1;
        return z[n - 1];
      },
      nullptr);
  std::vector<Chain_context> ctxs;
  for (std::size_t i = 0; i < c.size(); ++i) ctxs.push_back({&in, &c, i});
  for (Chain_context& ctx : ctxs)
    sqp.add_inequality_constraint(
        [](unsigned n, const double* z, double* g, void* data) {
          auto* cx = static_cast<Chain_context*>(data);
          double f = piece(*cx->in, *cx->c, cx->i, z, g);
          if (g) g[n - 1] = -1;
          return f - z[n - 1];
        },
        &ctx, 1e-13);
  sqp.set_xtol_rel(1e-14);
  sqp.set_maxeval(2000);
  try {
    double t = 0;
    sqp.optimize(y, t);
  } catch (const std::exception&) {
  }
  return std::min(best, chain_time(in, c, y.data()));  // an achieved schedule either way
}

// Every chain with strictly increasing speeds (docs/math.md §1), by subset.
double enumerate_chains(const Instance& in) {
  std::vector<std::size_t> order(in.robots.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return in.robots[a].speed < in.robots[b].speed; });
  double best = INFINITY;
  for (unsigned mask = 1; mask < (1u << order.size()); ++mask) {
    std::vector<std::size_t> c;
    bool increasing = true;
    for (std::size_t i = 0; i < order.size(); ++i)
      if (mask & (1u << i)) {
        if (!c.empty() && !(in.robots[c.back()].speed < in.robots[order[i]].speed)) increasing = false;
        c.push_back(order[i]);
      }
    if (increasing) best = std::min(best, minimise_chain(in, c));
  }
  return best;
}

TEST(NRobot, UnrolledPiecesEqualTheRecursion) {
  std::mt19937_64 g(1);
  std::uniform_real_distribution<double> u(-20, 120);
  for (int trial = 0; trial < 200; ++trial) {
    Instance in = random_instance(g, 4);
    std::vector<std::size_t> c{0, 1, 2, 3};  // any order: the identity needs none
    std::vector<double> x(6);
    for (double& xi : x) xi = u(g);
    double T = 0;
    for (std::size_t i = 0; i < 4; ++i) T = std::max(T, piece(in, c, i, x.data(), nullptr));
    EXPECT_NEAR(T, chain_time(in, c, x.data()), 1e-12 * T);
  }
}

TEST(NRobot, TwoRobotsAgreeWithTheTwoRobotSolver) {
  std::mt19937_64 g(20261214);
  Solve_options quick{};
  for (int trial = 0; trial < 200; ++trial) {
    Instance in = random_instance(g, 2);
    if (trial % 4 == 0) in.robots[0].position = in.source;  // a = 0 too
    if (in.robots[0].speed == in.robots[1].speed) continue;
    Result two = solve_two_robot(in, quick);
    Result ex = solve_exact(in, quick);
    ASSERT_TRUE(ex.relative_gap);
    EXPECT_LE(*ex.relative_gap, 1e-9) << trial << to_json(in, -1);
    // Both are certified: the enclosures overlap, and they agree to 1e-12.
    EXPECT_LE(ex.delivery_time.lower, two.delivery_time.upper) << trial;
    EXPECT_LE(two.delivery_time.lower, ex.delivery_time.upper) << trial;
    EXPECT_LE(d(ex.delivery_time.upper - two.delivery_time.lower), 1e-12 * d(two.delivery_time.lower))
        << trial;
    EXPECT_EQ(ex.chain.size(), two.chain.size()) << trial;
  }
}

TEST(NRobot, ThreeToSixRobotsAgreeWithExhaustiveChainEnumeration) {
  std::mt19937_64 g(7);
  Solve_options quick{};
  int multi = 0;
  for (std::size_t n = 3; n <= 6; ++n)
    for (int trial = 0; trial < (n <= 4 ? 12 : 5); ++trial) {
      Instance in = random_instance(g, n);
      Result ex = solve_exact(in, quick);
      double ref = enumerate_chains(in);  // an achieved schedule: >= T_opt
      double lo = d(ex.delivery_time.lower), hi = d(ex.delivery_time.upper);
      EXPECT_LE(lo, ref * (1 + 1e-12)) << n << "/" << trial;   // lower bound is sound
      EXPECT_LE(hi, ref * (1 + 1e-9)) << n << "/" << trial;    // optimal among all chains
      EXPECT_GE(hi, ref * (1 - 1e-9)) << n << "/" << trial;    // the paths agree
      EXPECT_LE(*ex.relative_gap, 1e-9);
      multi += ex.chain.size() >= 3;
    }
  EXPECT_GE(multi, 3);  // the sample exercises chains of three or more carriers
}

TEST(NRobot, ReturnedScheduleAchievesTheUpperBound) {
  std::mt19937_64 g(99);
  for (int trial = 0; trial < 20; ++trial) {
    Instance in = random_instance(g, 5);
    Exact_stats st;
    Result ex = solve_exact(in, Solve_options{}, &st);
    std::vector<std::size_t> chain;
    std::vector<double> x;
    for (const std::string& id : ex.chain)
      for (std::size_t i = 0; i < in.robots.size(); ++i)
        if (in.robots[i].id == id) chain.push_back(i);
    for (const Handover& h : ex.handovers) {
      ASSERT_TRUE(h.x.exact && h.y.exact);
      x.push_back(d(h.x.lower));
      x.push_back(d(h.y.lower));
    }
    double T = chain_time(in, chain, x.data());
    EXPECT_NEAR(T, ex.delivery_time.value, 1e-9 * T);
    // Handover times increase along the chain and stay below T.
    for (std::size_t j = 1; j < ex.handovers.size(); ++j)
      EXPECT_LE(ex.handovers[j - 1].time.lower, ex.handovers[j].time.upper);
    EXPECT_GE(st.chains_solved + st.pruned_cheaply, in.robots.size());  // each root: solved or bounded cheaply
  }
}

TEST(NRobot, ChainLemmaNoOrderWithDecreasingSpeedsWins) {
  std::mt19937_64 g(31);
  for (int trial = 0; trial < 12; ++trial) {
    Instance in = random_instance(g, 3);
    double lo = d(solve_exact(in, Solve_options{}).delivery_time.lower);
    std::vector<std::size_t> p{0, 1, 2};
    do {  // every ordered chain of 2 or 3 distinct robots, increasing speed or not
      for (std::size_t k = 2; k <= 3; ++k) {
        std::vector<std::size_t> c(p.begin(), p.begin() + static_cast<long>(k));
        EXPECT_GE(minimise_chain(in, c), lo * (1 - 1e-12)) << trial;
      }
    } while (std::next_permutation(p.begin(), p.end()));
  }
}

TEST(NRobot, PublicPeerValueIsBeaten) {
  // A public grid-sampled dynamic program reports 13.1487 for this instance.
  Instance in;
  in.source = {8, 40};
  in.destination = {80, 65};
  in.robots = {{"a", {10, 20}, 5}, {"b", {30, 55}, 6}, {"c", {45, 36}, 7},
               {"d", {45, 57}, Rational(15, 2)}, {"e", {66, 67}, 9}};
  Result r = solve_exact(in);
  EXPECT_LT(r.delivery_time.upper, Rational(131487, 10000));
  EXPECT_LE(*r.relative_gap, 1e-9);
  EXPECT_TRUE(r.certified);
  // The enumeration finds the same optimum independently.
  EXPECT_NEAR(enumerate_chains(in), r.delivery_time.value, 1e-9 * r.delivery_time.value);
}

TEST(NRobot, DegenerateInputs) {
  Solve_options quick{};
  Instance base;
  base.source = {0, 0};
  base.destination = {10, 0};
  base.robots = {{"slow", {0, 0}, 1}, {"mid", {3, 4}, 2}, {"fast", {10, 10}, 4}};
  auto exact = [&](const Instance& in) { return solve_exact(in, quick); };
  auto matches_enumeration = [&](const Instance& in) {
    Result r = exact(in);
    EXPECT_NEAR(d(r.delivery_time.upper), enumerate_chains(in), 1e-9 * d(r.delivery_time.upper)) << to_json(in);
    EXPECT_LE(*r.relative_gap, 1e-9);
    return r;
  };
  matches_enumeration(base);  // a robot at S
  {
    Instance in = base;  // a robot at D
    in.robots[2].position = in.destination;
    matches_enumeration(in);
  }
  {
    Instance in = base;  // coincident robots
    in.robots[1].position = in.robots[2].position;
    matches_enumeration(in);
  }
  {
    Instance in = base;  // all at S: the fastest walks S -> D
    for (Robot& r : in.robots) r.position = in.source;
    Result r = exact(in);
    EXPECT_EQ(r.delivery_time.lower, Rational(5, 2));
    EXPECT_EQ(r.delivery_time.upper, Rational(5, 2));
    EXPECT_EQ(r.chain, std::vector<std::string>{"fast"});
  }
  {
    Instance in = base;  // equal speeds never hand over: the best solo walk
    for (Robot& r : in.robots) r.speed = 2;
    Result r = exact(in);
    EXPECT_EQ(r.chain.size(), 1u);
    EXPECT_EQ(r.delivery_time.lower, 5);  // slow, at S, walks (0 + 10)/2
  }
  {
    Instance in = base;  // S = D
    in.destination = in.source;
    EXPECT_EQ(exact(in).delivery_time.upper, 0);
  }
  {
    Instance in = base;  // a useless robot changes nothing
    Result before = exact(in);
    in.robots.push_back({"far", {1000, 1000}, Rational(1, 2)});
    Result after = exact(in);
    EXPECT_EQ(before.chain, after.chain);
    EXPECT_NEAR(before.delivery_time.value, after.delivery_time.value, 1e-12);
  }
  {
    Instance in = base;  // the node budget is a clear error, not a hang
    EXPECT_THROW(solve_exact(in, with_exact(1e-9, 1)), Budget_error);
    EXPECT_THROW(solve_exact(in, with_exact(0, 10)), Input_error);
  }
}

TEST(NRobot, LargeMagnitudesAndTinyScales) {
  Solve_options quick{};
  std::mt19937_64 g(5);
  Instance in = random_instance(g, 4);
  Result ref = solve_exact(in, quick);
  for (Rational scale : {Rational("1000000000000000000000000000000"),
                         Rational(Rational(1, 1000000000) / 1000000000)}) {
    Instance s = in;
    auto sc = [&](Point_2& p) { p.x *= scale, p.y *= scale; };
    sc(s.source);
    sc(s.destination);
    for (Robot& r : s.robots) sc(r.position);
    Result r = solve_exact(s, quick);
    EXPECT_EQ(r.chain, ref.chain);
    EXPECT_NEAR(d(r.delivery_time.upper / scale), ref.delivery_time.value, 1e-12 * ref.delivery_time.value);
    EXPECT_LE(*r.relative_gap, 1e-9);
  }
}

// Delivery times far below the double range (the time scale of the
// filter's frame not a normal double, or its bounds subnormal): the filter
// leaves them to the full solve. The relay r0 -> r2 is optimal; the
// filter had proved r2 alone a lower bound of 3.2e-325, above the relay's
// schedule (3.1e-325), and given a gap of 0.046 at 3e-323 (found by an
// adversarial review against the dense solver).
TEST(NRobot, TimesBelowTheDoubleRangeKeepTheirProof) {
  // |SD| = 10^-e, robots 10^-(e+1) from S, speeds 10^p and 5·10^p
  for (const auto& [e, p] : {std::pair{24L, 300L}, {149L, 173L}, {199L, 200L}}) {  // T ~ 3e-325, 3e-323, 3e-400
    const Rational unit = decimal_rational(1, -e - 1), v = decimal_rational(1, p);
    Instance in{{0, 0}, {10 * unit, 0}, {}};
    in.robots.push_back({"r0", {0, unit}, v});
    in.robots.push_back({"r2", {6 * unit, -unit}, 5 * v});
    const Result r = solve_exact(in, {});
    const Chain_bound relay = solve_chain(in, {0, 1});
    EXPECT_LE(r.delivery_time.lower, relay.upper) << e;
    EXPECT_LE(relay.lower, r.delivery_time.upper) << e;
    EXPECT_EQ(r.chain, (std::vector<std::string>{"r0", "r2"})) << e;
    EXPECT_LE(*r.relative_gap, 1e-18) << e;
  }
}

// Gaps below what long double proves (about 1e-19): the chains that decide
// the result are refined and certified again in MPFR (docs/math.md §4.1,
// "Precision"). References: (1) the relay family lies on a line, where the
// optimum of a chain is the schedule in which every robot runs head-on to
// the message and takes it where they meet (projecting any schedule onto
// the line shortens no leg; on the line the meeting front is the farthest
// the message can be at any time), an exact rational by the closed form
// below; (2) the two-robot solver of docs/math.md §2 (Cartesian ovals, a
// different method) at 128 bits; (3) Example 4.2's T = 3 - 1.41421356...698
// (the instance's own 30-digit root of 2).
TEST(NRobot, GapBelowLongDoubleIsMet) {
  for (int n : {5, 8}) {
    const Instance in = parse_instance(test::data_file("paper/online/relay-family-n" + std::to_string(n) + ".json"));
    Solve_options o = with_exact(1e-40, 100000);
    o.bits = 160;
    const Result r = solve_exact(in, o);
    ASSERT_EQ(r.chain.size(), static_cast<std::size_t>(n));
    // every robot carries, in order of speed, on the x axis (y = 0)
    Rational x = in.source.x, h = abs(in.robots[0].position.x - x) / in.robots[0].speed;
    for (int j = 1; j < n; ++j) {
      const Rational &v = in.robots[j - 1].speed, &w = in.robots[j].speed, &p = in.robots[j].position.x;
      const Rational m = (p / w - h + x / v) / (1 / v + 1 / w);  // h + (m - x)/v = (p - m)/w
      h += (m - x) / v;
      x = m;
    }
    const Rational T = h + (in.destination.x - x) / in.robots[n - 1].speed;
    EXPECT_TRUE(r.delivery_time.lower <= T && T <= r.delivery_time.upper) << n;
    ASSERT_TRUE(r.relative_gap);
    EXPECT_LE(*r.relative_gap, 1e-40) << n;
    EXPECT_LE(d(r.delivery_time.upper - r.delivery_time.lower), 1e-40 * d(T)) << n;
  }
  {
    const Instance in = parse_instance(test::data_file("instances/example-4-2.json"));
    Solve_options o = with_exact(1e-60, 1000);
    o.bits = 256;
    const Result r = solve_exact(in, o);
    Rational root2;
    std::string why;
    ASSERT_TRUE(parse_rational("1.414213562373095048801688724209698", root2, why)) << why;
    const Rational T = 3 - root2;
    EXPECT_TRUE(r.delivery_time.lower <= T && T <= r.delivery_time.upper);
    EXPECT_LE(*r.relative_gap, 1e-60);
  }
  std::mt19937_64 g(20261224);
  int met = 0, tried = 0;
  Solve_options two_o{};
  two_o.bits = 128;
  Solve_options exact_o = with_exact(1e-30, 100000);
  exact_o.bits = 128;
  for (int trial = 0; trial < 100; ++trial) {
    Instance in = random_instance(g, 2);
    if (in.robots[0].speed == in.robots[1].speed) continue;
    const Result two = solve_two_robot(in, two_o);
    const Result ex = solve_exact(in, exact_o);
    ++tried;
    EXPECT_LE(ex.delivery_time.lower, two.delivery_time.upper) << trial << to_json(in, -1);
    EXPECT_LE(two.delivery_time.lower, ex.delivery_time.upper) << trial << to_json(in, -1);
    met += *ex.relative_gap <= 1e-30;
  }
  EXPECT_GE(met, tried * 95 / 100) << met << " of " << tried;
  // The chain solver's own option: 300 bits on random four-robot chains.
  for (int trial = 0; trial < 10; ++trial) {
    const Instance in = random_instance(g, 4);
    std::vector<std::size_t> order{0, 1, 2, 3};
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return in.robots[a].speed < in.robots[b].speed; });
    if (in.robots[order[0]].speed == in.robots[order[1]].speed || in.robots[order[1]].speed == in.robots[order[2]].speed ||
        in.robots[order[2]].speed == in.robots[order[3]].speed)
      continue;
    const Chain_bound plain = solve_chain(in, order);
    Chain_options precise;
    precise.precision = 300;
    const Chain_bound fine = solve_chain(in, order, precise);
    EXPECT_TRUE(fine.lower <= plain.upper && plain.lower <= fine.upper) << trial;
    EXPECT_LE(d((fine.upper - fine.lower) / fine.upper), 1e-85) << trial;
    EXPECT_TRUE(schedule_time(in, order, fine.points).contains(fine.upper) ||
                schedule_time(in, order, fine.points).upper <= fine.upper);
  }
}

// Instances from an adversarial review (data/validation/adversarial). Each
// must meet the gap; the far-offset and beyond-double-range cases must
// agree with their exactly translated or scaled originals (a time scales
// exactly with lengths: T(c x) = c T(x)), which are ordinary instances.
TEST(NRobot, AdversarialInstances) {
  auto load = [](const std::string& name) {
    return parse_instance(test::data_file("validation/adversarial/" + name + ".json"));
  };
  auto overlap = [](const Result& a, const Rational& scale, const Result& b) {
    return a.delivery_time.lower <= b.delivery_time.upper * scale && b.delivery_time.lower * scale <= a.delivery_time.upper;
  };
  {  // S far from the origin: the same as the instance translated to S = 0
    const Instance far = load("far-offset");
    Instance near = far;
    for (Point_2* p : {&near.source, &near.destination}) *p = {p->x - far.source.x, p->y - far.source.y};
    for (Robot& r : near.robots) r.position = {r.position.x - far.source.x, r.position.y - far.source.y};
    const Result a = solve_exact(far), b = solve_exact(near);
    EXPECT_LE(*a.relative_gap, 1e-9);
    EXPECT_EQ(a.chain.size(), 3u);
    EXPECT_TRUE(overlap(a, 1, b));
  }
  {  // lengths x 10^310: times beyond the double range keep the search's order
    const Instance base = parse_instance(test::data_file("paper/online/relay-family-n4.json"));
    Instance big = base;
    Rational c;
    mpz_ui_pow_ui(c.get_num_mpz_t(), 10, 310);
    for (Point_2* p : {&big.source, &big.destination}) *p = {p->x * c, p->y * c};
    for (Robot& r : big.robots) r.position = {r.position.x * c, r.position.y * c};
    const Result a = solve_exact(big), b = solve_exact(base);
    EXPECT_LE(*a.relative_gap, 1e-9);
    EXPECT_EQ(a.chain.size(), 4u);
    EXPECT_TRUE(overlap(a, c, b));
  }
  {  // a fast robot at 10^200: its chain's cheap bound is kept
    const Result a = solve_exact(load("far-fast-robot"));
    EXPECT_LE(*a.relative_gap, 1e-9);
  }
  {  // twelve robots at S: T = |SD|/12 exactly, settled by the floor bound
    Solve_options o = with_exact(1e-60, 200);  // a budget the search once needed thousands of nodes beyond
    const Result a = solve_exact(load("twelve-at-source"), o);
    EXPECT_LE(a.delivery_time.lower, Rational(1, 12));
    EXPECT_GE(a.delivery_time.upper, Rational(1, 12));
    EXPECT_LE(*a.relative_gap, 1e-60);
  }
}

TEST(NRobot, ChainSolverBoundsAndSchedule) {
  std::mt19937_64 g(11);
  Instance in = random_instance(g, 4);
  std::vector<std::size_t> order{0, 1, 2, 3};
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return in.robots[a].speed < in.robots[b].speed; });
  Chain_bound b = solve_chain(in, order);
  EXPECT_LE(b.lower, b.upper);
  EXPECT_LE(d(b.upper - b.lower), 1e-12 * d(b.upper));
  Certified_number T = schedule_time(in, order, b.points);
  EXPECT_TRUE(T.contains(b.upper) || T.upper <= b.upper);
  EXPECT_NEAR(d(b.upper), minimise_chain(in, order), 1e-9 * d(b.upper));
  // A prefix bound (last leg at a faster speed) is below the chain's value.
  Chain_bound relaxed = solve_chain(in, order, {in.robots[order[3]].speed * 2});
  EXPECT_LT(relaxed.upper, b.lower);
  std::reverse(order.begin(), order.end());
  EXPECT_THROW(solve_chain(in, order), Input_error);
}

// The filter (docs/math.md §4.1: the banded barrier in double, certified in
// double intervals) against the full chain solve (long-double polish,
// rational certificate) and the independent minimisation: both intervals
// are proofs, so they must overlap, and the filter's is ~1e-11 wide.
TEST(NRobot, FilterBracketsTheFullSolveAndTheReference) {
  std::mt19937_64 g(41);
  int declined = 0, compared = 0, agreed = 0, referenced = 0, tight = 0;
  for (int trial = 0; trial < 240; ++trial) {
    Instance in = random_instance(g, 3 + static_cast<std::size_t>(trial % 6));
    if (trial % 4 == 3)  // wide scales: lengths by 10^5, speeds by 10^-4, one robot 10^5 times faster
      for (Robot& r : in.robots) {
        r.position = {r.position.x * 100000, r.position.y * 100000};
        r.speed = r.speed / 10000;
      }
    if (trial % 4 == 3) {
      in.source = {in.source.x * 100000, in.source.y * 100000};
      in.destination = {in.destination.x * 100000, in.destination.y * 100000};
      in.robots.back().speed *= 100000;
    }
    std::vector<std::size_t> order(in.robots.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), g);
    order.resize(2 + g() % (order.size() - 1));
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return in.robots[a].speed < in.robots[b].speed; });
    order.erase(std::unique(order.begin(), order.end(),
                            [&](std::size_t a, std::size_t b) { return in.robots[a].speed == in.robots[b].speed; }),
                order.end());
    if (order.size() < 2) continue;
    Rational v_max = 0;
    for (const Robot& r : in.robots) v_max = std::max(v_max, r.speed);
    const Rational last_leg = trial % 3 == 0 && v_max > in.robots[order.back()].speed ? v_max : Rational(0);
    const std::optional<Chain_bound> f = internal::filtered_chain(in, order, last_leg);
    if (!f) {
      ++declined;
      continue;
    }
    ++compared;
    const Chain_bound full = solve_chain(in, order, {last_leg});
    EXPECT_LE(f->lower, full.upper) << trial;
    EXPECT_LE(full.lower, f->upper) << trial;
    tight += d(f->upper - f->lower) <= 1e-10 * d(f->upper);

    if (last_leg == 0) {
      // its points are a schedule of that time; the reference's schedule
      // (a local search: on chains with robots that carry nothing it can
      // stop short) is never below the lower bound, and mostly at the optimum
      EXPECT_LE(schedule_time(in, order, f->points).lower, f->upper) << trial;
      const double ref = minimise_chain(in, order);
      EXPECT_LE(d(f->lower), ref * (1 + 1e-12)) << trial;
      agreed += std::abs(ref - d(f->upper)) <= 1e-8 * ref;
      ++referenced;
    }
  }
  std::cerr << "filter: " << compared << " chains certified (" << tight << " to 1e-10), " << declined
            << " left to the full solve; " << agreed << " of " << referenced << " at the reference's value\n";
  // degenerate optima (robots that carry nothing, legs of length 0: about
  // one random chain in five) get wider filter bounds
  EXPECT_LE(declined, 2);
  EXPECT_GE(tight, compared * 7 / 10);
  EXPECT_GE(agreed, referenced * 8 / 10);
}

// The search's statistics say how its bounds were proved: most chains by
// the filter, a few again in full at the end (docs/math.md §4.1).
TEST(NRobot, StatisticsCountTheFilter) {
  std::mt19937_64 g(3);
  Exact_stats st;
  Result r;
  for (int tries = 0; tries < 50 && r.chain.size() < 2; ++tries) r = solve_exact(random_instance(g, 8), {}, &st);
  ASSERT_GE(r.chain.size(), 2u);  // a relay: chains of two or more robots were bounded
  EXPECT_GE(st.chains_filtered, 1u);
  EXPECT_LE(st.chains_filtered, st.chains_solved);
  EXPECT_GE(st.chains_recertified, 1u);
  std::size_t shown = 0;
  for (const auto& [key, value] : r.statistics)
    shown += (key == "chains_filtered" && value == st.chains_filtered) +
             (key == "chains_recertified" && value == st.chains_recertified);
  EXPECT_EQ(shown, 2u);
}

TEST(NRobot, AutoUsesExactForThreeOrMoreRobots) {
  std::mt19937_64 g(3);
  Instance in = random_instance(g, 3);
  Result r = solve(in, Method::automatic, Solve_options{});
  EXPECT_EQ(r.method, "exact");
  EXPECT_TRUE(r.certified);
}

// Every robot at S (legs of length 0, where a chain's own certificate is
// loose): the interval still meets the target gap, since every delivery
// takes >= min_i |p_i S|/v_i + |SD|/v_max = |SD|/v_max here, and the
// optimum is the fastest robot alone, |SD|/v_max.
TEST(NRobot, RobotsAtTheSourceMeetTheGap) {
  std::mt19937_64 g(12);
  for (int trial = 0; trial < 15; ++trial) {
    Instance in{{0, 0}, {1, 0}, {}};
    Rational vmax = 0;
    for (int i = 0, n = 3 + static_cast<int>(g() % 6); i < n; ++i) {
      Rational v(static_cast<long>(10 + g() % 90), 10);
      v.canonicalize();
      vmax = std::max(vmax, v);
      in.robots.push_back({"r" + std::to_string(i), {0, 0}, v});
    }
    const Result r = solve_exact(in, Solve_options{});
    EXPECT_LE(*r.relative_gap, 1e-9) << trial;
    EXPECT_LE(r.delivery_time.lower, 1 / vmax);
    EXPECT_GE(r.delivery_time.upper, 1 / vmax);
  }
}

// A fleet of 5 robots near S and D (the answer: the exact optimum of those
// five, which the exhaustive enumeration above checks on such instances)
// and 20 000 robots of the slowest speed at distance >= 1000, which cannot
// take part: the fleet's answer is the five's, and the far robots are
// bounded without a chain solve (the roots' |p_i S|/v_i + |SD|/v_max).
TEST(NRobot, FarRobotsOfALargeFleetCostNoChainSolve) {
  std::mt19937_64 g(8);
  for (int trial = 0; trial < 3; ++trial) {
    const Instance near = random_instance(g, 5);
    Instance fleet = near;
    Rational slowest = near.robots[0].speed;
    for (const Robot& r : near.robots) slowest = std::min(slowest, r.speed);
    for (int i = 0; i < 20000; ++i) {
      const double angle = 2 * M_PI * static_cast<double>(g() % 100000) / 100000;
      fleet.robots.push_back({"far" + std::to_string(i),
                              {Rational(static_cast<long>(std::lround(1500 * std::cos(angle)))),
                               Rational(static_cast<long>(std::lround(1500 * std::sin(angle))))},
                              slowest});
    }
    Exact_stats st;
    const Result a = solve_exact(near, Solve_options{});
    const Result b = solve_exact(fleet, Solve_options{}, &st);
    EXPECT_EQ(a.chain, b.chain) << trial;
    EXPECT_EQ(a.delivery_time.lower, b.delivery_time.lower) << trial;
    EXPECT_EQ(a.delivery_time.upper, b.delivery_time.upper) << trial;
    EXPECT_GE(st.pruned_cheaply, 20000u);
    EXPECT_LT(st.chains_solved, 200u);
  }
}

}  // namespace
}  // namespace ponyx

namespace ponyx {
namespace {

// Anytime answers (Exact_options::anytime): a search stopped by its node
// budget returns an interval that holds the optimum the full search
// certifies, with status budget, and a schedule that achieves its upper end.
TEST(NRobot, AnytimeIntervalHoldsTheOptimum) {
  const Instance in = parse_instance(test::data_file("paper/online/relay-family-n6.json"));
  const Result full = solve_exact(in, Solve_options{});
  Solve_options o;
  o.exact.anytime = true;
  std::size_t calls = 0, last_nodes = 0;
  Rational last_lower, last_upper;
  o.exact.progress = [&](const Rational& lower, const Rational& upper, std::size_t nodes) {
    EXPECT_LE(lower, upper);
    EXPECT_GE(nodes, last_nodes);
    ++calls, last_nodes = nodes, last_lower = lower, last_upper = upper;
  };
  bool some_budget = false;
  for (const std::size_t budget : {1, 2, 4, 8, 1000}) {
    o.exact.max_nodes = budget;
    calls = last_nodes = 0;
    Exact_stats st;
    const Result r = solve_exact(in, o, &st);
    EXPECT_LE(r.delivery_time.lower, full.delivery_time.lower) << budget;
    EXPECT_GE(r.delivery_time.upper, full.delivery_time.lower) << budget;
    EXPECT_LE(st.nodes, budget);
    EXPECT_EQ(r.status, r.delivery_time.upper - r.delivery_time.lower <= r.delivery_time.upper * exact_rational(o.exact.gap)
                            ? "optimal" : "budget");
    some_budget |= r.status == "budget";
    if (budget == 1000) {
      EXPECT_EQ(r.status, "optimal");
    }
    // the schedule returned achieves the upper end
    std::vector<std::size_t> chain;
    std::vector<double> x;
    for (const std::string& id : r.chain)
      for (std::size_t i = 0; i < in.robots.size(); ++i)
        if (in.robots[i].id == id) chain.push_back(i);
    for (const Handover& h : r.handovers) x.push_back(d(h.x.lower)), x.push_back(d(h.y.lower));
    EXPECT_NEAR(chain_time(in, chain, x.data()), d(r.delivery_time.upper), 1e-12);
    // progress: called, its last interval the answer's (which is rounded outward)
    EXPECT_GT(calls, 0u);
    EXPECT_LE(r.delivery_time.lower, last_lower);
    EXPECT_LE(last_upper, r.delivery_time.upper);
  }
  EXPECT_TRUE(some_budget);
  // Without anytime the budget is an error, as before.
  Solve_options strict;
  strict.exact.max_nodes = 2;
  EXPECT_THROW(solve_exact(in, strict), Budget_error);
  // A deadline already past: no schedule yet, so no interval either.
  o.exact.max_nodes = 1000;
  o.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  EXPECT_THROW(solve_exact(in, o), Deadline_error);
}

}  // namespace
}  // namespace ponyx

namespace ponyx {
namespace {

// Exact_options::threads: the children of a node solved on two threads
// give the same result, byte for byte, as one thread (also when a budget
// stops the search).
TEST(NRobot, TwoThreadsGiveTheSameResult) {
  std::vector<Instance> cases{parse_instance(test::data_file("paper/online/relay-family-n6.json")),
                              parse_instance(test::data_file("paper/online/worst-case-n5.json"))};
  std::mt19937_64 g(7);
  for (int i = 0; i < 4; ++i) cases.push_back(random_instance(g, 7));
  for (const Instance& in : cases)
    for (const std::size_t budget : {std::size_t{3}, std::size_t{1000000}}) {
      Solve_options one, two;
      one.exact.anytime = two.exact.anytime = true;
      one.exact.max_nodes = two.exact.max_nodes = budget;
      two.exact.threads = 2;
      EXPECT_EQ(to_json(solve_exact(in, one)), to_json(solve_exact(in, two))) << budget;
    }
}

}  // namespace
}  // namespace ponyx
