// SPDX-License-Identifier: LGPL-3.0-or-later
// SVG pictures: well-formed (tinyxml2), the expected elements per case, and
// the handover point drawn where its coordinates say.
#include <ponyx/solve.hpp>
#include <ponyx/svg.hpp>

#include "fixtures.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <functional>
#include <map>

namespace ponyx {
namespace {

// The exact path with every defining polynomial (the library default is none).
const Solve_options all_values = describing(Algebraic_output::all);

std::map<std::string, std::vector<const tinyxml2::XMLElement*>> by_class(const tinyxml2::XMLDocument& doc) {
  std::map<std::string, std::vector<const tinyxml2::XMLElement*>> out;
  std::function<void(const tinyxml2::XMLElement*)> walk = [&](const tinyxml2::XMLElement* e) {
    for (; e; e = e->NextSiblingElement()) {
      if (const char* c = e->Attribute("class")) out[c].push_back(e);
      walk(e->FirstChildElement());
    }
  };
  walk(doc.RootElement());
  return out;
}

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
  // World -> picture is x' = X0 + s x, y' = Y0 - s y: S = (0,0), D = (10,0) give X0, Y0, s.
  const auto* S = cls["source"][0];
  const auto* D = cls["destination"][0];
  double X0 = S->DoubleAttribute("cx"), Y0 = S->DoubleAttribute("cy");
  double s = (D->DoubleAttribute("cx") - X0) / 10;
  EXPECT_NEAR(D->DoubleAttribute("cy"), Y0, 1e-9);
  const auto* M = cls["handover"][0];
  double mx = M->DoubleAttribute("data-x"), my = M->DoubleAttribute("data-y");
  EXPECT_NEAR(mx, r.handovers[0].x.value, 1e-12);
  EXPECT_NEAR(M->DoubleAttribute("cx"), X0 + s * mx, 1e-6);
  EXPECT_NEAR(M->DoubleAttribute("cy"), Y0 - s * my, 1e-6);
  // The fast robot at (0, 5) too.
  bool found = false;
  for (const auto* e : cls["robot"])
    if (std::abs(e->DoubleAttribute("cx") - X0) < 1e-6 && std::abs(e->DoubleAttribute("cy") - (Y0 - 5 * s)) < 1e-6)
      found = true;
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
    ASSERT_EQ(doc.Parse(render_svg(in, r, {"a title"}).c_str()), tinyxml2::XML_SUCCESS);
    auto cls = by_class(doc);
    // One route per carrier, one dot per handover, the title drawn.
    EXPECT_EQ(cls["trajectory"].size(), r.chain.size());
    EXPECT_EQ(cls["handover"].size(), r.handovers.size());
    EXPECT_EQ(cls["title"].size(), 1u);
    EXPECT_TRUE(cls["boundary-F"].empty());  // three robots: no single oval
    for (std::size_t j = 0; j < cls["trajectory"].size(); ++j)
      EXPECT_EQ(std::string(cls["trajectory"][j]->Attribute("data-robot")), r.chain[j]);
    if (m == Method::grid) {  // grid routes: several waypoints each (snap, walk, carry)
      std::string pts = cls["trajectory"][0]->Attribute("points");
      EXPECT_GE(std::count(pts.begin(), pts.end(), ','), 3);
    }
  }
}

}  // namespace
}  // namespace ponyx
