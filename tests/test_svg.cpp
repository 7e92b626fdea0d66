// SPDX-License-Identifier: LGPL-3.0-or-later
// Pictures: well-formed SVG (tinyxml2), the expected elements per case, the
// handover point drawn where its coordinates say, sizes of the paper style,
// labels that overlap neither each other nor a point, one colour per robot
// across pictures, the paper's notation where it applies, and TikZ that
// LaTeX compiles (when pdflatex is installed).
#include <ponyx/solve.hpp>
#include <ponyx/svg.hpp>

#include "fixtures.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace ponyx {
namespace {

// The exact path with every defining polynomial (the library default is none).
const Solve_options all_values = describing(Algebraic_output::all);

std::map<std::string, std::vector<const tinyxml2::XMLElement*>> by_class(const tinyxml2::XMLDocument& doc) {
  std::map<std::string, std::vector<const tinyxml2::XMLElement*>> out;
  std::function<void(const tinyxml2::XMLElement*)> walk = [&](const tinyxml2::XMLElement* e) {
    for (; e; e = e->NextSiblingElement()) {
      if (const char* c = e->Attribute("class")) {
        std::string all = c;
        for (std::size_t at = 0; at <= all.size();) {  // each of the classes
          std::size_t end = all.find(' ', at);
          if (end == std::string::npos) end = all.size();
          out[all.substr(at, end - at)].push_back(e);
          at = end + 1;
        }
      }
      walk(e->FirstChildElement());
    }
  };
  walk(doc.RootElement());
  return out;
}

// A mark's centre: circles by cx/cy, squares and diamonds by data-cx/data-cy.
std::pair<double, double> centre(const tinyxml2::XMLElement* e) {
  if (e->Attribute("cx")) return {e->DoubleAttribute("cx"), e->DoubleAttribute("cy")};
  return {e->DoubleAttribute("data-cx"), e->DoubleAttribute("data-cy")};
}

Instance paper_instance(const std::string& name) { return parse_instance(test::data_file("paper/" + name + ".json")); }

TEST(Svg, TangentCaseOnTheOval) {
  Instance in = test::bundled_instance("math-6-oval");  // docs/math.md §6
  Result r = solve(in, Method::two_robot, Solve_options{});
  std::string svg = render_svg(in, r);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  EXPECT_STREQ(doc.RootElement()->Name(), "svg");
  auto cls = by_class(doc);
  for (const char* c : {"source", "destination", "robot", "boundary-F", "ellipse", "trajectory", "handover", "caption"})
    EXPECT_FALSE(cls[c].empty()) << c;
  EXPECT_EQ(cls["robot"].size(), 2u);
  EXPECT_EQ(cls["trajectory"].size(), 2u);
  // World -> picture is x' = X0 + s x, y' = Y0 - s y: S = (0,0), D = (10,0)
  // give X0, Y0, s (coordinates are written to 0.01).
  auto [X0, Y0] = centre(cls["source"][0]);
  auto [Dx, Dy] = centre(cls["destination"][0]);
  double s = (Dx - X0) / 10;
  EXPECT_NEAR(Dy, Y0, 0.01);
  const auto* M = cls["handover"][0];
  double mx = M->DoubleAttribute("data-x"), my = M->DoubleAttribute("data-y");
  EXPECT_NEAR(mx, r.handovers[0].x.value, 1e-12);
  EXPECT_NEAR(centre(M).first, X0 + s * mx, 0.02);
  EXPECT_NEAR(centre(M).second, Y0 - s * my, 0.02);
  // The fast robot at (0, 5) too.
  bool found = false;
  for (const auto* e : cls["robot"])
    if (std::abs(centre(e).first - X0) < 0.02 && std::abs(centre(e).second - (Y0 - 5 * s)) < 0.02) found = true;
  EXPECT_TRUE(found);
}

TEST(Svg, SoloAndOnlineAreDrawnToo) {
  Instance in{{0, 0}, {5, 0}, {{"slow", {1, 1}, 1}, {"fast", {0.5, 0}, 3}}};
  for (Method m : {Method::two_robot, Method::online}) {
    Result r = solve(in, m, Solve_options{});
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.Parse(render_svg(in, r).c_str()), tinyxml2::XML_SUCCESS);
    auto cls = by_class(doc);
    EXPECT_TRUE(cls["handover"].empty());
    EXPECT_EQ(cls["trajectory"].size(), 1u);
  }
  // Deterministic output.
  Result r = solve(in, Method::two_robot, all_values);
  EXPECT_EQ(render_svg(in, r), render_svg(in, r));
}

