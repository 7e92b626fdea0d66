// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/svg.hpp>
#include <ponyx/two_robot.hpp>

#include "io/text.hpp"
#include "solvers/oval.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

namespace ponyx {

namespace {

struct P {
  double x, y;
};

std::string esc(const std::string& s) { return internal::xml_escape(s); }

// World -> picture coordinates (y up), with a margin.
struct View {
  double minx, miny, scale, W = 720, H = 560, margin = 50, legend = 150;
  View(const std::vector<P>& pts) {
    double maxx = -1e300, maxy = -1e300;
    minx = miny = 1e300;
    for (const P& p : pts) {
      minx = std::min(minx, p.x);
      miny = std::min(miny, p.y);
      maxx = std::max(maxx, p.x);
      maxy = std::max(maxy, p.y);
    }
    double span = std::max({maxx - minx, maxy - miny, 1e-300});
    scale = std::min((W - legend - 2 * margin) / std::max(maxx - minx, span * 1e-3),
                     (H - 2 * margin - 40) / std::max(maxy - miny, span * 1e-3));
  }
  double X(double x) const { return margin + (x - minx) * scale; }
  double Y(double y) const { return H - margin - 40 - (y - miny) * scale; }
};

}  // namespace

std::string render_svg(const Instance& in, const Result& r) { return render_svg(in, r, Svg_options{}); }

std::string render_svg(const Instance& in, const Result& r, const Svg_options& options) {
  auto d = [](const Rational& q) { return q.get_d(); };
  auto pt = [&](const Point_2& p) { return P{d(p.x), d(p.y)}; };
  const P S = pt(in.source), D = pt(in.destination);
  std::vector<P> all{S, D};
  for (const Robot& rb : in.robots) all.push_back(pt(rb.position));

  // Boundary of F for two robots (docs/math.md §2.2, its polar form, in double).
  std::vector<P> boundary;
  P L{}, K{};
  double v = 1;
  const bool two = in.robots.size() == 2;
  if (two) {
    Two_robot_configuration c = make_two_robot_configuration(in);
    L = pt(c.L);
    K = pt(c.K);
    v = d(c.fast_speed) / d(c.slow_speed);
    const double a = std::hypot(L.x - S.x, L.y - S.y), k = std::hypot(K.x - S.x, K.y - S.y);
    if (v > 1 && k > v * a) {
      const P e{(K.x - S.x) / k, (K.y - S.y) / k};
      for (int i = 0; i <= 360; ++i) {  // polar around S: r(th) solves |KM| = v(a + r)
        double th = 2 * M_PI * i / 360, ux = std::cos(th), uy = std::sin(th);
        const double rr = internal::oval::polar_radius(k * (e.x * ux + e.y * uy), k * k, v, a,
                                                       [](double x) { return std::sqrt(x); });
        boundary.push_back({S.x + rr * ux, S.y + rr * uy});
      }
      all.insert(all.end(), boundary.begin(), boundary.end());
    }
  }
  const bool has_h = !r.handovers.empty();
  const P M = has_h ? P{r.handovers[0].x.value, r.handovers[0].y.value} : S;
  // Ellipse with foci K, D through M (tangent to the boundary of F in case 3b).
  std::vector<P> ellipse;
  if (has_h && r.case_label == "tangent") {
    double sum = std::hypot(M.x - K.x, M.y - K.y) + std::hypot(D.x - M.x, D.y - M.y);
    double c2 = std::hypot(D.x - K.x, D.y - K.y) / 2, A = sum / 2, B = std::sqrt(std::max(0.0, A * A - c2 * c2));
    double ang = std::atan2(D.y - K.y, D.x - K.x);
    P C{(K.x + D.x) / 2, (K.y + D.y) / 2};
    for (int i = 0; i <= 180; ++i) {
      double t = 2 * M_PI * i / 180;
      ellipse.push_back({C.x + A * std::cos(t) * std::cos(ang) - B * std::sin(t) * std::sin(ang),
                         C.y + A * std::cos(t) * std::sin(ang) + B * std::sin(t) * std::cos(ang)});
    }
    all.insert(all.end(), ellipse.begin(), ellipse.end());
  }
  View view(all);
  std::ostringstream o;
  o << std::setprecision(10);
  auto poly = [&](const std::vector<P>& ps, const char* cls, const char* style) {
    o << "<polyline class=\"" << cls << "\" fill=\"none\" " << style << " points=\"";
    for (const P& p : ps) o << view.X(p.x) << "," << view.Y(p.y) << " ";
    o << "\"/>\n";
  };
  auto path = [&](const std::vector<P>& ps, const char* color, const std::string& who) {
    o << "<polyline class=\"trajectory\" data-robot=\"" << esc(who) << "\" fill=\"none\" stroke=\"" << color
      << "\" stroke-width=\"2\" stroke-linejoin=\"round\" marker-end=\"url(#arrow-" << color + 1 << ")\" points=\"";
    for (const P& p : ps) o << view.X(p.x) << "," << view.Y(p.y) << " ";
    o << "\"/>\n";
  };
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << view.W << "\" height=\"" << view.H
    << "\" viewBox=\"0 0 " << view.W << " " << view.H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<title>ponyx: " << esc(r.method) << ", " << esc(r.case_label) << "</title>\n<defs>\n";
  for (const char* c : {"#0077bb", "#cc3311", "#009988", "#ee7733", "#33bbee", "#ee3377", "#555555"})
    o << "<marker id=\"arrow-" << c + 1 << "\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" "
      << "markerHeight=\"7\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"" << c << "\"/></marker>\n";
  o << "</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!options.title.empty())
    o << "<text class=\"title\" x=\"" << view.W / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
      << esc(options.title) << "</text>\n";
  if (!boundary.empty()) poly(boundary, "boundary-F", "stroke=\"#228833\" stroke-width=\"1.5\"");
  if (!ellipse.empty()) poly(ellipse, "ellipse", "stroke=\"#aa3377\" stroke-dasharray=\"5,4\"");
  // Trajectories: the method's own (grid) or, from the chain and its
  // handover points, c_1: p_1 -> S -> M_1, c_j: p_j -> M_{j-1} -> M_j,
  // c_k: p_k -> M_{k-1} -> D (solos: p -> S -> D).
  static const char* palette[] = {"#0077bb", "#cc3311", "#009988", "#ee7733", "#33bbee", "#ee3377", "#555555"};
  auto colour = [&](std::size_t i) { return palette[std::min<std::size_t>(i, 6)]; };
  std::vector<std::pair<std::string, std::vector<P>>> routes;
  if (!r.trajectories.empty()) {
    for (const Trajectory& t : r.trajectories) {
      std::vector<P> ps;
      for (const Waypoint& w : t.waypoints) ps.push_back(pt(w.point));
      routes.push_back({t.robot, ps});
    }
  } else {
    for (std::size_t j = 0; j < r.chain.size(); ++j) {
      P start = S;
      for (const Robot& rb : in.robots)
        if (rb.id == r.chain[j]) start = pt(rb.position);
      P from = j == 0 ? S : P{r.handovers[j - 1].x.value, r.handovers[j - 1].y.value};
      P to = j + 1 < r.chain.size() ? P{r.handovers[j].x.value, r.handovers[j].y.value} : D;
      routes.push_back({r.chain[j], {start, from, to}});
    }
  }
  for (std::size_t j = 0; j < routes.size(); ++j) path(routes[j].second, colour(j), routes[j].first);
  auto dot = [&](P p, const char* cls, const char* color, double rad, const std::string& label, const std::string& extra = "") {
    o << "<circle class=\"" << cls << "\" cx=\"" << view.X(p.x) << "\" cy=\"" << view.Y(p.y) << "\" r=\"" << rad
      << "\" fill=\"" << color << "\"" << extra << "/>\n"
      << "<text x=\"" << view.X(p.x) + 7 << "\" y=\"" << view.Y(p.y) + (std::string(cls) == "robot" ? 16 : -7) << "\">" << esc(label) << "</text>\n";
  };
  dot(S, "source", "black", 5, "S");
  dot(D, "destination", "black", 5, "D");
  for (const Robot& rb : in.robots)
    dot(pt(rb.position), "robot", "#555555", 4, rb.id + " (v=" + to_exact_string(rb.speed, 12) + ")");
  for (std::size_t j = 0; j < r.handovers.size(); ++j) {
    const Handover& h = r.handovers[j];
    std::ostringstream lab, extra;
    lab << std::setprecision(8) << (r.handovers.size() == 1 ? std::string("M") : "M" + std::to_string(j + 1))
        << ", t=" << h.time.value;
    extra << std::setprecision(17) << " data-x=\"" << h.x.value << "\" data-y=\"" << h.y.value << "\"";
    dot({h.x.value, h.y.value}, "handover", "#ee7733", 5, lab.str(), extra.str());
  }
  // Legend and caption.
  double lx = view.W - view.legend + 10;
  o << "<g class=\"legend\">\n";
  int row = 0;
  auto item = [&](const char* color, const std::string& text, bool dashed = false) {
    double y = 60 + 20 * row++;
    o << "<line x1=\"" << lx << "\" y1=\"" << y << "\" x2=\"" << lx + 24 << "\" y2=\"" << y << "\" stroke=\"" << color
      << "\" stroke-width=\"2\"" << (dashed ? " stroke-dasharray=\"5,4\"" : "") << "/>\n<text x=\"" << lx + 30
      << "\" y=\"" << y + 4 << "\">" << text << "</text>\n";
  };
  if (!boundary.empty()) item("#228833", "boundary of F");
  if (!ellipse.empty()) item("#aa3377", "ellipse, foci K, D", true);
  for (std::size_t j = 0; j < routes.size(); ++j) item(colour(j), esc(routes[j].first).c_str());
  o << "</g>\n";
  std::ostringstream cap;
  cap << std::setprecision(12) << "T = " << r.delivery_time.value << " (" << r.case_label << ", "
      << r.method << (r.certified ? ", certified" : "") << ")";
  o << "<text class=\"caption\" x=\"" << view.W / 2 << "\" y=\"" << view.H - 15
    << "\" text-anchor=\"middle\" font-size=\"14\">" << esc(cap.str()) << "</text>\n</svg>\n";
  return o.str();
}

}  // namespace ponyx
