// SPDX-License-Identifier: LGPL-3.0-or-later
// Pictures (docs/cli.md "plot"): a scene in world coordinates (the instance,
// the schedule, the paper's construction), fitted to a canvas, labels placed
// where they collide with nothing, then written as SVG or TikZ. Drawing only,
// in double; the numbers shown come from the certified result.
#include <ponyx/svg.hpp>
#include <ponyx/two_robot.hpp>

#include "io/text.hpp"
#include "solvers/oval.hpp"

#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>
#include <vector>

namespace ponyx {

namespace {

struct P {
  double x, y;
};
P operator+(P a, P b) { return {a.x + b.x, a.y + b.y}; }
P operator-(P a, P b) { return {a.x - b.x, a.y - b.y}; }
P operator*(double s, P a) { return {s * a.x, s * a.y}; }
double norm(P a) { return std::hypot(a.x, a.y); }

// ---- text ------------------------------------------------------------------

// A label is a few runs: the paper's names are italic (math mode in TikZ)
// with an optional subscript; robot ids and numbers are plain.
struct Run {
  std::string text, tex;
  bool math = false, sub = false;
};
using Text = std::vector<Run>;

// Text for TeX's text mode, printed as it reads: specials escaped, the
// ligatures of -- << >> ,, broken, quotes and backticks literal (no `` ''
// !` ?` ligatures), control bytes written \xHH,
// characters beyond ASCII that a pdflatex T1 font lacks written [U+XXXX].
std::string tex_escape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {  // ponyx's own signs, else the code point by number
      int len = c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
      if (i + len > s.size()) len = static_cast<int>(s.size() - i);
      const std::string ch = s.substr(i, len);
      if (ch == "≈") out += "$\\approx$";
      else if (ch == "′") out += "$'$";
      else if (ch == "…") out += "\\dots{}";
      else if (ch == "β") out += "$\\beta$";
      else if (ch == "α") out += "$\\alpha$";
      else {
        char32_t cp = c & (0x7F >> len);
        for (int k = 1; k < len; ++k) cp = (cp << 6) | (static_cast<unsigned char>(ch[k]) & 0x3F);
        char buf[16];
        std::snprintf(buf, sizeof buf, "[U+%04X]", static_cast<unsigned>(cp));
        out += buf;
      }
      i += len;
      continue;
    }
    switch (c) {
      case '\\': out += "\\textbackslash{}"; break;
      case '{': case '}': case '#': case '$': case '%': case '&': case '_':
        out += '\\';
        out += static_cast<char>(c);
        break;
      case '~': out += "\\textasciitilde{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '`': out += "\\textasciigrave{}"; break;
      case '\'': out += "\\textquotesingle{}"; break;
      case '"': out += "\\textquotedbl{}"; break;
      case '-': case '<': case '>': case ',':  // -- << >> ,, would join
        out += static_cast<char>(c);
        if (i + 1 < s.size() && s[i + 1] == static_cast<char>(c)) out += "{}";
        break;
      default:
        if (c < 0x20 || c == 0x7F) {
          char buf[32];
          std::snprintf(buf, sizeof buf, "\\textbackslash{}x%02X", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
    ++i;
  }
  return out;
}

// At most `max` characters of a name (UTF-8 aware), then "…".
std::string shortened(const std::string& s, std::size_t max = 20) {
  std::size_t chars = 0, i = 0;
  for (; i < s.size(); ++i)
    if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80 && chars++ == max) break;
  return i < s.size() ? s.substr(0, i) + "…" : s;
}

Text plain(const std::string& s) { return {Run{s, tex_escape(s)}}; }
// A name of the paper: `base` italic (a Greek letter given as UTF-8 and TeX),
// `sub` its subscript.
Text name(const std::string& base, const std::string& sub = "", const std::string& tex = "") {
  Text t{Run{base, tex.empty() ? base : tex, true, false}};
  if (!sub.empty()) t.push_back(Run{sub, sub, true, true});
  return t;
}
Text operator+(Text a, const Text& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
std::string flat(const Text& t) {
  std::string s;
  for (const Run& r : t) s += (r.sub ? "_" : "") + r.text;
  return s;
}

// Advance widths in em, rounded up from DejaVu's (the widest of the fonts the
// SVG asks for), so that a box reserved here holds the rendered text.
double glyph_width(char32_t c) {
  if (c >= '0' && c <= '9') return 0.64;
  if (c == 'M' || c == 'W' || c == 'm' || c == 'w') return 0.92;
  if (c >= 'A' && c <= 'Z') return 0.76;
  if (c == 'i' || c == 'j' || c == 'l' || c == 'f' || c == 't' || c == 'r') return 0.42;
  if (c >= 'a' && c <= 'z') return 0.64;
  if (c == ' ' || c == '.' || c == ',' || c == ':' || c == ';' || c == '\'') return 0.34;
  if (c == '(' || c == ')' || c == '-' || c == '[' || c == ']') return 0.42;
  if (c == '=' || c == '+' || c == '<' || c == '>' || c == 0x2248) return 0.86;
  if (c < 0x80) return 0.66;
  return 0.8;
}
double text_width(const Text& t, double fs) {
  double w = 0;
  for (const Run& r : t) {
    const std::string& s = r.text;
    for (std::size_t i = 0; i < s.size();) {  // UTF-8 code points
      unsigned char c = static_cast<unsigned char>(s[i]);
      int len = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
      char32_t cp = c;
      if (len > 1) {
        cp = c & (0x3F >> (len - 1));
        for (int k = 1; k < len && i + k < s.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
      }
      w += glyph_width(cp) * (r.sub ? 0.7 : 1.0) * (r.math && !r.sub ? 1.05 : 1.0);
      i += len;
    }
  }
  return w * fs;
}

// Numbers for people: exact when short, else rounded to `digits`.
// q to `digits` significant digits, nearest, at any magnitude (MPFR's
// exponent range, not double's: 1e1000 and 1e-320 print right).
std::string rounded(const Rational& q, int digits) {
  mpfr_t x;
  mpfr_init2(x, 128);
  mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN);
  char* text = nullptr;
  const int n = mpfr_asprintf(&text, "%.*Rg", digits, x);
  std::string out = n >= 0 ? std::string(text) : std::string("?");
  if (text) mpfr_free_str(text);
  mpfr_clear(x);
  return out;
}
std::string shown(const Rational& q, int digits) {
  const std::string exact = to_exact_string(q, digits);
  if (exact.find('/') == std::string::npos && exact.find('e') == std::string::npos &&
      exact.size() <= static_cast<std::size_t>(digits + 2))
    return "= " + exact;
  return "≈ " + rounded(q, digits);
}
std::string shown(const Certified_number& c, int digits) {
  if (c.exact) return shown(c.lower, digits);
  return "≈ " + rounded((c.lower + c.upper) / 2, digits);
}
// The number alone (for lists after one sign).
std::string bare(const std::string& shown_text) { return shown_text.substr(shown_text.find(' ') + 1); }

// ---- scene -----------------------------------------------------------------

const char* const kPalette[] = {"#0077BB", "#EE7733", "#009988", "#CC3311", "#EE3377", "#33BBEE"};
const char* const kDashes[] = {"", "4 2", "1 1.8", "6 2 1 2", "2.5 2.5"};  // in line widths

struct Stroke {
  std::string colour = "#000000";
  double width = 1;
  std::string dash;  // in units of `width`
};
struct Line {
  std::vector<P> pts;  // world, or canvas once laid out
  Stroke stroke;
  std::string cls{}, robot{};
  bool arrow = false;
  std::string fill{};  // a closed, filled polygon (regions) when set
};
enum class Shape { disc, ring, square, diamond, cross };
struct Mark {
  P at;
  Shape shape;
  double r;
  std::string fill{}, stroke{}, cls{}, robot{}, attrs{};
  bool under = false;  // drawn before the lines (robots that do not move)
};
struct Label_request {
  Text text;
  std::string role;
  P at;               // world
  double clear = 0;  // radius of the mark to keep free
  // around: any side of `at`; along: centred 3 em from `at` in direction
  // `dir` (an angle's name on its bisector); beside: 0.9 em to either side
  // of `at` across direction `dir` (a segment's name at its midpoint).
  enum { around, along, beside } place = around;
  double dir = 0;  // radians, world orientation
};
struct Legend_item {
  bool is_line;
  Stroke stroke;
  Mark mark;
  Text text;
  std::string fill{};  // a filled swatch (regions)
};
struct Placed_text {
  Text text;
  std::string role, cls;
  double x, y;  // baseline start
  double fs;
  Figure_label box;
};

struct Scene {
  std::vector<Line> lines;
  std::vector<Mark> marks;
  std::vector<Label_request> labels;
  std::vector<Legend_item> legend;
  std::vector<std::string> caption;
  std::vector<P> extent;        // world points that must be in view
  std::vector<P> construction;  // in view too unless far larger (then clipped)
};

struct Sizes {
  double W, fs, lw, thin, mark, margin;
  bool paper;
};
Sizes sizes_of(const Svg_options& o) {
  const bool paper = o.style == Figure_style::paper;
  Sizes s{};
  s.paper = paper;
  s.W = o.width > 0 ? o.width : paper ? 240 : 720;
  s.fs = o.font_size > 0 ? o.font_size : paper ? 9 : 13;
  s.lw = 0.12 * s.fs;
  s.thin = 0.06 * s.fs;
  s.mark = 0.3 * s.fs;
  s.margin = 1.0 * s.fs;
  return s;
}

P pt(const Point_2& p) { return {p.x.get_d(), p.y.get_d()}; }
P handover_point(const Handover& h) { return {h.x.value, h.y.value}; }

std::vector<P> circle(P c, double r, int n = 180) {
  std::vector<P> out;
  for (int i = 0; i <= n; ++i) {
    double t = 2 * M_PI * i / n;
    out.push_back({c.x + r * std::cos(t), c.y + r * std::sin(t)});
  }
  return out;
}

// A schedule's routes: the method's own (grid) or, from the chain and its
// handover points, c_1: p_1 -> S -> M_1, c_j: p_j -> M_{j-1} -> M_j,
// c_k: p_k -> M_{k-1} -> D (solos: p -> S -> D).
std::vector<std::pair<std::string, std::vector<P>>> routes_of(const Instance& in, const Result& r) {
  std::vector<std::pair<std::string, std::vector<P>>> routes;
  if (!r.trajectories.empty()) {
    for (const Trajectory& t : r.trajectories) {
      std::vector<P> ps;
      for (const Waypoint& w : t.waypoints) ps.push_back(pt(w.point));
      routes.push_back({t.robot, ps});
    }
    return routes;
  }
  const P S = pt(in.source), D = pt(in.destination);
  for (std::size_t j = 0; j < r.chain.size(); ++j) {
    P start = S;
    for (const Robot& rb : in.robots)
      if (rb.id == r.chain[j]) start = pt(rb.position);
    P from = j == 0 ? S : handover_point(r.handovers[j - 1]);
    P to = j + 1 < r.chain.size() && j < r.handovers.size() ? handover_point(r.handovers[j]) : D;
    routes.push_back({r.chain[j], {start, from, to}});
  }
  return routes;
}

std::size_t robot_index(const Instance& in, const std::string& id) {
  for (std::size_t i = 0; i < in.robots.size(); ++i)
    if (in.robots[i].id == id) return i;
  return in.robots.size();
}

// The paper's construction for two robots (Section 2; docs/math.md §2),
// in world coordinates: K, L, C, R, β, α, Q, C_β, the similitude.
void add_notation(Scene& sc, const Instance& in, const Result& r, const Sizes& z) {
  const Two_robot_configuration c = make_two_robot_configuration(in);
  const P S = pt(c.S), D = pt(c.D), K = pt(c.K);
  const double v = c.v().get_d(), a = norm(pt(c.L) - S), k = norm(K - S);
  if (!(v > 1) || k == 0) return;
  const Stroke construction{"#555555", z.thin, ""}, dotted{"#555555", z.thin, "1 2.5"};
  const bool has_m = !r.handovers.empty();
  const P M = has_m ? handover_point(r.handovers[0]) : S;
  auto cross = [&](P p, const std::string& cls) { sc.marks.push_back({p, Shape::cross, 0.28 * z.fs, "", "#333333", cls}); };
  auto angle = [&](P at, P to1, P to2, Text label, const std::string& cls) {
    // An arc of radius 2.2 em drawn later in canvas units: here its ends and
    // the label's direction (world), as a polyline of unit directions.
    if (!(norm(to1 - at) > 1e-9 && norm(to2 - at) > 1e-9)) return;  // a leg of no length: no angle
    double t1 = std::atan2(to1.y - at.y, to1.x - at.x), t2 = std::atan2(to2.y - at.y, to2.x - at.x);
    double d = std::remainder(t2 - t1, 2 * M_PI);
    if (std::abs(d) < 0.02) return;  // collinear: an angle of zero is not drawn
    Line arc{{}, construction, "notation " + cls};
    for (int i = 0; i <= 24; ++i) {
      double t = t1 + d * i / 24;
      arc.pts.push_back({std::cos(t), std::sin(t)});
    }
    arc.robot = "@angle";  // marks directions around `at`, not points
    arc.pts.insert(arc.pts.begin(), at);
    sc.lines.push_back(arc);
    sc.labels.push_back({std::move(label), "notation", at, 0, Label_request::along, t1 + d / 2});
  };
  if (a == 0) {
    // Lemma 2.2: the Apollonius circle of S and K, centre C, radius R.
    const P C = S + (1 / (v * v - 1)) * (S - K);
    const double R = v * k / (v * v - 1);
    cross(C, "notation centre");
    sc.labels.push_back({name("C"), "notation", C, 0.28 * z.fs});
    P u = (1 / k) * (S - K);
    P perp{-u.y, u.x};
    if ((D - S).x * perp.x + (D - S).y * perp.y > 0) perp = -1 * perp;  // away from D
    sc.lines.push_back({{C, C + R * perp}, construction, "notation radius"});
    sc.labels.push_back({name("R"), "notation", C + (R / 2) * perp, 0, Label_request::beside, std::atan2(u.y, u.x)});
    sc.lines.push_back({{C, K}, construction, "notation axis"});  // C, S, K on a line
    if (r.case_label == "tangent") sc.lines.push_back({{K, D}, Stroke{"#555555", z.thin, "4 3"}, "notation segment-KD"});
    if (r.case_label == "straight" || r.case_label == "tangent") angle(K, S, D, name("β", "", "\\beta"), "beta");
    if (has_m) {
      angle(C, K, M, name("α", "", "\\alpha"), "alpha");
      if (r.case_label == "tangent") sc.lines.push_back({{C, M}, construction, "notation normal"});
    }
  } else if (has_m) {
    // Slow robot off S: at time a the slow robot is at S and the fast one at
    // Q on the circle (K, va); M is on the Apollonius circle of S and Q
    // (centre C_β), K, Q, M collinear; S is the centre of similitude of
    // (K, va) and (C, va/(v²−1)), so K, S, C and Q, S, C_β are collinear.
    const double KM = norm(M - K);
    if (KM <= v * a) return;
    const P Q = K + (v * a / KM) * (M - K);
    const P C = S + (1 / (v * v - 1)) * (S - K), Cb = S + (1 / (v * v - 1)) * (S - Q);
    sc.lines.push_back({circle(K, v * a), dotted, "notation circle-K"});
    sc.lines.push_back({circle(C, v * a / (v * v - 1)), dotted, "notation circle-C"});
    sc.lines.push_back({circle(Cb, v * norm(Q - S) / (v * v - 1)), construction, "notation circle-Q"});
    sc.lines.push_back({{K, C}, Stroke{"#555555", z.thin, "4 3"}, "notation similitude"});
    sc.lines.push_back({{Q, Cb}, Stroke{"#555555", z.thin, "4 3"}, "notation similitude"});
    sc.marks.push_back({Q, Shape::disc, 0.2 * z.fs, "#333333", "", "notation point"});
    sc.labels.push_back({name("Q"), "notation", Q, 0.2 * z.fs});
    cross(C, "notation centre");
    sc.labels.push_back({name("C"), "notation", C, 0.28 * z.fs});
    cross(Cb, "notation centre");
    sc.labels.push_back({name("C", "β", ""), "notation", Cb, 0.28 * z.fs});
    sc.labels.back().text.back().tex = "\\beta";
    for (const Line& l : sc.lines)
      if (l.cls.rfind("notation circle", 0) == 0) sc.construction.insert(sc.construction.end(), l.pts.begin(), l.pts.end());
  }
}

// The plain instance of the choice a result made: the chosen points of
// point sets, the pick-up and delivery points of regions.
Instance plain_for(const Instance& in, const Result& r) {
  Instance one = in.has_point_sets() ? with_endpoints(in, r.source_choice.value_or(0), r.destination_choice.value_or(0)) : in;
  if (r.source_point) one.source = *r.source_point;
  if (r.destination_point) one.destination = *r.destination_point;
  one.source_region.clear();
  one.destination_region.clear();
  return one;
}

Scene build(const Instance& given, const Result& r, const Svg_options& o, const Sizes& z,
            const std::vector<std::string>& attrs, const std::vector<std::string>& compare_attrs) {
  Scene sc;
  const Instance in = plain_for(given, r);
  const P S = pt(in.source), D = pt(in.destination);
  sc.extent = {S, D};
  for (const Robot& rb : in.robots) sc.extent.push_back(pt(rb.position));
  // The two-robot construction (F, its oval) belongs to fixed S and D.
  const bool two = in.robots.size() == 2 && !given.has_regions() && given.obstacles.empty();
  bool have_c = false;
  Two_robot_configuration c;
  if (two) {
    c = make_two_robot_configuration(in);
    have_c = true;
  }
  const bool has_m = !r.handovers.empty();

  // The grid of the grid method: aligned with S and D, spacing |SD|/N.
  for (const auto& [key, value] : r.statistics) {
    if (key != "grid_units_on_SD" || value == 0 || value > 400) continue;
    const double N = static_cast<double>(value);
    const P u = (1 / N) * (D - S), w{-u.y, u.x};
    double lo_a = 1e300, hi_a = -1e300, lo_b = 1e300, hi_b = -1e300;
    const double uu = u.x * u.x + u.y * u.y;
    std::vector<P> pts = sc.extent;
    for (const Trajectory& t : r.trajectories)
      for (const Waypoint& wp : t.waypoints) pts.push_back(pt(wp.point));
    for (P p : pts) {
      const P d = p - S;
      const double A = (d.x * u.x + d.y * u.y) / uu, B = (d.x * w.x + d.y * w.y) / uu;
      lo_a = std::min(lo_a, A), hi_a = std::max(hi_a, A), lo_b = std::min(lo_b, B), hi_b = std::max(hi_b, B);
    }
    const double a0 = std::floor(lo_a) - 1, a1 = std::ceil(hi_a) + 1, b0 = std::floor(lo_b) - 1, b1 = std::ceil(hi_b) + 1;
    if ((a1 - a0) + (b1 - b0) > 600) break;
    const Stroke g{"#D4D4D4", 0.045 * z.fs, ""};
    for (double A = a0; A <= a1; ++A) sc.lines.push_back({{S + A * u + b0 * w, S + A * u + b1 * w}, g, "grid"});
    for (double B = b0; B <= b1; ++B) sc.lines.push_back({{S + a0 * u + B * w, S + a1 * u + B * w}, g, "grid"});
    sc.legend.push_back({true, g, {}, plain("grid, spacing |SD|/" + std::to_string(value))});
  }

  // Obstacles: filled polygons, one shade per kind, under everything else.
  {
    const char* const shades[] = {"#B8B8B8", "#D8C8A0", "#A8C8DE", "#C8B4D8", "#B8D4B0"};
    std::vector<std::string> kinds;
    for (const Obstacle& ob : given.obstacles) {
      const auto at = std::find(kinds.begin(), kinds.end(), ob.kind);
      const std::size_t shade = static_cast<std::size_t>(at - kinds.begin());
      const bool new_kind = at == kinds.end();
      if (new_kind) kinds.push_back(ob.kind);
      Line l{{}, Stroke{"#555555", z.thin, ""}, "obstacle"};
      for (const Point_2& q : ob.polygon) l.pts.push_back(pt(q)), sc.extent.push_back(pt(q));
      l.pts.push_back(l.pts.front());
      l.fill = shades[shade % 5];
      sc.lines.push_back(l);
      if (new_kind) {
        Legend_item li{true, l.stroke, {}, plain(ob.kind.empty() ? "obstacle" : "obstacle: " + ob.kind)};
        li.fill = l.fill;
        sc.legend.push_back(li);
      }
    }
  }

  // Regions: filled polygons under everything else.
  for (const auto& [region, fill, cls, what] :
       {std::tuple{&given.source_region, "#E4E4E4", "source-region", "source region"},
        std::tuple{&given.destination_region, "#CFE3F2", "destination-region", "destination region"}}) {
    if (region->empty()) continue;
    Line l{{}, Stroke{"#777777", z.thin, ""}, cls};
    for (const Point_2& q : *region) l.pts.push_back(pt(q)), sc.extent.push_back(pt(q));
    l.pts.push_back(l.pts.front());
    l.fill = fill;
    sc.lines.push_back(l);
    Legend_item li{true, l.stroke, {}, plain(what)};
    li.fill = fill;
    sc.legend.push_back(li);
  }

  // Boundary of F for two robots (docs/math.md §2.2, its polar form).
  if (have_c) {
    const P L = pt(c.L), K = pt(c.K);
    const double v = c.v().get_d();
    const double a = norm(L - S), k = norm(K - S);
    if (v > 1 && k > v * a) {
      const P e = (1 / k) * (K - S);
      Line b{{}, Stroke{"#222222", 0.08 * z.fs, ""}, "boundary-F"};
      for (int i = 0; i <= 360; ++i) {  // polar around S: r(th) solves |KM| = v(a + r)
        double th = 2 * M_PI * i / 360, ux = std::cos(th), uy = std::sin(th);
        const double rr = internal::oval::polar_radius(k * (e.x * ux + e.y * uy), k * k, v, a,
                                                       [](double x) { return std::sqrt(x); });
        b.pts.push_back({S.x + rr * ux, S.y + rr * uy});
      }
      sc.construction.insert(sc.construction.end(), b.pts.begin(), b.pts.end());
      sc.lines.push_back(b);
      sc.legend.push_back({true, b.stroke, {}, plain(a == 0 ? "boundary of F (Apollonius circle)" : "boundary of F (Cartesian oval)")});
    }
    // Ellipse with foci K, D through M (tangent to the boundary of F in case
    // 3b); none when M is on KD, where it is the segment KD.
    const P M = has_m ? handover_point(r.handovers[0]) : S;
    const double A = (norm(M - K) + norm(D - M)) / 2, c2 = norm(D - K) / 2;
    const double B = std::sqrt(std::max(0.0, A * A - c2 * c2));
    if (has_m && r.case_label == "tangent" && B > 1e-9 * A) {
      double ang = std::atan2(D.y - K.y, D.x - K.x);
      P C{(K.x + D.x) / 2, (K.y + D.y) / 2};
      Line el{{}, Stroke{"#777777", 0.07 * z.fs, "5 4"}, "ellipse"};
      for (int i = 0; i <= 180; ++i) {
        double t = 2 * M_PI * i / 180;
        el.pts.push_back({C.x + A * std::cos(t) * std::cos(ang) - B * std::sin(t) * std::sin(ang),
                          C.y + A * std::cos(t) * std::sin(ang) + B * std::sin(t) * std::cos(ang)});
      }
      sc.construction.insert(sc.construction.end(), el.pts.begin(), el.pts.end());
      sc.lines.push_back(el);
      sc.legend.push_back({true, el.stroke, {}, plain("ellipse, foci ") + name("K") + plain(", ") + name("D")});
    }
    if (o.notation) add_notation(sc, in, r, z);
  }

  // Trajectories: the schedule bold, the compared one thin.
  std::vector<bool> moves(in.robots.size(), false);
  auto draw_routes = [&](const Result& res, bool main) {
    for (auto& [who, ps] : routes_of(plain_for(given, res), res)) {
      const std::size_t i = robot_index(in, who);
      const Robot_style st = robot_style(i);
      if (i < moves.size()) moves[i] = true;
      Line l{ps, Stroke{st.colour, main ? z.lw : 0.5 * z.lw, main ? st.dash : "0.5 2"}, main ? "trajectory" : "compare", who, true};
      sc.extent.insert(sc.extent.end(), ps.begin(), ps.end());
      sc.lines.push_back(std::move(l));
    }
  };
  draw_routes(r, true);
  if (o.compare) draw_routes(*o.compare, false);

  // S, D, robots, handover points; their labels.
  sc.labels.push_back({name("S"), "source", S, 0.3 * z.fs});
  sc.labels.push_back({name("D"), "destination", D, 0.3 * z.fs});
  const bool label_robots = in.robots.size() <= 12;
  for (std::size_t i = 0; i < in.robots.size(); ++i) {
    const Robot& rb = in.robots[i];
    const Robot_style st = robot_style(i);
    sc.marks.push_back({pt(rb.position), Shape::ring, z.mark, "#FFFFFF", st.colour, "robot", rb.id, "", !moves[i]});
    Text id = plain(shortened(rb.id));
    if (have_c && o.notation) {
      if (rb.id == c.fast_id) id = name("K");
      else if (c.L != c.S) id = name("L");
      else id = {};  // the slow robot at S: S names it
    }
    if (!id.empty() && (label_robots || moves[i])) sc.labels.push_back({id, "robot", pt(rb.position), z.mark});
    if (label_robots || moves[i]) {
      Text entry = plain(shortened(rb.id));
      if (have_c && o.notation && !id.empty()) entry = entry + plain(" (") + id + plain(")");
      entry = entry + plain(", v " + shown(rb.speed, 7));
      Legend_item li{moves[i], Stroke{st.colour, z.lw, st.dash}, {}, entry};
      if (!moves[i]) li.mark = {{0, 0}, Shape::ring, z.mark, "#FFFFFF", st.colour};
      sc.legend.push_back(li);
    }
  }
  sc.marks.push_back({S, Shape::square, 0.22 * z.fs, "#000000", "", "source"});
  sc.marks.push_back({D, Shape::disc, 0.3 * z.fs, "#000000", "", "destination"});
  // The other points of point sets: hollow, the chosen ones filled.
  for (const auto& [points, shape, cls, what] :
       {std::tuple{&given.source_points, Shape::square, "source-choice", "other sources"},
        std::tuple{&given.destination_points, Shape::disc, "destination-choice", "other destinations"}}) {
    bool any = false;
    for (const Point_2& q : *points) {
      const P p = pt(q);
      if (p.x == S.x && p.y == S.y && shape == Shape::square) continue;
      if (p.x == D.x && p.y == D.y && shape == Shape::disc) continue;
      sc.marks.push_back({p, shape, shape == Shape::square ? 0.22 * z.fs : 0.3 * z.fs, "#FFFFFF", "#000000", cls});
      sc.extent.push_back(p);
      any = true;
    }
    if (any) sc.legend.push_back({false, {}, {{0, 0}, shape, shape == Shape::square ? 0.22 * z.fs : 0.3 * z.fs, "#FFFFFF", "#000000"}, plain(what)});
  }
  auto handovers = [&](const Result& res, bool main) {
    const std::size_t n = res.handovers.size();
    for (std::size_t j = 0; j < n; ++j) {
      const Handover& h = res.handovers[j];
      const std::vector<std::string>& extra = main ? attrs : compare_attrs;
      const P at = handover_point(h);
      sc.marks.push_back({at, main ? Shape::diamond : Shape::ring, (main ? 0.36 : 0.24) * z.fs, "#FFFFFF", "#000000",
                          main ? "handover" : "compare-handover", "", j < extra.size() ? extra[j] : ""});
      const std::string base = main ? "M" : "M′";
      Text t = name(base, n == 1 ? "" : std::to_string(j + 1));
      if (!main) t.front().tex = "M'";
      if (n <= 12) sc.labels.push_back({t, "handover", at, (main ? 0.36 : 0.24) * z.fs});
    }
    if (n == 0) return;
    Legend_item li{false, {}, {{0, 0}, main ? Shape::diamond : Shape::ring, (main ? 0.36 : 0.24) * z.fs, "#FFFFFF", "#000000"}, {}};
    if (n == 1) li.text = name(main ? "M" : "M′") + plain(": handover, t " + shown(res.handovers[0].time, 4));
    else if (n <= 4) {
      bool all_exact = true;
      std::string times;
      for (std::size_t j = 0; j < n; ++j) {
        const std::string t = shown(res.handovers[j].time, 4);
        all_exact = all_exact && t[0] == '=';
        times += (j ? ", " : "") + bare(t);
      }
      li.text = plain(std::string(main ? "handovers" : "its handovers") + " at t " + (all_exact ? "= " : "≈ ") + times);
    } else {
      li.text = plain("handovers ") + name(main ? "M" : "M′", "1") + plain(" … ") + name(main ? "M" : "M′", std::to_string(n));
    }
    if (!main) li.text.front().tex = "M'";
    sc.legend.push_back(li);
  };
  handovers(r, true);
  if (o.compare) {
    handovers(*o.compare, false);
    sc.legend.push_back({true, Stroke{"#555555", 0.5 * z.lw, "0.5 2"}, {}, plain(o.compare->method + " (thin)")});
  }
  // Caption: the certified time, rounded for display.
  std::ostringstream cap;
  if (r.status == "budget")  // an interval that has not closed: both ends
    cap << "T in [" << rounded(r.delivery_time.lower, 7) << ", " << rounded(r.delivery_time.upper, 7) << "] ("
        << r.case_label << ", " << r.method << ", certified interval)";
  else
    cap << "T " << shown(r.delivery_time, 7) << " (" << r.case_label << ", " << r.method
        << (r.certified ? ", certified" : "") << ")";
  sc.caption.push_back(cap.str());
  if (o.compare) {
    const Result& c = *o.compare;
    std::ostringstream c2;
    c2 << c.method << " (thin): T " << shown(c.delivery_time, 7);
    const double t1 = r.delivery_time.value, t2 = c.delivery_time.value;
    if (t1 > 0 && t2 > 0) {  // the larger time over the smaller, named
      c2 << "; " << (t1 >= t2 ? r.method + " / " + c.method : c.method + " / " + r.method) << " ≈ "
         << std::setprecision(5) << std::max(t1, t2) / std::min(t1, t2);
    }
    sc.caption.push_back(c2.str());
  }
  return sc;
}

// ---- layout ----------------------------------------------------------------

struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& b, double pad = 0) const {
    return x0 < b.x1 + pad && b.x0 < x1 + pad && y0 < b.y1 + pad && b.y0 < y1 + pad;
  }
  bool contains(P p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

bool segment_hits(P a, P b, const Box& r) {
  if (r.contains(a) || r.contains(b)) return true;
  auto side = [](P p, P q, P s) { return (q.x - p.x) * (s.y - p.y) - (q.y - p.y) * (s.x - p.x); };
  auto cross = [&](P p, P q, P s, P t) {
    return side(p, q, s) * side(p, q, t) <= 0 && side(s, t, p) * side(s, t, q) <= 0;
  };
  const P c[4] = {{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}};
  for (int i = 0; i < 4; ++i)
    if (cross(a, b, c[i], c[(i + 1) % 4])) return true;
  return false;
}

// The part of segment ab inside r (Liang–Barsky); false if none.
bool clip(P& a, P& b, const Box& r) {
  double t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {a.x - r.x0, r.x1 - a.x, a.y - r.y0, r.y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return false;
  const P a0 = a;  // ends inside stay exactly as they were
  if (t0 > 0) a = {a0.x + t0 * dx, a0.y + t0 * dy};
  if (t1 < 1) b = {a0.x + t1 * dx, a0.y + t1 * dy};
  return true;
}

struct Canvas {
  double W, H, fs;
  std::vector<Line> lines;  // canvas coordinates
  std::vector<Mark> marks;
  std::vector<Placed_text> texts;
  std::string title;
};

// The drawing frame: S at the origin, lengths divided by the largest
// coordinate difference, in exact rationals, so that the doubles the drawing
// uses are O(1) at any magnitude of the input (1e1000 or 1e-320 included).
// Times are left as they are.
struct Normalised {
  Instance in;
  Result r;
  std::optional<Result> compare;
  std::vector<std::string> attrs, compare_attrs;  // data-x/-y of the handovers, in the input's frame
};
Normalised normalise(const Instance& in, const Result& r, const std::optional<Result>& compare) {
  const Point_2 O = in.source;
  Rational L = 0;
  auto grow = [&](const Rational& x, const Rational& y) {
    const Rational dx = abs(x - O.x), dy = abs(y - O.y);
    if (dx > L) L = dx;
    if (dy > L) L = dy;
  };
  auto grow_p = [&](const Point_2& p) { grow(p.x, p.y); };
  grow_p(in.destination);
  for (const Robot& rb : in.robots) grow_p(rb.position);
  for (const Point_2& p : in.source_points) grow_p(p);
  for (const Point_2& p : in.destination_points) grow_p(p);
  for (const Point_2& p : in.source_region) grow_p(p);
  for (const Point_2& p : in.destination_region) grow_p(p);
  for (const Obstacle& ob : in.obstacles)
    for (const Point_2& p : ob.polygon) grow_p(p);
  for (const Result* res : {&r, compare ? &*compare : nullptr}) {
    if (!res) continue;
    for (const Handover& h : res->handovers) grow((h.x.lower + h.x.upper) / 2, (h.y.lower + h.y.upper) / 2);
    for (const Trajectory& t : res->trajectories)
      for (const Waypoint& w : t.waypoints) grow_p(w.point);
  }
  if (L == 0) L = 1;
  auto map = [&](const Point_2& p) { return Point_2{(p.x - O.x) / L, (p.y - O.y) / L}; };
  auto map_c = [&](const Certified_number& c, const Rational& o) {
    Certified_number m = c;
    m.lower = (c.lower - o) / L;
    m.upper = (c.upper - o) / L;
    m.value = Rational((m.lower + m.upper) / 2).get_d();
    m.algebraic.reset();
    return m;
  };
  Normalised n{in, r, compare, {}, {}};
  for (const auto& [res, attrs] : {std::pair{&r, &n.attrs}, std::pair{compare ? &*compare : nullptr, &n.compare_attrs}}) {
    if (!res) continue;
    for (const Handover& h : res->handovers)
      attrs->push_back(" data-x=\"" + rounded((h.x.lower + h.x.upper) / 2, 17) + "\" data-y=\"" +
                       rounded((h.y.lower + h.y.upper) / 2, 17) + "\"");
  }
  n.in.source = map(in.source);
  n.in.destination = map(in.destination);
  for (Robot& rb : n.in.robots) rb.position = map(rb.position);
  for (Point_2& p : n.in.source_points) p = map(p);
  for (Point_2& p : n.in.destination_points) p = map(p);
  for (Point_2& p : n.in.source_region) p = map(p);
  for (Point_2& p : n.in.destination_region) p = map(p);
  for (Obstacle& ob : n.in.obstacles)
    for (Point_2& p : ob.polygon) p = map(p);
  for (Result* res : {&n.r, n.compare ? &*n.compare : nullptr}) {
    if (!res) continue;
    for (std::optional<Point_2>* p : {&res->source_point, &res->destination_point})
      if (*p) **p = map(**p);
    for (Handover& h : res->handovers) h.x = map_c(h.x, O.x), h.y = map_c(h.y, O.y);
    for (Trajectory& t : res->trajectories)
      for (Waypoint& w : t.waypoints) w.point = map(w.point);
  }
  return n;
}

Canvas lay_out(const Instance& given, const Result& given_r, const Svg_options& given_o) {
  const Sizes z = sizes_of(given_o);
  const Normalised norm_ = normalise(given, given_r, given_o.compare);
  const Instance& in = norm_.in;
  const Result& r = norm_.r;
  Svg_options o = given_o;
  o.compare = norm_.compare;
  Scene sc = build(in, r, o, z, norm_.attrs, norm_.compare_attrs);
  Canvas cv;
  cv.W = z.W;
  cv.fs = z.fs;
  cv.title = o.title;
  const double fs = z.fs, line_h = 1.25 * fs;

  // Legend rows (flowing, below the picture) and caption rows.
  const double sample = 2.2 * fs, gap = 0.4 * fs, sep = 1.1 * fs, inner = z.W - 2 * z.margin;
  std::vector<std::vector<std::size_t>> rows(1);
  double used = 0;
  for (std::size_t i = 0; i < sc.legend.size(); ++i) {
    const double w = sample + gap + text_width(sc.legend[i].text, fs);
    if (used > 0 && used + w > inner) rows.emplace_back(), used = 0;
    rows.back().push_back(i);
    used += w + sep;
  }
  if (rows.back().empty()) rows.pop_back();
  // Text wrapped at spaces to the canvas (caption and title).
  auto wrap = [&](const std::string& text, double size, std::vector<std::string>& lines) {
    std::istringstream words(text);
    std::string line;
    for (std::string w; words >> w;) {
      if (!line.empty() && text_width(plain(line + " " + w), size) > inner) lines.push_back(line), line.clear();
      line += (line.empty() ? "" : " ") + w;
    }
    if (!line.empty()) lines.push_back(line);
  };
  std::vector<std::string> caption;
  for (const std::string& c : sc.caption) wrap(c, fs, caption);
  // The title, wrapped to the canvas (at most 500 characters).
  std::vector<std::string> title_lines;
  wrap(shortened(o.title, 500), 1.1 * fs, title_lines);
  const double top = z.margin + (title_lines.empty() ? 0 : 1.4 * fs * title_lines.size() + 0.2 * fs);
  const double below = rows.size() * line_h + caption.size() * line_h + 0.6 * fs;

  // World -> canvas: fit the extent into the plot area (height from the
  // aspect, between 0.3 and 1.25 of the width).
  double minx = 1e300, miny = 1e300, maxx = -1e300, maxy = -1e300;
  auto extend = [](const std::vector<P>& ps, double& x0, double& y0, double& x1, double& y1) {
    for (P p : ps) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
  };
  extend(sc.extent, minx, miny, maxx, maxy);
  {  // the construction joins the view unless it is far larger (v near 1: a huge circle)
    double x0 = minx, y0 = miny, x1 = maxx, y1 = maxy;
    extend(sc.construction, x0, y0, x1, y1);
    const double core = std::max({maxx - minx, maxy - miny, 1e-300});
    if (std::max(x1 - x0, y1 - y0) <= 4 * core) minx = x0, miny = y0, maxx = x1, maxy = y1;
  }
  const double pad = 1.6 * fs;  // room for labels at the edge
  const double pw = inner - 2 * pad;
  const double span = std::max({maxx - minx, maxy - miny, 1e-300});
  const double wx = std::max(maxx - minx, span * 1e-3), wy = std::max(maxy - miny, span * 1e-3);
  double scale = pw / wx, ph = scale * wy;
  if (ph > 1.25 * z.W) ph = 1.25 * z.W, scale = ph / wy;
  const double plot_h = std::max(ph, 0.3 * z.W);
  const double x_off = z.margin + pad + (pw - scale * wx) / 2, y_off = top + pad + (plot_h - scale * wy) / 2;
  auto X = [&](P p) { return P{x_off + (p.x - minx) * scale, y_off + (maxy - p.y) * scale}; };
  const double plot_bottom = top + plot_h + 2 * pad;
  cv.H = plot_bottom + below + z.margin * 0.5;

  for (Line l : sc.lines) {
    if (l.robot == "@angle") {  // an arc of radius 2.2 em around pts[0]
      const P c = X(l.pts[0]);
      std::vector<P> arc;
      for (std::size_t i = 1; i < l.pts.size(); ++i) arc.push_back({c.x + 2.2 * fs * l.pts[i].x, c.y - 2.2 * fs * l.pts[i].y});
      l.pts = arc;
      l.robot.clear();
    } else {
      for (P& p : l.pts) p = X(p);
    }
    // Every line is clipped to the plot (split where it leaves and re-enters).
    const Box view{z.margin * 0.5, top, z.W - z.margin * 0.5, plot_bottom};
    std::vector<P> piece;
    auto flush = [&] {
      if (piece.size() >= 2) {
        Line part = l;
        part.pts = piece;
        part.arrow = l.arrow && piece.back().x == l.pts.back().x && piece.back().y == l.pts.back().y;
        cv.lines.push_back(std::move(part));
      }
      piece.clear();
    };
    for (std::size_t i = 0; i + 1 < l.pts.size(); ++i) {
      P a = l.pts[i], b = l.pts[i + 1];
      if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y) || !clip(a, b, view)) {
        flush();
        continue;
      }
      if (piece.empty() || piece.back().x != a.x || piece.back().y != a.y) {
        flush();
        piece.push_back(a);
      }
      piece.push_back(b);
    }
    flush();
  }
  const Box in_view{z.margin * 0.5, top, z.W - z.margin * 0.5, plot_bottom};
  for (Mark m : sc.marks) {  // a construction point out of view (a clipped circle's centre) is left out
    m.at = X(m.at);
    if (in_view.contains(m.at)) cv.marks.push_back(m);
  }

  // Labels: greedy, in order (S, D, robots, handovers, notation); each takes
  // the first candidate box that is inside the plot, overlaps no label and no
  // mark, crossing as few lines as it can.
  std::vector<Box> taken;
  const Box area{0.3 * fs, top, z.W - 0.3 * fs, plot_bottom};
  const double asc = 0.8 * fs, desc = 0.3 * fs;
  auto mark_box = [](const Mark& m) { return Box{m.at.x - m.r, m.at.y - m.r, m.at.x + m.r, m.at.y + m.r}; };
  std::vector<Box> line_boxes;
  for (const Line& l : cv.lines) {
    Box b{1e300, 1e300, -1e300, -1e300};
    for (P p : l.pts) b = {std::min(b.x0, p.x), std::min(b.y0, p.y), std::max(b.x1, p.x), std::max(b.y1, p.y)};
    line_boxes.push_back(b);
  }
  auto cost_of = [&](const Box& b) {
    if (b.x0 < area.x0 || b.x1 > area.x1 || b.y0 < area.y0 || b.y1 > area.y1) return 1e9;
    for (const Box& t : taken)
      if (b.overlaps(t, 0.3 * fs)) return 1e9;
    for (const Mark& m : cv.marks)
      if (b.overlaps(mark_box(m), 0.05 * fs)) return 1e9;
    double c = 0;
    for (std::size_t i = 0; i < cv.lines.size() && i < line_boxes.size(); ++i) {  // a leader is a line too
      const Line& l = cv.lines[i];
      if (l.cls == "grid" || !b.overlaps(line_boxes[i])) continue;
      for (std::size_t j = 0; j + 1 < l.pts.size(); ++j)
        if (segment_hits(l.pts[j], l.pts[j + 1], b)) {
          c += l.cls == "trajectory" || l.cls == "compare" ? 4 : 1.5;
          break;
        }
    }
    return c;
  };
  for (const Label_request& q : sc.labels) {
    const double w = text_width(q.text, fs), h = asc + desc;
    const P a = X(q.at);
    if (!in_view.contains(a)) continue;
    std::vector<std::pair<Box, double>> cands;  // box, preference cost
    if (q.place == Label_request::along) {
      for (int ring = 0; ring < 3; ++ring) {
        const double d = (3.1 + 0.8 * ring) * fs;
        const P c{a.x + d * std::cos(q.dir), a.y - d * std::sin(q.dir)};
        cands.push_back({{c.x - w / 2, c.y - h / 2, c.x + w / 2, c.y + h / 2}, ring * 0.5});
      }
    } else if (q.place == Label_request::beside) {
      for (int side : {1, -1}) {
        const double d = 0.3 * fs + 0.5 * std::max(w, h);
        const P c{a.x + side * d * std::cos(q.dir), a.y - side * d * std::sin(q.dir)};
        cands.push_back({{c.x - w / 2, c.y - h / 2, c.x + w / 2, c.y + h / 2}, side == 1 ? 0 : 0.3});
      }
    }
    static const double dirs[8][2] = {{1, -1}, {1, 1}, {-1, -1}, {-1, 1}, {1, 0}, {-1, 0}, {0, -1}, {0, 1}};
    for (int ring = 0; ring < 8; ++ring) {  // rings further out get a leader line
      const double d = q.clear + 0.2 * fs + ring * 0.9 * fs;
      for (int k = 0; k < 8; ++k) {
        const double dx = dirs[k][0], dy = dirs[k][1];
        const double e = dx != 0 && dy != 0 ? d * 0.72 : d;
        double x0 = dx > 0 ? a.x + e : dx < 0 ? a.x - e - w : a.x - w / 2;
        double y0 = dy > 0 ? a.y + e : dy < 0 ? a.y - e - h : a.y - h / 2;
        cands.push_back({{x0, y0, x0 + w, y0 + h}, 3 + ring * 2.5 + k * 0.15});
      }
    }
    double best = 1e18;
    Box pick = cands.front().first;
    for (const auto& [b, pref] : cands) {
      const double c = cost_of(b) + pref;
      if (c < best) best = c, pick = b;
    }
    if (best >= 1e9) {  // nothing free: the least crowded candidate, still a label
      double least = 1e18;
      for (const auto& [b, pref] : cands) {
        double n = pref;
        for (const Box& t : taken) n += t.overlaps(b) ? 10 : 0;
        if (b.x0 < area.x0 || b.x1 > area.x1 || b.y0 < area.y0 || b.y1 > area.y1) n += 100;
        if (n < least) least = n, pick = b;
      }
    }
    taken.push_back(pick);
    // A label set apart from its point gets a leader line.
    const P near{std::clamp(a.x, pick.x0, pick.x1), std::clamp(a.y, pick.y0, pick.y1)};
    const double gap_to = norm(near - a);
    if (q.place == Label_request::around && gap_to > q.clear + 0.8 * fs) {
      const P from = a + ((q.clear + 0.1 * fs) / gap_to) * (near - a);
      cv.lines.push_back({{from, near}, Stroke{"#888888", 0.05 * fs, ""}, "leader"});
      line_boxes.push_back({std::min(from.x, near.x), std::min(from.y, near.y), std::max(from.x, near.x), std::max(from.y, near.y)});
    }
    cv.texts.push_back({q.text, q.role, q.role == "notation" ? "label notation" : "label", pick.x0, pick.y1 - desc, fs,
                        {flat(q.text), q.role, pick.x0, pick.y0, pick.x1, pick.y1, fs}});
  }

  // Legend and caption below the plot.
  double y = plot_bottom + 0.4 * fs;
  for (const auto& row : rows) {
    double x = z.margin;
    const double mid = y + line_h / 2;
    for (std::size_t i : row) {
      const Legend_item& li = sc.legend[i];
      if (li.is_line && !li.fill.empty()) {  // a filled swatch
        const double h = 0.35 * fs;
        Line l{{{x, mid - h}, {x + sample, mid - h}, {x + sample, mid + h}, {x, mid + h}, {x, mid - h}}, li.stroke, "legend"};
        l.fill = li.fill;
        cv.lines.push_back(l);
      } else if (li.is_line) {
        Line l{{{x, mid}, {x + sample, mid}}, li.stroke, "legend"};
        cv.lines.push_back(l);
      } else {
        Mark m = li.mark;
        m.at = {x + sample / 2, mid};
        m.cls = "legend";
        cv.marks.push_back(m);
      }
      const double tx = x + sample + gap, w = text_width(li.text, fs);
      cv.texts.push_back({li.text, "legend", "legend", tx, mid + 0.35 * fs, fs,
                          {flat(li.text), "legend", tx, mid - asc + 0.35 * fs, tx + w, mid + desc + 0.35 * fs, fs}});
      x = tx + w + sep;
    }
    y += line_h;
  }
  for (const std::string& c : caption) {
    const Text t = plain(c);
    const double w = text_width(t, fs), tx = (z.W - w) / 2;
    cv.texts.push_back({t, "caption", "caption", tx, y + line_h * 0.75, fs,
                        {c, "caption", tx, y + line_h * 0.75 - asc, tx + w, y + line_h * 0.75 + desc, fs}});
    y += line_h;
  }
  for (std::size_t i = 0; i < title_lines.size(); ++i) {
    const Text t = plain(title_lines[i]);
    const double tfs = 1.1 * fs, w = text_width(t, tfs), tx = std::max(0.3 * fs, (z.W - w) / 2);
    const double y0 = z.margin + 1.4 * fs * static_cast<double>(i);
    cv.texts.push_back({t, "title", "title", tx, y0 + 0.8 * tfs, tfs, {title_lines[i], "title", tx, y0, tx + w, y0 + 1.1 * tfs, tfs}});
  }
  return cv;
}

// ---- writers ---------------------------------------------------------------

std::string num(double x) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << x;
  std::string s = o.str();
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}
std::string esc(const std::string& s) { return internal::xml_escape(s); }

std::string dash_of(const Stroke& s) {
  if (s.dash.empty()) return "";
  std::istringstream in(s.dash);
  std::string out;
  for (double d; in >> d;) out += (out.empty() ? "" : " ") + num(d * s.width);
  return out;
}

}  // namespace