TEST(Svg, RelayChainsAndGridRoutes) {
  Instance in{{8, 40}, {80, 65}, {{"a", {10, 20}, 5}, {"b", {30, 55}, 6}, {"c", {45, 36}, 7}}};
  for (Method m : {Method::exact, Method::grid}) {
    Solve_options o{};
    o.grid.epsilon_prime = Rational(1, 2);
    Result r = solve(in, m, o);
    tinyxml2::XMLDocument doc;
    Svg_options so;
    so.title = "a title";
    ASSERT_EQ(doc.Parse(render_svg(in, r, so).c_str()), tinyxml2::XML_SUCCESS);
    auto cls = by_class(doc);
    // One route per carrier, one mark per handover, the title drawn.
    EXPECT_EQ(cls["trajectory"].size(), r.chain.size());
    EXPECT_EQ(cls["handover"].size(), r.handovers.size());
    EXPECT_EQ(cls["title"].size(), 1u);
    EXPECT_TRUE(cls["boundary-F"].empty());  // three robots: no single oval
    EXPECT_TRUE(cls["notation"].empty());    // nor the two-robot construction
    for (std::size_t j = 0; j < cls["trajectory"].size(); ++j)
      EXPECT_EQ(std::string(cls["trajectory"][j]->Attribute("data-robot")), r.chain[j]);
    if (m == Method::grid) {  // grid routes: several waypoints each (snap, walk, carry), and the grid
      std::string pts = cls["trajectory"][0]->Attribute("points");
      EXPECT_GE(std::count(pts.begin(), pts.end(), ','), 3);
      EXPECT_FALSE(cls["grid"].empty());
    }
  }
}

