// SPDX-License-Identifier: LGPL-3.0-or-later
// The paper-claims report: computed verdicts, checked.
#include <ponyx/io.hpp>
#include <ponyx/online.hpp>
#include <ponyx/error.hpp>
#include <ponyx/lab/lower_bounds.hpp>
#include <ponyx/lab/paper_claims.hpp>
#include <ponyx/lab/ratio.hpp>
#include <ponyx/lab/relay_family.hpp>

#include "fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace ponyx {
namespace {

TEST(PaperClaims, Theorem44ConstructionAsPrinted) {
  for (int n = 3; n <= 10; ++n) {
    Instance in = theorem44_instance(n);
    ASSERT_EQ(in.robots.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(in.robots[0].speed, 1);                    // v_0 = 1, r_0 the fastest
    for (const Robot& r : in.robots) {
      EXPECT_GE(r.position.x, -1);                        // all in [-1, 3], on line SD
      EXPECT_LE(r.position.x, 3);
      EXPECT_EQ(r.position.x, 4 * r.speed - 1);
    }
    // r_0 alone: (|p_0 S| + 1)/v_0 = 4, the paper's T_on.
    EXPECT_EQ(solve_online(in).delivery_time.lower, 4);
    // The lower bound on T_opt keeps the ratio below the claim.
    Rational claim = 2 - Rational(2, (Integer(1) << n) - 1);
    EXPECT_LT(Rational(4) / delivery_lower_bound(in), claim) << "n = " << n;
  }
}

TEST(PaperClaims, Theorem44ThreeRobotsByHand) {
  // n = 3: r0 at 3 (speed 1), r1 at 17/11 (speed 7/11), r2 at -71/99 (7/99).
  // By hand: r1 reaches S at 17/7 and carries toward D; r0 walks from 3 to
  // meet it at x: 17/7 + 11x/7 = 3 - x, x = 2/9, at time 25/9; r0 then walks
  // 7/9 to D: T = 32/9 (no other chain is faster: r2 is far too slow), so the
  // ratio is 4 / (32/9) = 9/8.
  Instance in = theorem44_instance(3);
  Ratio_result r = competitive_ratio(in, Solve_options{});
  EXPECT_LE(r.optimum.delivery_time.lower, Rational(32, 9));
  EXPECT_GE(r.optimum.delivery_time.upper, Rational(32, 9));
  EXPECT_TRUE(r.ratio.contains(Rational(9, 8)));
  EXPECT_LT(r.ratio.upper - r.ratio.lower, Rational(1, 1000000000));
}

TEST(PaperClaims, Section5GamesAtThePapersParameters) {
  // At the equilibrium the online meeting point balances both adversary
  // branches; the values are the paper's to its printed digits.
  Game_value a = speed_game(1.65, 0.6597);
  EXPECT_NEAR(a.value, 1.0391, 5e-5);
  EXPECT_NEAR(a.ratio_a, a.ratio_b, 1e-6);
  Game_value b = position_game(2.7169, 0.8953);
  EXPECT_NEAR(b.value, 1.04059, 5e-6);
  EXPECT_NEAR(b.ratio_a, b.ratio_b, 1e-6);
  EXPECT_NEAR(b.y, 0, 1e-6);  // on SD, by symmetry (the paper's observation)
  // Closer to v = 1 the speed game is worth more than the paper reports.
  EXPECT_GT(speed_game(1.02, 0.04).value, 1.05);
  EXPECT_THROW(position_game(1.0, 0.5), Input_error);
  EXPECT_THROW(speed_game(0.5, 0.5), Input_error);
}

// The helper game's online side recomputed by a method of its own: the
// message's place P(t) under a plan written out leg by leg, and the first
// time r_v can be there found by bisection (|K - P(t)| <= v t is monotone
// in t when the message moves slower than v); the plans minimised by a
// grid and a compass search instead of Nelder–Mead.
struct Helper_check {
  double v, d, m, qx, qy, opt_a, opt_b, kx, ky;

  // The worse ratio of the plan: r_1 along `walk` (from S), then (helper)
  // the helper, from Q, takes it at the walk's end and carries it along
  // `carry` to D; without the helper r_1 goes on to D.
  double worse(const std::vector<std::array<double, 2>>& walk, bool helper,
               const std::vector<std::array<double, 2>>& carry) const {
    struct Leg {
      double t0, t1, ax, ay, bx, by;
    };
    std::vector<Leg> legs;
    double t = 0, x = 0, y = 0;
    auto go = [&](double bx, double by, double speed) {
      const double t1 = t + std::hypot(bx - x, by - y) / speed;
      legs.push_back({t, t1, x, y, bx, by});
      t = t1, x = bx, y = by;
    };
    for (const auto& p : walk) go(p[0], p[1], 1);
    if (helper) {
      const double h = std::max(t, std::hypot(x - qx, y - qy) / m);
      legs.push_back({t, h, x, y, x, y});
      t = h;
      for (const auto& p : carry) go(p[0], p[1], m);
      go(d, 0, m);
    } else {
      go(d, 0, 1);
    }
    const double arrive = t;
    auto at = [&](double time, double& px, double& py) {
      for (const Leg& l : legs)
        if (time <= l.t1) {
          const double f = l.t1 > l.t0 ? (time - l.t0) / (l.t1 - l.t0) : 1;
          px = l.ax + f * (l.bx - l.ax), py = l.ay + f * (l.by - l.ay);
          return;
        }
      px = d, py = 0;
    };
    auto ratio = [&](double k_y, double opt) {
      auto reach = [&](double time) {
        double px, py;
        at(time, px, py);
        return std::hypot(px - kx, py - k_y) <= v * time;
      };
      double lo = 0, hi = arrive;
      if (!reach(hi)) return arrive / opt;
      for (int i = 0; i < 200; ++i) (reach((lo + hi) / 2) ? hi : lo) = (lo + hi) / 2;
      double px, py;
      at(hi, px, py);
      return std::min(arrive, hi + std::hypot(d - px, py) / v) / opt;
    };
    return std::max(ratio(ky, opt_a), ratio(-ky, opt_b));
  }

  // Compass search from x.
  template <class F>
  static double descend(F f, std::vector<double> x, double step) {
    double value = f(x);
    for (; step > 1e-9; step /= 2)
      for (bool moved = true; moved;) {
        moved = false;
        for (std::size_t i = 0; i < x.size(); ++i)
          for (const double dir : {1.0, -1.0}) {
            std::vector<double> y = x;
            y[i] += dir * step;
            if (const double here = f(y); here < value) value = here, x = y, moved = true;
          }
      }
    return value;
  }

  // min over plans with straight legs via the helper (H from a grid) and
  // r_1's walks alone with two bends.
  double best_plan() const {
    auto via = [&](const std::vector<double>& h) { return worse({{h[0], h[1]}}, true, {}); };
    std::vector<std::pair<double, std::vector<double>>> grid;
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j <= 40; ++j) {
        std::vector<double> h{-0.5 * d + 2 * d * i / 40, -d + 2 * d * j / 40};
        grid.push_back({via(h), h});
      }
    std::sort(grid.begin(), grid.end());
    double best = INFINITY;
    for (int k = 0; k < 5; ++k) best = std::min(best, descend(via, grid[k].second, 0.05 * d));
    auto alone = [&](const std::vector<double>& p) { return worse({{p[0], p[1]}, {p[2], p[3]}}, false, {}); };
    for (const double side : {0.2, -0.2})
      for (const double turn : {0.4, -0.4})
        best = std::min(best, descend(alone, {0.33 * d, side * d, 0.66 * d, (side + turn) * d}, 0.05 * d));
    return best;
  }
};

Helper_check check_of(const Game_value& g) {
  const auto& rv = g.instance_a.robots[1].position;
  return {g.v, to_nearest_double(g.instance_a.destination.x), g.helper_speed, g.helper_x, g.helper_y, g.opt_a, g.opt_b,
          to_nearest_double(rv.x), to_nearest_double(rv.y)};
}

TEST(PaperClaims, ThirdRobotFarAwayLeavesTheorem52sGame) {
  // A slow helper far away: the interception model of the online side must
  // give Theorem 5.2's value (paper: 1.04059), as the meeting-point model does.
  Game_value two = position_game(2.7169, 0.8953);
  Game_value far = helper_position_game(2.7169, 0.8953, 0.05, 0, 1000);
  EXPECT_FALSE(far.helper_used);
  EXPECT_NEAR(far.value, two.value, 1e-7);
  EXPECT_NEAR(far.value, 1.04059, 5e-6);
  EXPECT_NEAR(far.opt_a, two.opt_a, 1e-12);  // the helper is no use to the optimum either
  EXPECT_THROW(helper_position_game(2, 0.8, 2, 0, 0), Input_error);
  EXPECT_THROW(helper_position_game(2, 0.8, 0, 0, 0), Input_error);
  EXPECT_THROW(helper_position_game(2, 0.8, 1, NAN, 0), Input_error);
}

TEST(PaperClaims, ThirdRobotGivesTheAdversaryMore) {
  // The instances data/paper/lowerbound-helper-K{1,2}.json. Reference: an
  // independent Python implementation (its own optima over all 15 chains,
  // its own tau, Nelder–Mead over plans with up to three bends on r_1's walk
  // and two on the helper's carry) found 1.0480369 and no plan below it.
  Game_value g = helper_position_game(2.8826, 0.8655, 1.5944, -0.1796, 0.3206);
  EXPECT_NEAR(g.value, 1.0480369, 2e-7);
  const Helper_check c = check_of(g);
  const double mine = g.helper_used ? c.worse({{g.walk_bend_x, g.walk_bend_y}, {g.x, g.y}}, true, {{g.bend_x, g.bend_y}})
                                    : c.worse({{g.walk_bend_x, g.walk_bend_y}, {g.x, g.y}}, false, {});
  EXPECT_NEAR(mine, g.value, 1e-9);
  EXPECT_NEAR(g.ratio_a, g.ratio_b, 1e-6);  // the plan balances both worlds
  // No plan the other search finds beats the game's value (the value is
  // not overstated by a missed plan of these shapes).
  EXPECT_GE(c.best_plan(), g.value - 1e-7);
  // Above the two-robot game's best (1.04059 at the paper's and at the
  // optimised v, alpha), with the helper known to the online side.
  EXPECT_GT(g.value, optimise_position_game(0).value + 0.007);
}

TEST(PaperClaims, HelperGameSearchIsDeterministic) {
  Game_value a = optimise_helper_position_game(0, 10), b = optimise_helper_position_game(0, 10);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.helper_x, b.helper_x);
  EXPECT_GE(a.value, helper_position_game(2.7169, 0.8953, 0.5 * 2.7169, -0.25 * 1.200648, 0.3 * 1.200648).value - 1e-3);
}