Robot_style robot_style(std::size_t index) { return {kPalette[index % 6], kDashes[index % 5]}; }

Figure_layout layout_figure(const Instance& in, const Result& r, const Svg_options& o) {
  const Canvas cv = lay_out(in, r, o);
  Figure_layout f{cv.W, cv.H, cv.fs, {}, {}};
  for (const Placed_text& t : cv.texts) f.labels.push_back(t.box);
  for (const Mark& m : cv.marks) f.marks.push_back({m.cls, m.at.x, m.at.y, m.r});
  return f;
}

std::string render_svg(const Instance& in, const Result& r, const Svg_options& o) {
  const Canvas cv = lay_out(in, r, o);
  const bool paper = o.style == Figure_style::paper;
  const std::string unit = paper ? "pt" : "";
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(cv.W) << unit << "\" height=\"" << num(cv.H) << unit
    << "\" viewBox=\"0 0 " << num(cv.W) << " " << num(cv.H) << "\" font-family=\""
    << (paper ? "DejaVu Serif, Times New Roman, serif" : "DejaVu Sans, Helvetica, Arial, sans-serif")
    << "\" font-size=\"" << num(cv.fs) << "\">\n"
    << "<title>ponyx: " << esc(r.method) << ", " << esc(r.case_label) << "</title>\n<defs>\n";
  std::vector<std::string> colours;
  for (const Line& l : cv.lines)
    if (l.arrow && std::find(colours.begin(), colours.end(), l.stroke.colour) == colours.end())
      colours.push_back(l.stroke.colour);
  for (const std::string& c : colours)
    s << "<marker id=\"arrow-" << c.substr(1) << "\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" markerWidth=\"5\" "
      << "markerHeight=\"5\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"" << c << "\"/></marker>\n";
  s << "</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  auto mark = [&](const Mark& m) {
    const std::string cls = " class=\"" + m.cls + "\"" + (m.robot.empty() ? "" : " data-robot=\"" + esc(m.robot) + "\"");
    const std::string paint = " fill=\"" + (m.fill.empty() ? std::string("none") : m.fill) + "\"" +
                              (m.stroke.empty() ? "" : " stroke=\"" + m.stroke + "\" stroke-width=\"" + num(0.09 * cv.fs) + "\"");
    const double x = m.at.x, y = m.at.y, r = m.r;
    switch (m.shape) {
      case Shape::disc:
      case Shape::ring:
        s << "<circle" << cls << " cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"" << num(r) << "\"" << paint << m.attrs << "/>\n";
        break;
      case Shape::square:
        s << "<rect" << cls << " x=\"" << num(x - r) << "\" y=\"" << num(y - r) << "\" width=\"" << num(2 * r) << "\" height=\""
          << num(2 * r) << "\"" << paint << m.attrs << " data-cx=\"" << num(x) << "\" data-cy=\"" << num(y) << "\"/>\n";
        break;
      case Shape::diamond:
        s << "<polygon" << cls << " points=\"" << num(x) << "," << num(y - r) << " " << num(x + r) << "," << num(y) << " "
          << num(x) << "," << num(y + r) << " " << num(x - r) << "," << num(y) << "\"" << paint << m.attrs << " data-cx=\""
          << num(x) << "\" data-cy=\"" << num(y) << "\"/>\n";
        break;
      case Shape::cross:
        s << "<path" << cls << " d=\"M" << num(x - r) << "," << num(y) << " H" << num(x + r) << " M" << num(x) << "," << num(y - r)
          << " V" << num(y + r) << "\" stroke=\"" << m.stroke << "\" stroke-width=\"" << num(0.07 * cv.fs) << "\"" << m.attrs << "/>\n";
        break;
    }
  };
  for (const Mark& m : cv.marks)
    if (m.under) mark(m);
  for (const Line& l : cv.lines) {
    s << "<polyline class=\"" << l.cls << "\"";
    if (!l.robot.empty()) s << " data-robot=\"" << esc(l.robot) << "\"";
    s << " fill=\"" << (l.fill.empty() ? std::string("none") : l.fill) << "\" stroke=\"" << l.stroke.colour
      << "\" stroke-width=\"" << num(l.stroke.width) << "\"";
    if (const std::string d = dash_of(l.stroke); !d.empty()) s << " stroke-dasharray=\"" << d << "\"";
    s << " stroke-linejoin=\"round\" stroke-linecap=\"round\"";
    if (l.arrow) s << " marker-end=\"url(#arrow-" << l.stroke.colour.substr(1) << ")\"";
    s << " points=\"";
    for (std::size_t i = 0; i < l.pts.size(); ++i) s << (i ? " " : "") << num(l.pts[i].x) << "," << num(l.pts[i].y);
    s << "\"/>\n";
  }
  for (const Mark& m : cv.marks)
    if (!m.under) mark(m);
  for (const Placed_text& t : cv.texts) {
    s << "<text xml:space=\"preserve\" class=\"" << t.cls << "\" data-role=\"" << t.role << "\" x=\"" << num(t.x) << "\" y=\"" << num(t.y) << "\"";
    if (t.fs != cv.fs) s << " font-size=\"" << num(t.fs) << "\"";
    s << ">";
    bool shifted = false;
    for (const Run& run : t.text) {
      s << "<tspan";
      if (run.math) s << " font-style=\"italic\"";
      if (run.sub && !shifted) s << " dy=\"" << num(0.25 * t.fs) << "\" font-size=\"" << num(0.7 * t.fs) << "\"";
      else if (run.sub) s << " font-size=\"" << num(0.7 * t.fs) << "\"";
      else if (shifted) s << " dy=\"" << num(-0.25 * t.fs) << "\"";
      shifted = run.sub;
      s << ">" << esc(run.text) << "</tspan>";
    }
    s << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

std::string render_tikz(const Instance& in, const Result& r, const Svg_options& o) {
  const Canvas cv = lay_out(in, r, o);
  std::ostringstream s;
  s << "% ponyx " << tex_escape(r.method) << ", " << tex_escape(r.case_label)
    << ": a tikzpicture in pt; needs \\usepackage{tikz} and \\usetikzlibrary{arrows.meta}\n"
    << "\\begin{tikzpicture}[x=1pt,y=-1pt,line cap=round,line join=round]\n";
  std::map<std::string, std::string> names;
  auto colour = [&](const std::string& hex) {
    auto it = names.find(hex);
    if (it != names.end()) return it->second;
    std::string n = "ponyx";
    for (char c : hex.substr(1)) n += static_cast<char>('A' + (std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : c - 'A' + 10));
    s << "\\definecolor{" << n << "}{HTML}{" << hex.substr(1) << "}\n";
    return names[hex] = n;
  };
  s << "\\path[use as bounding box] (0,0) rectangle (" << num(cv.W) << "," << num(cv.H) << ");\n";
  auto mark = [&](const Mark& m) {
    const double x = m.at.x, y = m.at.y, r = m.r;
    std::string opts;
    if (!m.fill.empty()) opts += "fill=" + colour(m.fill);
    if (!m.stroke.empty()) opts += (opts.empty() ? "" : ", ") + std::string("draw=") + colour(m.stroke) + ", line width=" + num(0.09 * cv.fs) + "pt";
    const std::string at = "(" + num(x) + "," + num(y) + ")";
    switch (m.shape) {
      case Shape::disc:
      case Shape::ring: s << "\\path[" << opts << "] " << at << " circle[radius=" << num(r) << "pt];\n"; break;
      case Shape::square:
        s << "\\path[" << opts << "] (" << num(x - r) << "," << num(y - r) << ") rectangle (" << num(x + r) << "," << num(y + r) << ");\n";
        break;
      case Shape::diamond:
        s << "\\path[" << opts << "] (" << num(x) << "," << num(y - r) << ") -- (" << num(x + r) << "," << num(y) << ") -- (" << num(x)
          << "," << num(y + r) << ") -- (" << num(x - r) << "," << num(y) << ") -- cycle;\n";
        break;
      case Shape::cross:
        s << "\\draw[" << colour(m.stroke) << ", line width=" << num(0.07 * cv.fs) << "pt] (" << num(x - r) << "," << num(y) << ") -- ("
          << num(x + r) << "," << num(y) << ") (" << num(x) << "," << num(y - r) << ") -- (" << num(x) << "," << num(y + r) << ");\n";
        break;
    }
  };
  for (const Mark& m : cv.marks)
    if (m.under) mark(m);
  for (const Line& l : cv.lines) {
    const std::string c = colour(l.stroke.colour);
    s << "\\draw[" << c << ", line width=" << num(l.stroke.width) << "pt";
    if (!l.fill.empty()) s << ", fill=" << colour(l.fill);
    if (!l.stroke.dash.empty()) {
      std::istringstream d(dash_of(l.stroke));
      s << ", dash pattern=";
      bool on = true;
      for (std::string x; d >> x; on = !on) s << (on ? "on " : " off ") << x << "pt";
    }
    if (l.arrow) s << ", -{Stealth[length=" << num(4 * l.stroke.width + 1) << "pt]}";
    s << "] ";
    for (std::size_t i = 0; i < l.pts.size(); ++i) s << (i ? " -- " : "") << "(" << num(l.pts[i].x) << "," << num(l.pts[i].y) << ")";
    s << ";\n";
  }
  for (const Mark& m : cv.marks)
    if (!m.under) mark(m);
  for (const Placed_text& t : cv.texts) {
    s << "\\node[anchor=base west, inner sep=0pt, font=\\fontsize{" << num(t.fs) << "}{" << num(1.2 * t.fs) << "}\\selectfont] at ("
      << num(t.x) << "," << num(t.y) << ") {";
    for (std::size_t i = 0; i < t.text.size(); ++i) {
      const Run& run = t.text[i];
      if (run.math && !run.sub) {
        s << "$" << run.tex;
        if (i + 1 < t.text.size() && t.text[i + 1].sub) s << "_{" << t.text[++i].tex << "}";
        s << "$";
      } else {
        s << run.tex;
      }
    }
    s << "};\n";
  }
  s << "\\end{tikzpicture}\n";
  return s.str();
}

}  // namespace ponyx