// The paper style: sizes in pt, 9 pt text (subscripts 70 %), no text
// smaller; options change both.
TEST(Svg, PaperStyleIsSizedInPoints) {
  Instance in = test::bundled_instance("example-4-2");
  Result r = solve(in, Method::automatic, Solve_options{});
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(render_svg(in, r).c_str()), tinyxml2::XML_SUCCESS);
  const auto* root = doc.RootElement();
  EXPECT_EQ(std::string(root->Attribute("width")), "240pt");
  EXPECT_EQ(root->DoubleAttribute("font-size"), 9);
  const Figure_layout f = layout_figure(in, r);
  EXPECT_EQ(f.width, 240);
  for (const Figure_label& l : f.labels) EXPECT_GE(l.font_size, 9) << l.text;
  Svg_options big;
  big.style = Figure_style::screen;
  big.width = 1000;
  big.font_size = 20;
  ASSERT_EQ(doc.Parse(render_svg(in, r, big).c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_EQ(std::string(doc.RootElement()->Attribute("width")), "1000");
  EXPECT_EQ(doc.RootElement()->DoubleAttribute("font-size"), 20);
  // Example 4.2's speeds and times are 66-digit fractions: shown rounded,
  // every label inside the canvas.
  for (const Figure_label& l : f.labels) {
    EXPECT_LE(l.text.size(), 60u) << l.text;
    EXPECT_GE(l.x0, 0) << l.text;
    EXPECT_LE(l.x1, f.width) << l.text;
  }
}

// Labels overlap neither each other nor any drawn point, on every picture of
// the gallery and on the crowded cases: S under M, S = D, five robots near
// each other, a grid with three robots.
void expect_clear_labels(const Instance& in, const Result& r, const Svg_options& o, const std::string& what) {
  const Figure_layout f = layout_figure(in, r, o);
  const double pad = 0.05 * f.font_size;
  for (std::size_t i = 0; i < f.labels.size(); ++i) {
    const Figure_label& a = f.labels[i];
    EXPECT_GE(a.x0, 0) << what << ": " << a.text;
    EXPECT_LE(a.x1, f.width) << what << ": " << a.text;
    EXPECT_GE(a.y0, 0) << what << ": " << a.text;
    EXPECT_LE(a.y1, f.height) << what << ": " << a.text;
    for (std::size_t j = i + 1; j < f.labels.size(); ++j) {
      const Figure_label& b = f.labels[j];
      const bool overlap = a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
      EXPECT_FALSE(overlap) << what << ": '" << a.text << "' and '" << b.text << "'";
    }
    for (const Figure_mark& m : f.marks) {
      const bool overlap = a.x0 < m.x + m.r - pad && m.x - m.r + pad < a.x1 && a.y0 < m.y + m.r - pad && m.y - m.r + pad < a.y1;
      EXPECT_FALSE(overlap) << what << ": '" << a.text << "' on a " << m.cls;
    }
  }
}

TEST(Svg, LabelsOverlapNothing) {
  std::ifstream list(std::string(PONYX_DATA_DIR) + "/paper/figures.txt");
  ASSERT_TRUE(list);
  int n = 0;
  for (std::string line; std::getline(list, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::string name = line.substr(0, line.find(' '));
    const Instance in = paper_instance(name);
    Solve_options o;
    o.grid.epsilon_prime = Rational(1, 2);
    const bool grid = line.find("| grid |") != std::string::npos;
    Svg_options so;
    if (line.find("--compare online") != std::string::npos) so.compare = solve(in, Method::online, o);
    if (line.find("--compare auto") != std::string::npos) so.compare = solve(in, Method::automatic, o);
    const Result r = solve(in, grid ? Method::grid : Method::automatic, o);
    expect_clear_labels(in, r, so, name);
    so.style = Figure_style::screen;
    expect_clear_labels(in, r, so, name + " (screen)");
    ++n;
  }
  EXPECT_GE(n, 12);
  for (const char* name : {"slow-solo", "source-is-destination", "straight-tangency", "example-4-2"}) {
    const Instance in = test::bundled_instance(name);
    expect_clear_labels(in, solve(in, Method::automatic, Solve_options{}), {}, name);
  }
  const Instance five{{0, 0}, {10, 3}, {{"r1", {0.2, 0.1}, 1}, {"r2", {0.5, 0.3}, 2}, {"r3", {1, -0.2}, 3}, {"r4", {1.2, 0.4}, 4}, {"r5", {2, 0}, 5}}};
  expect_clear_labels(five, solve(five, Method::exact, Solve_options{}), {}, "five robots");
  Solve_options g;
  g.grid.epsilon_prime = Rational(1, 4);
  expect_clear_labels(five, solve(five, Method::grid, g), {}, "five robots, grid");
}

// One robot, one colour and one dash pattern, whatever the method; handover
// points take no robot's colour.
TEST(Svg, EachRobotKeepsItsColourAcrossPictures) {
  const Instance in{{0, 0}, {10, 3}, {{"r1", {0.2, 0.1}, 1}, {"r2", {0.5, 3}, 2}, {"r3", {4, -2}, 3}}};
  Solve_options o;
  o.grid.epsilon_prime = Rational(1, 2);
  std::map<std::string, std::pair<std::string, std::string>> seen;
  std::set<std::string> robot_colours;
  for (std::size_t i = 0; i < in.robots.size(); ++i) robot_colours.insert(robot_style(i).colour);
  EXPECT_EQ(robot_colours.size(), 3u);
  int pictures = 0;
  for (Method m : {Method::exact, Method::grid, Method::online}) {
    const Result r = solve(in, m, o);
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.Parse(render_svg(in, r).c_str()), tinyxml2::XML_SUCCESS);
    auto cls = by_class(doc);
    for (const auto* e : cls["trajectory"]) {
      const std::string who = e->Attribute("data-robot");
      const std::string dash = e->Attribute("stroke-dasharray") ? e->Attribute("stroke-dasharray") : "";
      const std::pair<std::string, std::string> style{e->Attribute("stroke"), dash};
      if (seen.count(who)) {
        EXPECT_EQ(seen[who], style) << who << " in " << r.method;
      }
      seen[who] = style;
      std::size_t index = 0;
      while (in.robots[index].id != who) ++index;
      EXPECT_EQ(style.first, robot_style(index).colour);
    }
    for (const auto* e : cls["robot"])
      EXPECT_TRUE(robot_colours.count(e->Attribute("stroke"))) << e->Attribute("data-robot");
    for (const auto* e : cls["handover"]) {
      EXPECT_FALSE(robot_colours.count(e->Attribute("fill")));
      EXPECT_FALSE(robot_colours.count(e->Attribute("stroke")));
    }
    ++pictures;
  }
  EXPECT_EQ(pictures, 3);
  EXPECT_GE(seen.size(), 2u);
  // Distinct robots differ in colour and in dash pattern (greyscale print).
  for (std::size_t i = 0; i < 5; ++i)
    for (std::size_t j = i + 1; j < 5; ++j) EXPECT_NE(robot_style(i).dash, robot_style(j).dash);
}

std::set<std::string> label_texts(const Figure_layout& f, const std::string& role) {
  std::set<std::string> out;
  for (const Figure_label& l : f.labels)
    if (l.role == role) out.insert(l.text);
  return out;
}

// The paper's construction: C, R, α, β with the slow robot at S; Q, C_β and
// the similitude for a slow robot off S; K and L name the robots.
TEST(Svg, PaperNotationWhereItApplies) {
  {
    const Instance in = paper_instance("m_cases-left");
    const Figure_layout f = layout_figure(in, solve(in, Method::automatic, Solve_options{}));
    const auto n = label_texts(f, "notation");
    for (const char* c : {"C", "R", "α", "β"}) EXPECT_TRUE(n.count(c)) << c;
    EXPECT_TRUE(label_texts(f, "robot").count("K"));
    Svg_options bare;
    bare.notation = false;
    EXPECT_TRUE(label_texts(layout_figure(in, solve(in, Method::automatic, Solve_options{}), bare), "notation").empty());
  }
  {
    const Instance in = paper_instance("circle4");
    const Result r = solve(in, Method::automatic, Solve_options{});
    const auto n = label_texts(layout_figure(in, r), "notation");
    for (const char* c : {"Q", "C", "C_β"}) EXPECT_TRUE(n.count(c)) << c;
    const auto robots = label_texts(layout_figure(in, r), "robot");
    EXPECT_TRUE(robots.count("K") && robots.count("L"));
    // K, Q, M on a line (paper Fig. circle4): Q is drawn on segment KM.
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.Parse(render_svg(in, r).c_str()), tinyxml2::XML_SUCCESS);
    auto cls = by_class(doc);
    ASSERT_EQ(cls["point"].size(), 1u);
    auto [qx, qy] = centre(cls["point"][0]);
    auto [mx, my] = centre(cls["handover"][0]);
    const auto* fast = cls["robot"][0]->Attribute("data-robot") == std::string("rv") ? cls["robot"][0] : cls["robot"][1];
    auto [kx, ky] = centre(fast);
    EXPECT_NEAR((qx - kx) * (my - ky) - (qy - ky) * (mx - kx), 0, 0.05 * std::hypot(mx - kx, my - ky));
    EXPECT_EQ(cls["similitude"].size(), 2u);
  }
}