TEST(PaperClaims, ReportVerdicts) {
  Paper_claims_options o;
  o.random_two_robot = 40;
  o.random_n_robot = 10;
  o.worst_case_trials = 1;
  o.game_restarts = 0;
  o.helper_game_evaluations = 20;
  o.algorithm1_per_family = 40;
  o.theorem44_max_n = 6;
  o.worst_case_evaluations = 60;
  o.random_n_robot = 5;
  std::vector<Claim> claims = check_paper_claims(o);
  auto verdict = [&](const std::string& prefix) {
    for (const Claim& c : claims)
      if (c.name.rfind(prefix, 0) == 0) return c.verdict;
    return std::string("missing");
  };
  EXPECT_EQ(verdict("Example 4.2: T_opt"), "agrees");
  EXPECT_EQ(verdict("Example 4.2: handover"), "agrees");
  EXPECT_EQ(verdict("Example 4.2: ratio").rfind("agrees", 0), 0u);
  EXPECT_EQ(verdict("Theorem 4.1: ratio"), "agrees");
  EXPECT_EQ(verdict("Theorem 4.4 construction, n = 5").rfind("disagrees", 0), 0u);
  for (int n = 3; n <= 8; ++n) EXPECT_EQ(verdict("Theorem 4.3: ratio < 2, n = " + std::to_string(n)), "agrees");
  EXPECT_EQ(verdict("Algorithm 1").rfind("disagrees", 0), 0u);
  EXPECT_EQ(verdict("Theorem 5.1: online lower bound"), "agrees");
  EXPECT_EQ(verdict("Theorem 5.2: online lower bound"), "agrees");
  EXPECT_EQ(verdict("Theorem 5.1: the adversary's best").rfind("disagrees", 0), 0u);
  EXPECT_EQ(verdict("Theorem 5.2: the adversary's best"), "agrees");
  EXPECT_EQ(verdict("Theorem 5.2 with a third robot far away"), "agrees");
  EXPECT_NE(verdict("Section 5 with a third robot"), "missing");
  std::string md = paper_claims_markdown(claims, o);
  EXPECT_NE(md.find("| Theorem 4.4 construction, n = 6 |"), std::string::npos);
}

