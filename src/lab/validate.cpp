// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/two_robot.hpp>
#include <ponyx/lab/validate.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

namespace ponyx {

std::vector<std::string> validation_families() {
  return {"uniform",         "fast-solo-boundary", "slow-solo-boundary", "tangency",
          "v-near-1",        "v-large",            "large-offset",       "tiny-scale",
          "near-coincident", "near-line"};
}

namespace {

struct Gen {
  std::mt19937_64 g;
  // a rational n / den with n uniform in [lo, hi]
  Rational r(long lo, long hi, long den = 1000) {
    Rational x(lo + static_cast<long>(g() % static_cast<unsigned long>(hi - lo + 1)), den);
    x.canonicalize();
    return x;
  }
  Point_2 p(long lo = -5000, long hi = 5000) { return {r(lo, hi), r(lo, hi)}; }
  // a unit vector with rational coordinates (Pythagorean triples), random signs
  Point_2 unit() {
    static const long t[][3] = {{3, 4, 5}, {5, 12, 13}, {8, 15, 17}, {7, 24, 25}, {20, 21, 29}};
    const auto& a = t[g() % 5];
    Rational x(a[0], a[2]), y(a[1], a[2]);
    if (g() % 2) std::swap(x, y);
    if (g() % 2) x = -x;
    if (g() % 2) y = -y;
    return {x, y};
  }
  Rational tiny(int exp10) {  // uniform in [-1, 1] * 10^exp10
    Rational x = r(-1000000, 1000000, 1000000);
    Rational s(1);
    for (int i = 0; i < std::abs(exp10); ++i) s = exp10 < 0 ? Rational(s / 10) : Rational(s * 10);
    return x * s;
  }
};

Point_2 operator+(const Point_2& a, const Point_2& b) { return {a.x + b.x, a.y + b.y}; }
Point_2 scaled(const Rational& s, const Point_2& a) { return {s * a.x, s * a.y}; }

Instance two(Point_2 S, Point_2 D, Point_2 L, Rational us, Point_2 K, Rational uf) {
  return {S, D, {{"slow", L, us}, {"fast", K, uf}}};
}

}  // namespace

Instance random_instance(std::mt19937_64& g, std::size_t robots, long lo, long hi, long speed_lo,
                         long speed_hi, long den) {
  auto r = [&](long a, long b) {
    Rational x(a + static_cast<long>(g() % static_cast<unsigned long>(b - a + 1)), den);
    x.canonicalize();
    return x;
  };
  Instance in{{r(lo, hi), r(lo, hi)}, {r(lo, hi), r(lo, hi)}, {}};
  for (std::size_t i = 0; i < robots; ++i)
    in.robots.push_back({"r" + std::to_string(i), {r(lo, hi), r(lo, hi)}, r(speed_lo, speed_hi)});
  return in;
}

std::vector<Instance> make_family(const std::string& family, std::size_t n, std::uint64_t seed) {
  Gen G{std::mt19937_64(seed)};
  std::vector<Instance> out;
  for (std::size_t i = 0; i < n; ++i) {
    const Point_2 S = G.p();
    const Rational us = G.r(100, 3000);
    const Rational v = G.r(1100, 5000);
    if (family == "uniform" || family == "tiny-scale" || family == "large-offset") {
      Instance in = two(S, G.p(), i % 2 ? S : S + G.p(-1000, 1000), us, G.p(), us * v);
      if (family == "tiny-scale")
        for (Point_2* q : {&in.source, &in.destination, &in.robots[0].position, &in.robots[1].position})
          *q = scaled(Rational(1, 1000000000), *q);
      if (family == "large-offset") {
        Point_2 off{Rational(100000000) + G.r(0, 1000), Rational(-100000000) + G.r(0, 1000)};
        for (Point_2* q : {&in.source, &in.destination, &in.robots[0].position, &in.robots[1].position})
          *q = *q + off;
      }
      out.push_back(in);
    } else if (family == "fast-solo-boundary") {
      // |LS| = 5t, |KS| = v 5t (1 + delta), |delta| <= 1e-12
      Rational t = G.r(100, 2000), delta = G.tiny(-12);
      Point_2 L = S + scaled(5 * t, G.unit());
      Point_2 K = S + scaled(v * 5 * t * (1 + delta), G.unit());
      out.push_back(two(S, G.p(), L, us, K, us * v));
    } else if (family == "slow-solo-boundary") {
      // |SD| = 5w, |LS| = a, |KD| = v (a + 5w)(1 + delta)
      Rational w = G.r(100, 2000), a = i % 2 ? Rational(0) : G.r(0, 2000);
      Point_2 D = S + scaled(5 * w, G.unit());
      Point_2 L = S + scaled(a, G.unit());
      Point_2 K = D + scaled(v * (a + 5 * w) * (1 + G.tiny(-12)), G.unit());
      out.push_back(two(S, D, L, us, K, us * v));
    } else if (family == "tangency") {
      // a = 0, v = c/a for a Pythagorean triple: KD tangent to the Apollonius
      // circle (sin beta = 1/v), then D moved by about 1e-12 |KD|.
      static const long t[][3] = {{3, 4, 5}, {5, 12, 13}, {8, 15, 17}, {7, 24, 25}};
      const auto& pt = t[G.g() % 4];
      Rational vt(pt[2], pt[0]), sb(pt[0], pt[2]), cb(pt[1], pt[2]), k = G.r(500, 5000);
      Rational CK = k * vt * vt / (vt * vt - 1);
      Rational len = CK * cb;  // tangent length from K
      Point_2 K = S + Point_2{k, 0};
      Point_2 D = K + scaled(len * 2, Point_2{-cb, sb});
      D.y += len * G.tiny(-12);
      out.push_back(two(S, D, S, us, K, us * vt));
    } else if (family == "v-near-1" || family == "v-large") {
      Rational vv = 1;
      int e = 3 + static_cast<int>(G.g() % 6);
      for (int j = 0; j < e; ++j) vv = family == "v-large" ? Rational(vv * 10) : Rational(vv / 10);
      if (family == "v-near-1") vv += 1;
      out.push_back(two(S, G.p(), i % 2 ? S : S + G.p(-1000, 1000), us, G.p(), us * vv));
    } else if (family == "near-coincident") {
      Point_2 L = i % 2 ? S : S + G.p(-1000, 1000);
      Point_2 K = L + Point_2{G.tiny(-10), G.tiny(-10)};
      if (i % 3 == 0) K = S + Point_2{G.tiny(-10), G.tiny(-10)};
      out.push_back(two(S, G.p(), L, us, K, us * v));
    } else if (family == "near-line") {
      Point_2 K = G.p(), L = i % 2 ? S : S + G.p(-1000, 1000);
      Rational lam = G.r(-3000, 3000);
      Point_2 D = S + scaled(lam, Point_2{K.x - S.x, K.y - S.y});
      D.y += G.tiny(-12);
      out.push_back(two(S, D, L, us, K, us * v));
    } else {
      throw Input_error("--family: unknown family '" + family + "'");
    }
  }
  return out;
}

namespace {
template <class Answer>
Validation_report run_validation(const std::vector<Instance>& instances, const std::string& solver,
                                 const std::string& source, double wrong_above, Answer answer) {
  Validation_report rep;
  rep.solver = solver;
  rep.source = source;
  rep.summary.wrong_above = wrong_above;
  std::vector<double> errors;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    Validation_record rec;
    rec.index = i;
    rec.instance = instances[i];
    Result exact = solve_two_robot(instances[i], Solve_options{});
    rec.exact_case = exact.case_label;
    rec.exact_T = exact.delivery_time;
    try {
      rec.approx = answer(i);
    } catch (const std::exception& e) {
      rec.approx.ok = false;
      rec.approx.failure = e.what();
    }
    Validation_summary& s = rep.summary;
    ++s.instances;
    if (!rec.approx.applicable) {
      ++s.not_applicable;
      rep.records.push_back(rec);
      continue;
    }
    if (!rec.approx.ok || !std::isfinite(rec.approx.T)) {
      ++s.failures;
      if (rec.approx.failure.empty()) rec.approx.failure = "non-finite result";
      rep.records.push_back(rec);
      continue;
    }
    // Errors against the certified enclosure's midpoint, in exact rational
    // arithmetic (good to 2^-64 relative; the double of T would add half an ulp).
    const Rational fT = exact_rational(rec.approx.T);
    const Rational mid = (exact.delivery_time.lower + exact.delivery_time.upper) / 2;
    const Rational err = abs(fT - mid);
    rec.abs_error = to_nearest_double(err);
    rec.rel_error = mid != 0 ? to_nearest_double(err / mid) : rec.abs_error;
    rec.outside_enclosure = !exact.delivery_time.contains(fT);
    rec.wrong = rec.rel_error > wrong_above;
    rec.case_mismatch = !rec.approx.case_label.empty() && rec.approx.case_label != rec.exact_case;
    if (rec.approx.has_handover && !exact.handovers.empty()) {
      // side of line SK, exactly for the certified point's enclosure centre
      const Two_robot_configuration c = make_two_robot_configuration(instances[i]);
      auto side = [&](double x, double y) {
        double ex = Rational(c.K.x - c.S.x).get_d(), ey = Rational(c.K.y - c.S.y).get_d();
        double cr = ex * (y - c.S.y.get_d()) - ey * (x - c.S.x.get_d());
        return cr > 0 ? 1 : cr < 0 ? -1 : 0;
      };
      int se = side(exact.handovers[0].x.value, exact.handovers[0].y.value);
      int sf = side(rec.approx.x, rec.approx.y);
      rec.side_mismatch = se != 0 && sf != 0 && se != sf;
    }
    s.case_mismatches += rec.case_mismatch;
    s.side_mismatches += rec.side_mismatch;
    s.outside_enclosure += rec.outside_enclosure;
    s.wrong += rec.wrong;
    s.above_1e12 += rec.rel_error > 1e-12;
    s.above_1e9 += rec.rel_error > 1e-9;
    s.above_1e6 += rec.rel_error > 1e-6;
    s.max_rel_error = std::max(s.max_rel_error, rec.rel_error);
    errors.push_back(rec.rel_error);
    rep.records.push_back(rec);
  }
  if (!errors.empty()) {
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    rep.summary.median_rel_error = errors[errors.size() / 2];
  }
  return rep;
}
}  // namespace