TEST(Svg, ComparedScheduleInThinLines) {
  const Instance in = paper_instance("lowerbound-speed");
  Svg_options o;
  o.compare = solve(in, Method::online, Solve_options{});
  const Result r = solve(in, Method::automatic, Solve_options{});
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(render_svg(in, r, o).c_str()), tinyxml2::XML_SUCCESS);
  auto cls = by_class(doc);
  EXPECT_FALSE(cls["compare"].empty());
  EXPECT_LT(cls["compare"][0]->DoubleAttribute("stroke-width"), cls["trajectory"][0]->DoubleAttribute("stroke-width"));
  bool named = false;
  for (const Figure_label& l : layout_figure(in, r, o).labels)
    if (l.role == "caption" && l.text.find("online") != std::string::npos) named = true;
  EXPECT_TRUE(named);
}

// Coordinates of any magnitude (the input allows exponents to +-1000, far
// beyond double) draw the same picture, with the time printed right; a huge
// Apollonius circle (v near 1) is clipped instead of shrinking the rest.
TEST(Svg, AnyMagnitudeDrawsTheSamePicture) {
  const Instance base = paper_instance("m_cases-right");
  auto scaled = [&](const char* factor) {
    Rational f;
    std::string why;
    EXPECT_TRUE(parse_rational(factor, f, why));
    Instance in = base;
    for (Point_2* p : {&in.source, &in.destination}) *p = {p->x * f, p->y * f};
    for (Robot& r : in.robots) r.position = {r.position.x * f, r.position.y * f};
    return in;
  };
  const std::string reference = render_svg(base, solve(base, Method::automatic, Solve_options{}));
  for (const char* factor : {"1e1000", "1e-1000", "1e160", "1e-320"}) {
    const Instance in = scaled(factor);
    const Result r = solve(in, Method::automatic, Solve_options{});
    const std::string svg = render_svg(in, r);
    EXPECT_EQ(svg.find("inf"), std::string::npos) << factor;
    EXPECT_EQ(svg.find("nan"), std::string::npos) << factor;
    // The same geometry: every polyline as in the unscaled picture.
    auto polylines = [](const std::string& text) {
      std::vector<std::string> out;
      for (std::size_t at = 0; (at = text.find("<polyline", at)) != std::string::npos; ++at)
        out.push_back(text.substr(at, text.find("/>", at) - at));
      return out;
    };
    EXPECT_EQ(polylines(svg), polylines(reference)) << factor;
    const std::string exponent = std::string(factor).substr(1);
    EXPECT_NE(svg.find("e" + std::string(exponent[1] == '-' ? "-" : "+") + exponent.substr(exponent[1] == '-' ? 2 : 1)), std::string::npos)
        << factor << ": the caption's T";
  }
  const Instance near_one{{0, 0}, {1, 0}, {{"a", {0, 0}, 1}, {"b", {2, -1}, Rational(1000001, 1000000)}}};
  const Figure_layout f = layout_figure(near_one, solve(near_one, Method::automatic, Solve_options{}));
  double sx = 0, dx = 0;
  for (const Figure_mark& m : f.marks) {
    if (m.cls == "source") sx = m.x;
    if (m.cls == "destination") dx = m.x;
  }
  EXPECT_GT(dx - sx, 0.2 * f.width);  // S and D apart, not one dot beside a huge circle
}

