// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/lab/float_solvers.hpp>
#include <ponyx/lab/lower_bounds.hpp>
#include <ponyx/online.hpp>
#include <ponyx/lab/paper_claims.hpp>
#include <ponyx/lab/ratio.hpp>
#include <ponyx/lab/relay_family.hpp>
#include <ponyx/io.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/lab/validate.hpp>

#include "core/interval.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace ponyx {

Rational delivery_lower_bound(const Instance& in) {
  using internal::Interval;
  const mpfr_prec_t prec = 128;
  Rational vmax = in.robots.at(0).speed;
  for (const Robot& r : in.robots) vmax = std::max(vmax, r.speed);
  Interval first(prec);
  bool have = false;
  for (const Robot& r : in.robots) {
    Interval t = sqrt_nonneg(Interval(squared_distance(r.position, in.source), prec)) / Interval(r.speed, prec);
    first = have ? min(first, t) : t;
    have = true;
  }
  Interval lb = first + sqrt_nonneg(Interval(squared_distance(in.source, in.destination), prec)) /
                            Interval(vmax, prec);
  return lb.lower();
}

Instance theorem44_instance(int n) {
  Instance in{{0, 0}, {1, 0}, {}};
  Rational v = 1;
  for (int i = 0; i < n; ++i) {
    in.robots.push_back({"r" + std::to_string(i), {4 * v - 1, 0}, v});
    Integer two_i2 = Integer(1) << (i + 2), two_n1 = Integer(1) << (n + 1), two_i1 = Integer(1) << (i + 1);
    v *= 1 - Rational(two_i2, two_n1 - two_i1 - 3);
    v.canonicalize();
  }
  return in;
}

namespace {
std::string num(double x, int digits = 10) {
  std::ostringstream o;
  o.precision(digits);
  o << x;
  return o.str();
}
}  // namespace