// The committed report's "Theorem 4.4 revisited" table, every cell
// recomputed from the stored instances: each printed interval must enclose
// the certified ratio computed now, each printed bound must be at most the
// exact bound and within 10^-12 of it.
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream in(row);
  std::string cell;
  std::getline(in, cell, '|');
  while (std::getline(in, cell, '|')) {
    const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

Rational number(const std::string& text) {
  Rational q;
  std::string why;
  if (!parse_rational(text, q, why)) ADD_FAILURE() << "not a number: '" << text << "': " << why;
  return q;
}

void expect_encloses(const std::string& cell, const Certified_number& now, const std::string& what) {
  ASSERT_GE(cell.size(), 2u) << what;
  ASSERT_EQ(cell.front(), '[') << what << ": " << cell;
  const auto comma = cell.find(", ");
  const Rational lo = number(cell.substr(1, comma - 1)), hi = number(cell.substr(comma + 2, cell.size() - comma - 3));
  EXPECT_LE(lo, now.lower) << what;
  EXPECT_GE(hi, now.upper) << what;
  EXPECT_LT(hi - lo, Rational(1, 100000000000)) << what;
}

TEST(PaperClaims, Theorem44RevisitedReportIsRecomputed) {
  std::ifstream file(std::string(PONYX_SOURCE_DIR) + "/validation/paper-claims.md");
  ASSERT_TRUE(file) << "validation/paper-claims.md";
  std::string line;
  bool in_section = false;
  int rows = 0;
  while (std::getline(file, line)) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## Theorem 4.4 revisited";
    if (!in_section || line.rfind("| ", 0) != 0 || line.rfind("| n ", 0) == 0) continue;
    const std::vector<std::string> c = cells(line);
    ASSERT_EQ(c.size(), 7u) << line;
    const int n = std::stoi(c[0]);
    const std::string tag = "n = " + std::to_string(n);
    ++rows;
    const Rational claim = 2 - Rational(2, (Integer(1) << n) - 1);
    EXPECT_LE(number(c[1]), claim) << tag;
    EXPECT_LT(claim - number(c[1]), Rational(1, 1000000000000)) << tag;
    if (c[2] != "—") expect_encloses(c[2], competitive_ratio(theorem44_instance(n)).ratio, "printed, " + tag);
    std::optional<Rational> best;
    if (c[3] != "—") {
      const Instance worst =
          parse_instance(test::data_file("paper/online/worst-case-n" + std::to_string(n) + ".json"));
      const Certified_number r = competitive_ratio(worst).ratio;
      expect_encloses(c[3], r, "best found, " + tag);
      best = r.lower;
    }
    const Instance fam = parse_instance(test::data_file("paper/online/relay-family-n" + std::to_string(n) + ".json"));
    std::vector<Rational> speeds;
    for (const Robot& r : fam.robots) speeds.push_back(r.speed);
    EXPECT_EQ(relay_family_instance(speeds).robots.size(), fam.robots.size());
    const Rational bound = 1 / relay_family_schedule(speeds).time;
    EXPECT_LE(number(c[4]), bound) << tag;
    EXPECT_LT(bound - number(c[4]), Rational(1, 1000000000000)) << tag;
    if (c[5] != "—") expect_encloses(c[5], competitive_ratio(fam).ratio, "relay family, " + tag);
    // Which is larger, and by how much (4 significant digits).
    if (best) {
      const double d = Rational(bound - *best).get_d(), printed = std::stod(c[6]);
      EXPECT_EQ(printed > 0, d > 0) << tag;
      EXPECT_NEAR(printed, d, 1e-3 * std::fabs(d) + 1e-15) << tag;
    } else {
      EXPECT_EQ(c[6], "—") << tag;
    }
  }
  EXPECT_GE(rows, 15) << "the table has rows n = 2 .. 16";
}

TEST(PaperClaims, WorstCasesDirectoryIsChecked) {
  Paper_claims_options o;
  o.revisited_max_n = 4;
  o.revisited_exact_max_n = 2;
  o.worst_cases_dir = "/nonexistent/ponyx-worst-cases";
  EXPECT_THROW(theorem44_revisited(o), Input_error);
  const std::string dir = ::testing::TempDir() + "ponyx-worst-cases";
  std::filesystem::create_directories(dir);
  o.worst_cases_dir = dir;
  {
    std::ofstream(dir + "/worst-case-n4.json") << to_json(optimise_relay_family(5).instance);
  }
  try {
    theorem44_revisited(o);
    ADD_FAILURE() << "a 5-robot instance was taken as n = 4's";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("worst-case-n4.json has 5 robots"), std::string::npos) << e.what();
  }
  {
    std::ofstream(dir + "/worst-case-n4.json") << "{\"convergence\": []}";
  }
  try {
    theorem44_revisited(o);
    ADD_FAILURE() << "not an instance";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("worst-case-n4.json"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ponyx