Validation_report validate(const std::vector<Instance>& instances, const std::string& solver,
                           const std::string& source, double wrong_above) {
  const auto names = float_solver_names();
  if (std::find(names.begin(), names.end(), solver) == names.end())
    solve_float(solver, {});  // throws the Input_error that lists the names
  return run_validation(instances, solver, source, wrong_above,
                        [&](std::size_t i) { return solve_float(solver, instances[i]); });
}

Validation_report validate_answers(const std::vector<Instance>& instances,
                                   const std::vector<Float_result>& answers, const std::string& solver,
                                   const std::string& source, double wrong_above) {
  if (answers.size() != instances.size())
    throw Input_error("validate: " + std::to_string(answers.size()) + " answers for " +
                      std::to_string(instances.size()) + " instances");
  return run_validation(instances, solver, source, wrong_above, [&](std::size_t i) { return answers[i]; });
}

void write_report(const Validation_report& rep, const std::string& prefix) {
  using nlohmann::json;
  const Validation_summary& s = rep.summary;
  json summary = {{"instances", s.instances},         {"not_applicable", s.not_applicable},
                  {"failures", s.failures},           {"wrong", s.wrong}, {"wrong_above", s.wrong_above},
                  {"case_mismatches", s.case_mismatches}, {"side_mismatches", s.side_mismatches},
                  {"outside_enclosure", s.outside_enclosure}, {"rel_error_above_1e-12", s.above_1e12},
                  {"rel_error_above_1e-9", s.above_1e9}, {"rel_error_above_1e-6", s.above_1e6},
                  {"max_rel_error", s.max_rel_error},   {"median_rel_error", s.median_rel_error}};
  json records = json::array();
  for (const Validation_record& r : rep.records) {
    json j = {{"index", r.index},
              {"instance", json::parse(to_json(r.instance, -1))},
              {"exact", {{"case", r.exact_case},
                         {"delivery_time", {{"value", r.exact_T.value},
                                            {"lower", to_exact_string(r.exact_T.lower)},
                                            {"upper", to_exact_string(r.exact_T.upper)}}}}},
              {"float", {{"ok", r.approx.ok}, {"case", r.approx.case_label}, {"delivery_time", r.approx.T}}}};
    if (!r.approx.ok) j["float"]["failure"] = r.approx.failure;
    if (!r.approx.applicable) j["float"]["not_applicable"] = true;
    if (r.approx.ok)
      j["error"] = {{"abs", r.abs_error}, {"rel", r.rel_error}, {"wrong", r.wrong}, {"case_mismatch", r.case_mismatch},
                    {"side_mismatch", r.side_mismatch}, {"outside_enclosure", r.outside_enclosure}};
    records.push_back(j);
  }
  std::ofstream(prefix + ".json") << json{{"solver", rep.solver}, {"source", rep.source},
                                          {"summary", summary}, {"records", records}}.dump(1)
                                  << "\n";
  // Markdown summary with the worst cases.
  std::ostringstream md;
  md << "# Validation: " << rep.solver << " on " << rep.source << "\n\n"
     << "Oracle: the certified two-robot solver (enclosures of relative width <= 2^-64).\n\n"
     << "| measure | value |\n|---|---|\n"
     << "| instances | " << s.instances << " |\n"
     << "| not applicable (the method does not cover them) | " << s.not_applicable << " |\n"
     << "| solver failures (applicable, no answer) | " << s.failures << " |\n"
     << "| **wrong** (relative error > " << s.wrong_above << ") | " << s.wrong << " |\n"
     << "| wrong case decisions | " << s.case_mismatches << " |\n"
     << "| handover on the wrong side of SK | " << s.side_mismatches << " |\n"
     << "| value outside the certified enclosure (rounding counts too) | " << s.outside_enclosure << " |\n"
     << "| relative error > 1e-12 / 1e-9 / 1e-6 | " << s.above_1e12 << " / " << s.above_1e9
     << " / " << s.above_1e6 << " |\n"
     << "| max relative error | " << s.max_rel_error << " |\n"
     << "| median relative error | " << s.median_rel_error << " |\n\n";
  // The answers by their real error (not-applicable instances are no answers),
  // then the failures.
  std::vector<const Validation_record*> worst, failed;
  for (const auto& r : rep.records)
    if (r.approx.applicable) (r.approx.ok ? worst : failed).push_back(&r);
  std::stable_sort(worst.begin(), worst.end(), [](auto* a, auto* b) { return a->rel_error > b->rel_error; });
  md << "## Worst answers\n\n| # | exact case | float case | exact T | float T | rel. error | note |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < std::min<std::size_t>(10, worst.size()); ++i) {
    const auto& r = *worst[i];
    md << "| " << r.index << " | " << r.exact_case << " | " << r.approx.case_label << " | "
       << r.exact_T.value << " | " << r.approx.T << " | " << r.rel_error << " | "
       << (r.wrong ? "wrong" : "") << (r.wrong && r.case_mismatch ? ", " : "") << (r.case_mismatch ? "wrong case" : "")
       << " |\n";
  }
  if (!failed.empty()) {
    md << "\n## Failures (first 10 of " << failed.size() << ")\n\n| # | exact case | exact T | failure |\n|---|---|---|---|\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(10, failed.size()); ++i)
      md << "| " << failed[i]->index << " | " << failed[i]->exact_case << " | " << failed[i]->exact_T.value << " | "
         << failed[i]->approx.failure << " |\n";
  }
  std::ofstream(prefix + ".md") << md.str();
  // SVG histogram of log10(relative error), bins of width 1 from -18 to 0.
  std::vector<std::size_t> bins(19, 0);
  for (const auto& r : rep.records) {
    if (!r.approx.ok || !r.approx.applicable) continue;
    int b = r.rel_error <= 0 ? 0 : std::clamp(static_cast<int>(std::floor(std::log10(r.rel_error))) + 18, 0, 18);
    ++bins[static_cast<std::size_t>(b)];
  }
  std::size_t top = std::max<std::size_t>(1, *std::max_element(bins.begin(), bins.end()));
  std::ostringstream svg;
  const int W = 640, H = 320, x0 = 50, y0 = 270, bw = 28;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W
      << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<title>" << rep.solver << " on " << rep.source << ": relative error of the delivery time</title>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << W / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" << rep.solver << " vs certified, "
      << rep.source << " (" << s.instances << " instances)</text>\n";
  for (std::size_t b = 0; b < bins.size(); ++b) {
    double h = 220.0 * static_cast<double>(bins[b]) / static_cast<double>(top);
    svg << "<rect class=\"bin\" x=\"" << x0 + static_cast<int>(b) * (bw + 2) << "\" y=\"" << y0 - h << "\" width=\"" << bw
        << "\" height=\"" << h << "\" fill=\"#4477aa\"><title>" << bins[b] << "</title></rect>\n"
        << "<text x=\"" << x0 + static_cast<int>(b) * (bw + 2) + bw / 2 << "\" y=\"" << y0 + 14
        << "\" text-anchor=\"middle\">" << (b == 0 ? "&lt;-17" : std::to_string(static_cast<int>(b) - 18)) << "</text>\n";
    if (bins[b])
      svg << "<text x=\"" << x0 + static_cast<int>(b) * (bw + 2) + bw / 2 << "\" y=\"" << y0 - h - 3
          << "\" text-anchor=\"middle\">" << bins[b] << "</text>\n";
  }
  svg << "<text x=\"" << W / 2 << "\" y=\"305\" text-anchor=\"middle\">log10(relative error)</text>\n</svg>\n";
  std::ofstream(prefix + ".svg") << svg.str();
}

}  // namespace ponyx