std::vector<Claim> check_paper_claims(const Paper_claims_options& o) {
  std::vector<Claim> claims;
  const double sup = (5 + 4 * std::sqrt(2.0)) / 7;
  const Rational sup_hi(Integer("15224077499274833"), Integer("10000000000000000"));  // > (5+4√2)/7
  // Example 4.2 (√2 to 30 digits in the input).
  {
    Rational r2;
    std::string why;
    parse_rational("1.414213562373095048801688724209698", r2, why);
    Instance in{{0, 0}, {1, 0}, {{"slow", {0, 0}, r2 - 1}, {"fast", {r2, 0}, 1}}};
    Ratio_result r = competitive_ratio(in);
    const auto& T = r.optimum.delivery_time;
    claims.push_back({"Example 4.2: T_opt", "3 - sqrt 2 = 1.5857864376", num(T.value, 17),
                      std::fabs(T.value - (3 - std::sqrt(2.0))) < 1e-15 ? "agrees" : "disagrees"});
    claims.push_back({"Example 4.2: handover", "(sqrt 2 - 1, 0)",
                      "(" + num(r.optimum.handovers.at(0).x.value, 17) + ", " +
                          (r.optimum.handovers.at(0).y.exact ? std::string("0 exactly") : num(r.optimum.handovers[0].y.value)) + ")",
                      std::fabs(r.optimum.handovers[0].x.value - (std::sqrt(2.0) - 1)) < 1e-15 ? "agrees" : "disagrees"});
    claims.push_back({"Example 4.2: ratio", "(5 + 4 sqrt 2)/7 = " + num(sup),
                      "[" + to_exact_string(r.ratio.lower) + ", " + to_exact_string(r.ratio.upper) + "]",
                      std::fabs(r.ratio.value - sup) < 1e-15 ? "agrees (up to the input rounding of sqrt 2)" : "disagrees"});
  }
  // Theorem 4.1: the two-robot supremum, on random instances and by search.
  {
    std::size_t exceeded = 0;
    double worst = 0;
    for (const Instance& in : make_family("uniform", o.random_two_robot, o.seed)) {
      if (in.source == in.destination) continue;
      Ratio_result r = competitive_ratio(in, options_with_bits(32));
      if (r.ratio.lower > sup_hi) ++exceeded;
      worst = std::max(worst, r.ratio.value);
    }
    claims.push_back({"Theorem 4.1: ratio <= (5+4 sqrt 2)/7 on " + std::to_string(o.random_two_robot) + " random instances",
                      num(sup), "largest " + num(worst) + "; certified above the bound: " + std::to_string(exceeded),
                      exceeded == 0 ? "agrees" : "disagrees"});
    Worst_case_options w;
    w.trials = o.worst_case_trials;
    w.evaluations = o.worst_case_evaluations;
    w.seed = o.seed;
    Worst_case_result wc = worst_case_search(w);
    claims.push_back({"Theorem 4.1: supremum approached (worst-case search, " + std::to_string(w.trials) + " restarts)",
                      num(sup), "[" + to_exact_string(wc.ratio.ratio.lower) + ", " + to_exact_string(wc.ratio.ratio.upper) + "]",
                      wc.ratio.ratio.lower <= sup_hi ? "agrees (approached from below, never exceeded)" : "disagrees"});
  }
  // Theorem 4.3: ratio < 2 for n robots, with T_opt certified by the exact
  // n-robot solver (src/n_robot.cpp): the ratio is a proved interval.
  for (int n = 3; n <= 8; ++n) {
    std::mt19937_64 g(o.seed + static_cast<std::uint64_t>(n));
    std::size_t verified = 0, refuted = 0, total = 0;
    double worst = 0;
    for (std::size_t t = 0; t < o.random_n_robot; ++t) {
      Instance in = random_instance(g, static_cast<std::size_t>(n), -500, 500, 10, 500);
      if (in.source == in.destination) continue;
      ++total;
      Ratio_result rr = competitive_ratio(in, options_with_bits(32));
      if (rr.ratio.upper < 2) ++verified;
      if (rr.ratio.lower >= 2) ++refuted;
      worst = std::max(worst, rr.ratio.value);
    }
    claims.push_back({"Theorem 4.3: ratio < 2, n = " + std::to_string(n), "< 2",
                      std::to_string(verified) + " of " + std::to_string(total) +
                          " random instances certified < 2 (exact T_opt); largest ratio " + num(worst) +
                          "; certified >= 2: " + std::to_string(refuted),
                      refuted > 0 ? "disagrees" : verified == total ? "agrees" : "agrees where decided"});
  }
  // Theorem 4.4: the construction as printed, its ratio certified with the
  // exact n-robot optimum (and, as a cross-check, the closed-form bound).
  for (int n = 3; n <= o.theorem44_max_n; ++n) {
    Instance in = theorem44_instance(n);
    Ratio_result rr = competitive_ratio(in, options_with_bits(32));
    Rational ratio_hi = rr.online.delivery_time.upper / delivery_lower_bound(in);
    Rational claim = 2 - Rational(2, (Integer(1) << n) - 1);
    claims.push_back({"Theorem 4.4 construction, n = " + std::to_string(n),
                      "2 - 2/(2^n - 1) = " + num(claim.get_d()) + " (proof ends with 2 - 2^(1-n) = " + num(2 - std::ldexp(1.0, 1 - n)) + ")",
                      "ratio in [" + to_exact_string(rr.ratio.lower) + ", " + to_exact_string(rr.ratio.upper) +
                          "] (T_on = " + to_exact_string(rr.online.delivery_time.lower) +
                          ", T_opt = " + num(rr.optimum.delivery_time.value) + " by chain " +
                          std::to_string(rr.optimum.chain.size()) + " robots; closed-form bound " +
                          num(ratio_hi.get_d()) + ")",
                      rr.ratio.upper < claim ? "disagrees: the printed instance does not reach the claimed ratio" : "agrees"});
  }
  // Algorithm 1 (closed form, slow robot at S) against the exact solver.
  {
    std::size_t n = 0, bad = 0;
    double worst = 0;
    for (const std::string fam : {"uniform", "near-line", "v-near-1"}) {
      std::vector<Instance> all = make_family(fam, o.algorithm1_per_family, o.seed);
      Validation_report rep = validate(all, "float-closed-form", fam);
      for (const auto& rec : rep.records)
        if (rec.approx.ok) {
          ++n;
          if (rec.rel_error > 1e-9) ++bad;
          worst = std::max(worst, rec.rel_error);
        }
    }
    claims.push_back({"Algorithm 1 (trigonometric closed form) = optimum", "exact for a slow robot at S",
                      std::to_string(bad) + " of " + std::to_string(n) + " applicable instances off by > 1e-9 (max relative error " + num(worst, 3) + ")",
                      bad == 0 ? "agrees" : "disagrees: sin(beta) <= 1/v also fires for obtuse beta (validation/README.md)"});
  }
  // Section 5: the adversary games, modelled as the paper describes them
  // (src/lower_bounds.cpp), evaluated at the paper's parameters and
  // optimised over them.
  {
    Game_value at = speed_game(1.65, 0.6597);
    claims.push_back({"Theorem 5.1: online lower bound (speed of r_1 is 0 or 1), at v = 1.65, alpha = 0.6597",
                      "1.0391", num(at.value, 7) + " (both branches " + num(at.ratio_a, 7) + ", " + num(at.ratio_b, 7) + ")",
                      std::fabs(at.value - 1.0391) < 5e-5 ? "agrees" : "disagrees"});
    Game_value best = optimise_speed_game(o.game_restarts);
    std::string near1;
    if (best.v < 1.03) {  // at the search's bound: look closer to v = 1 (alpha scanned)
      double sup = 0;
      for (int i = 1; i <= 40; ++i) sup = std::max(sup, speed_game(1.002, 0.0005 * i).value);
      near1 = " (v at the search's bound 1.02; at v = 1.002 the best alpha gives " + num(sup, 7) + ")";
    }
    claims.push_back({"Theorem 5.1: the adversary's best (v, alpha) in the same model", "v = 1.65, alpha = 0.6597: 1.0391",
                      num(best.value, 7) + " at v = " + num(best.v, 4) + ", alpha = " + num(best.alpha, 4) + near1,
                      best.value > 1.0391 + 1e-4 ? "disagrees: the paper's optimisation is not global; its own game gives a larger bound"
                                                 : "agrees"});
  }
  {
    Game_value at = position_game(2.7169, 0.8953);
    claims.push_back({"Theorem 5.2: online lower bound (position of r_v unknown), at v = 2.7169, alpha = 0.8953",
                      "1.04059", num(at.value, 7) + " (both branches " + num(at.ratio_a, 7) + ", " + num(at.ratio_b, 7) + ")",
                      std::fabs(at.value - 1.04059) < 5e-6 ? "agrees" : "disagrees"});
    Game_value best = optimise_position_game(o.game_restarts);
    claims.push_back({"Theorem 5.2: the adversary's best (v, alpha) in the same model", "v = 2.7169, alpha = 0.8953: 1.04059",
                      num(best.value, 7) + " at v = " + num(best.v, 4) + ", alpha = " + num(best.alpha, 4),
                      std::fabs(best.value - 1.04059) < 5e-5 ? "agrees" : "disagrees"});
    // Section 5 with a third robot (docs/math.md §7): a known helper. Far
    // and slow it changes nothing, so the game must give Theorem 5.2's
    // value (another parameterisation of the online side: interception).
    if (o.helper_game_evaluations > 0) {
      Game_value far = helper_position_game(2.7169, 0.8953, 0.05, 0, 1000);
      claims.push_back({"Theorem 5.2 with a third robot far away (helper of speed 0.05 at (0, 1000))", "1.04059 (two robots)",
                        num(far.value, 7) + (far.helper_used ? " (the helper is used)" : " (the helper is not used)"),
                        std::fabs(far.value - at.value) < 1e-6 ? "agrees" : "disagrees"});
      Game_value h = optimise_helper_position_game(o.game_restarts, o.helper_game_evaluations);
      const double d = to_nearest_double(h.instance_a.destination.x);
      claims.push_back({"Section 5 with a third robot: the adversary's best (v, alpha, helper speed m and place Q) in the position game with a known helper",
                        "not studied (two robots: 1.04059)",
                        num(h.value, 7) + " at v = " + num(h.v, 4) + ", alpha = " + num(h.alpha, 4) + ", m = " + num(h.helper_speed, 4) +
                            ", Q = (" + num(h.helper_x / d, 4) + ", " + num(h.helper_y / d, 4) + ") |SD|; " +
                            (h.helper_used ? "the best plan hands the message to the helper at (" + num(h.x / d, 4) + ", " + num(h.y / d, 4) + ") |SD|"
                                           : std::string("the best plan is r_1's walk alone, with bends")),
                        h.value > best.value + 1e-4 ? "a third robot gives the adversary more (for the modelled online plans, docs/math.md §7)"
                                                    : "no gain found for the adversary"});
    }
  }
  return claims;
}