// Ids and titles that are no XML or TeX text as they stand: the SVG stays
// well-formed XML 1.0 (U+FFFE, DEL and invalid UTF-8 written \xHH), the TikZ
// prints them literally (no ligatures, no unknown characters), long ones are
// shortened.
TEST(Svg, HostileTextStaysText) {
  const std::string long_id(500, 'x');
  const Instance in{{0, 0}, {10, 0}, {{"\xef\xbf\xbe\x7f<&>", {1, 1}, 1}, {"a--b``c''<<d>>,,e", {2, 3}, 2}, {long_id, {5, -2}, 3}}};
  const Result r = solve(in, Method::exact, Solve_options{});
  Svg_options o;
  o.title = "bad \xff byte";
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(render_svg(in, r, o).c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const std::string svg = render_svg(in, r, o);
  EXPECT_EQ(svg.find("\xef\xbf\xbe"), std::string::npos);
  EXPECT_NE(svg.find("\\xef\\xbf\\xbe\\x7f&lt;&amp;&gt;"), std::string::npos);
  for (const Figure_label& l : layout_figure(in, r, o).labels)  // shown shortened to 20 characters and …
    EXPECT_EQ(l.text.find(long_id.substr(0, 21)), std::string::npos) << l.text;
  const std::string tikz = render_tikz(in, r, o);
  EXPECT_NE(tikz.find("a-{}-b\\textasciigrave{}\\textasciigrave{}c\\textquotesingle{}\\textquotesingle{}<{}<d>{}>,{},e"),
            std::string::npos);
  for (const Figure_label& l : layout_figure(in, r, o).labels) EXPECT_LE(l.x1, 240) << l.text;
}

// TikZ: one \draw per polyline of the SVG, one node per label, balanced
// braces; compiled by pdflatex when it is installed (Debian texlive-pictures).
TEST(Tikz, SameLayoutAndLatexCompilesIt) {
  const Instance in = paper_instance("circle4");
  const Result r = solve(in, Method::automatic, Solve_options{});
  const std::string tikz = render_tikz(in, r);
  EXPECT_EQ(tikz.find("\\begin{tikzpicture}"), tikz.find('\n') + 1);
  EXPECT_NE(tikz.find("\\end{tikzpicture}"), std::string::npos);
  EXPECT_EQ(std::count(tikz.begin(), tikz.end(), '{'), std::count(tikz.begin(), tikz.end(), '}'));
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(render_svg(in, r).c_str()), tinyxml2::XML_SUCCESS);
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = 0; (at = tikz.find(what, at)) != std::string::npos; ++at) ++n;
    return n;
  };
  std::size_t polylines = 0;
  for (const auto* e = doc.RootElement()->FirstChildElement(); e; e = e->NextSiblingElement())
    polylines += std::string(e->Name()) == "polyline";
  EXPECT_GE(count("\\draw["), polylines);
  EXPECT_EQ(count("\\node["), layout_figure(in, r).labels.size());
  EXPECT_NE(tikz.find("$C_{\\beta}$"), std::string::npos);
  if (std::system("command -v pdflatex >/dev/null 2>&1") != 0) GTEST_SKIP() << "pdflatex not installed";
  const std::string dir = std::string(PONYX_TEST_TMP) + "/tikz";
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  std::ofstream(dir + "/figure.tikz") << tikz;
  std::ofstream(dir + "/doc.tex") << "\\documentclass{article}\\usepackage[T1]{fontenc}\\usepackage{tikz}"
                                     "\\usetikzlibrary{arrows.meta}\\begin{document}\\input{figure.tikz}\\end{document}\n";
  EXPECT_EQ(std::system(("cd " + dir + " && pdflatex -interaction=nonstopmode -halt-on-error doc.tex >log.txt 2>&1").c_str()), 0)
      << "see " << dir << "/log.txt";
}

}  // namespace
}  // namespace ponyx