std::vector<Theorem44_row> theorem44_revisited(const Paper_claims_options& o) {
  if (!o.worst_cases_dir.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(o.worst_cases_dir, ec)) throw Input_error("--worst-cases: '" + o.worst_cases_dir + "' is not a readable directory");
  }
  std::vector<Theorem44_row> rows;
  for (int n = 2; n <= o.revisited_max_n; ++n) {
    Theorem44_row row;
    row.n = n;
    row.claim = 2 - Rational(2, (Integer(1) << n) - 1);
    if (n >= 3 && n <= 8) row.printed = competitive_ratio(theorem44_instance(n)).ratio;
    if (!o.worst_cases_dir.empty()) {
      const std::string path = o.worst_cases_dir + "/worst-case-n" + std::to_string(n) + ".json";
      std::ifstream file(path, std::ios::binary);
      if (file) {
        std::ostringstream text;
        text << file.rdbuf();
        Instance worst;
        try {
          worst = parse_instance(text.str());
        } catch (const Input_error& e) {
          throw Input_error("--worst-cases: " + path + ": " + e.what());
        }
        if (worst.robots.size() != static_cast<std::size_t>(n))
          throw Input_error("--worst-cases: " + path + " has " + std::to_string(worst.robots.size()) +
                            " robots, not " + std::to_string(n));
        row.best_found = competitive_ratio(worst).ratio;
        row.best_found_file = path;
      }
    }
    Relay_family_result fam = optimise_relay_family(static_cast<std::size_t>(n));
    row.family_lower = fam.ratio_lower;
    if (n <= o.revisited_exact_max_n) row.family = competitive_ratio(fam.instance).ratio;
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string theorem44_markdown(const std::vector<Theorem44_row>& rows, const Paper_claims_options& o) {
  auto interval = [](const std::optional<Certified_number>& c) {
    if (!c) return std::string("—");
    return "[" + to_directed_decimal(c->lower, 13, true) + ", " + to_directed_decimal(c->upper, 13, false) + "]";
  };
  std::ostringstream md;
  md << "\n## Theorem 4.4 revisited\n\n"
     << "Certified ratios T_online / T_opt for n robots (docs/math.md §5.1, §5.2). "
     << "*Printed*: the construction as printed. *Best found*: the worst instance the searches of "
     << "`ponyx worst-case` found (`" << (o.worst_cases_dir.empty() ? std::string("none given") : o.worst_cases_dir + "/worst-case-n<N>.json")
     << "`). *Relay family*: the optimised "
     << "relay family (`ponyx relay-family`, stored as `data/paper/online/relay-family-n<N>.json`), as the exact lower bound 1 / T_relay "
     << "of its schedule and, where the exact method was run, as a certified interval. "
     << "Intervals are rounded outward to 13 digits; bounds are rounded down.\n\n"
     << "The last column is the family's bound minus the best found's lower end: positive when the family is "
     << "the larger; below about 10^-18 (the width of the enclosures) when the best found is the family's own "
     << "instance, which a search reports when nothing it found beats it.\n\n"
     << "| n | paper's claim 2 − 2/(2^n − 1) | printed construction | best found | relay family ≥ | relay family | family − best found |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const Theorem44_row& r : rows) {
    std::string diff = "—";
    if (r.best_found) {
      const Rational d = r.family_lower - r.best_found->lower;
      diff = (d >= 0 ? "+" : "") + num(d.get_d(), 4);
    }
    md << "| " << r.n << " | " << to_directed_decimal(r.claim, 13, true) << " | " << interval(r.printed) << " | "
       << interval(r.best_found) << " | " << to_directed_decimal(r.family_lower, 13, true) << " | "
       << interval(r.family) << " | " << diff << " |\n";
  }
  md << "\nThe searches behind *best found*, run by `validation/worst-case-campaign.sh` and summarised by "
     << "`validation/worst-case-report.py`: [worst-case-campaign.md](worst-case-campaign.md) (every run) and "
     << "the best ratio against evaluations:\n\n![convergence of the worst-case searches](worst-case-convergence.png)\n";
  return md.str();
}

std::string paper_claims_markdown(const std::vector<Claim>& claims, const Paper_claims_options& o) {
  std::ostringstream md;
  md << "# The paper's numeric claims, recomputed\n\n"
     << "Generated by `ponyx paper-claims` (seed " << o.seed << ", " << o.random_two_robot
     << " random two-robot instances, " << o.random_n_robot << " random instances per n). "
     << "Every value is computed by the engine; none is copied from the paper.\n\n"
     << "| claim | paper | computed | verdict |\n|---|---|---|---|\n";
  // A '|' inside a cell (|SD|) is escaped, as GitHub's tables read it.
  const auto cell = [](const std::string& text) {
    std::string out;
    for (const char ch : text) {
      if (ch == '|') out += '\\';
      out += ch;
    }
    return out;
  };
  for (const Claim& c : claims)
    md << "| " << cell(c.name) << " | " << cell(c.paper) << " | " << cell(c.computed) << " | " << cell(c.verdict) << " |\n";
  return md.str();
}

}  // namespace ponyx