namespace ponyx {
namespace {

// Regions: each drawn once as a filled polygon under the routes, the pick-up
// and delivery marks inside them, no two-robot construction (it needs fixed
// S and D).
TEST(Svg, RegionsAreFilledPolygonsHoldingTheirPoints) {
  const Instance in = parse_instance(test::data_file("regions/two-regions.json"));
  const Result r = solve(in, Method::automatic, Solve_options{});
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(render_svg(in, r).c_str()), tinyxml2::XML_SUCCESS);
  auto cls = by_class(doc);
  ASSERT_EQ(cls["source-region"].size(), 1u);
  ASSERT_EQ(cls["destination-region"].size(), 1u);
  EXPECT_TRUE(cls["boundary-F"].empty());
  EXPECT_TRUE(cls["notation"].empty());
  EXPECT_EQ(cls["trajectory"].size(), r.chain.size());
  auto polygon = [](const tinyxml2::XMLElement* e) {
    std::vector<std::pair<double, double>> pts;
    std::istringstream s(e->Attribute("points"));
    double x, y;
    char comma;
    while (s >> x >> comma >> y) pts.push_back({x, y});
    return pts;
  };
  // Inside a closed polyline (even-odd; the marks sit strictly inside or on
  // an edge, so a small tolerance decides the boundary).
  auto inside = [](const std::vector<std::pair<double, double>>& p, std::pair<double, double> q) {
    bool in = false;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
      const auto [xi, yi] = p[i];
      const auto [xj, yj] = p[j];
      const double cross = (xj - xi) * (q.second - yi) - (yj - yi) * (q.first - xi);
      const double len = std::hypot(xj - xi, yj - yi);
      if (std::abs(cross) <= 1e-3 * len && std::min(xi, xj) - 1e-3 <= q.first && q.first <= std::max(xi, xj) + 1e-3)
        return true;
      if ((yi > q.second) != (yj > q.second) && q.first < xi + (q.second - yi) * (xj - xi) / (yj - yi)) in = !in;
    }
    return in;
  };
  const auto S = polygon(cls["source-region"][0]), D = polygon(cls["destination-region"][0]);
  EXPECT_EQ(S.size(), in.source_region.size() + 1);  // closed
  EXPECT_EQ(D.size(), in.destination_region.size() + 1);
  EXPECT_STRNE(cls["source-region"][0]->Attribute("fill"), "none");
  ASSERT_FALSE(cls["source"].empty());
  ASSERT_FALSE(cls["destination"].empty());
  EXPECT_TRUE(inside(S, centre(cls["source"][0])));
  EXPECT_TRUE(inside(D, centre(cls["destination"][0])));
  // TikZ fills them too.
  const std::string tikz = render_tikz(in, r);
  EXPECT_NE(tikz.find(", fill=ponyx"), std::string::npos);
}

}  // namespace
}  // namespace ponyx
