// SPDX-License-Identifier: LGPL-3.0-or-later
// Graph files: the JSON graph format and DIMACS round-trip to the same
// instance and the same delivery; malformed files are refused with a
// message naming the place; and every schedule printed is replayed by an
// independent check (below) that each agent can be where the route says,
// when it says.
#include <ponyx/error.hpp>
#include <ponyx/graph_delivery.hpp>
#include <ponyx/graph_io.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <optional>
#include <random>
#include <sstream>

namespace ponyx {
namespace {

// Shortest distances from `from` (O(n^2) Dijkstra, written here).
std::vector<std::optional<Rational>> distances(const Graph_instance& g, std::size_t from) {
  const std::size_t n = g.node_ids.size();
  std::vector<std::optional<Rational>> d(n);
  std::vector<char> done(n, 0);
  d[from] = Rational(0);
  for (;;) {
    std::optional<std::size_t> u;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && d[i] && (!u || *d[i] < *d[*u])) u = i;
    if (!u) return d;
    done[*u] = 1;
    for (const Graph_edge& e : g.edges)
      for (auto [a, b] : {std::make_pair(e.u, e.v), std::make_pair(e.v, e.u)})
        if (a == *u && (!d[b] || *d[a] + e.length < *d[b])) d[b] = *d[a] + e.length;
  }
}

// The replay: the legs are consecutive pieces of edges from s to y; each
// leg takes exactly its length over its carrier's speed; a carrier's first
// leg starts no earlier than it can walk there from its start (released at
// its release time); the last leg arrives at y at the delivery time; each
// agent carries one stretch.
void replay(const Graph_instance& g, const Graph_delivery& d) {
  ASSERT_TRUE(d.reachable);
  if (g.source == g.target) {
    EXPECT_EQ(d.time, 0);
    return;
  }
  ASSERT_FALSE(d.legs.empty());
  std::size_t at_node = g.source;  // where the package is, when at a node
  std::optional<std::size_t> carrier;
  Rational clock = 0, pos = 0;
  std::vector<char> used(g.agents.size(), 0);
  for (std::size_t i = 0; i < d.legs.size(); ++i) {
    const Graph_leg& l = d.legs[i];
    const Graph_agent& a = g.agents[l.agent];
    // the leg continues where the package is
    if (l.enter_offset == 0) {
      EXPECT_EQ(l.u, at_node) << "leg " << i;
    } else {
      ASSERT_GT(i, 0u);
      EXPECT_EQ(l.u, d.legs[i - 1].u);
      EXPECT_EQ(l.v, d.legs[i - 1].v);
      EXPECT_EQ(l.enter_offset, pos) << "leg " << i;
    }
    EXPECT_LT(l.enter_offset, l.exit_offset);
    EXPECT_LE(l.exit_offset, l.length);
    EXPECT_GE(l.depart, clock) << "leg " << i;
    EXPECT_EQ(l.arrive - l.depart, (l.exit_offset - l.enter_offset) / a.speed) << "leg " << i;
    if (!carrier || *carrier != l.agent) {  // a new carrier: can it be there?
      ASSERT_FALSE(used[l.agent]) << "agent " << a.id << " carries twice";
      used[l.agent] = 1;
      const auto dist = distances(g, a.start);
      std::optional<Rational> reach;
      if (l.enter_offset == 0) {
        reach = dist[l.u];
      } else {
        if (dist[l.u]) reach = *dist[l.u] + l.enter_offset;
        if (dist[l.v] && (!reach || *dist[l.v] + l.length - l.enter_offset < *reach))
          reach = *dist[l.v] + l.length - l.enter_offset;
      }
      ASSERT_TRUE(reach) << a.id << " cannot reach its pick-up";
      EXPECT_LE(a.release + *reach / a.speed, l.depart) << a.id << " is not there in time";
      carrier = l.agent;
    }
    clock = l.arrive;
    pos = l.exit_offset;
    if (l.exit_offset == l.length) at_node = l.v, pos = 0;
  }
  EXPECT_EQ(at_node, g.target);
  EXPECT_EQ(pos, 0);
  EXPECT_EQ(clock, d.time);
}

Graph_delivery solve(const Graph_instance& g, bool inside = true) {
  Graph_delivery_options o;
  o.inside_edges = inside;
  return fast_delivery(g.node_ids.size(), g.edges, g.agents, g.source, g.target, o);
}

Graph_instance random_graph(std::mt19937_64& rng, bool integer_lengths) {
  Graph_instance g;
  const std::size_t n = 2 + rng() % 9;
  for (std::size_t i = 0; i < n; ++i) {
    g.node_ids.push_back("n" + std::to_string(i));
    g.coordinates.push_back(std::make_pair(static_cast<double>(rng() % 100), static_cast<double>(rng() % 100) / 4));
  }
  const auto canonical = [](Rational q) {
    q.canonicalize();
    return q;
  };
  for (std::size_t i = 1; i < n; ++i)  // connected: a random tree, then extra edges
    g.edges.push_back({i, static_cast<std::size_t>(rng() % i),
                       canonical(integer_lengths ? Rational(1 + rng() % 9) : Rational(1 + rng() % 90, 1 + rng() % 7))});
  for (std::size_t e = rng() % n; e > 0; --e)
    g.edges.push_back({static_cast<std::size_t>(rng() % n), static_cast<std::size_t>(rng() % n), Rational(1 + rng() % 9)});
  const std::size_t k = 1 + rng() % 4;
  for (std::size_t j = 0; j < k; ++j) {
    Rational v(1 + rng() % 12, 1 + rng() % 3);
    v.canonicalize();
    g.agents.push_back({"a" + std::to_string(j), static_cast<std::size_t>(rng() % n), v,
                        Rational(static_cast<long>(rng() % 3))});
  }
  g.source = rng() % n;
  g.target = rng() % n;
  return g;
}

void expect_same(const Graph_instance& a, const Graph_instance& b) {
  ASSERT_EQ(a.node_ids, b.node_ids);
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t i = 0; i < a.edges.size(); ++i) {
    EXPECT_EQ(a.edges[i].u, b.edges[i].u);
    EXPECT_EQ(a.edges[i].v, b.edges[i].v);
    EXPECT_EQ(a.edges[i].length, b.edges[i].length);
  }
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t j = 0; j < a.agents.size(); ++j) {
    EXPECT_EQ(a.agents[j].id, b.agents[j].id);
    EXPECT_EQ(a.agents[j].start, b.agents[j].start);
    EXPECT_EQ(a.agents[j].speed, b.agents[j].speed);
    EXPECT_EQ(a.agents[j].release, b.agents[j].release);
  }
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.target, b.target);
}

// The agents file of a DIMACS instance (node numbers 1..n).
std::string agents_file(const Graph_instance& g) {
  nlohmann::json as = nlohmann::json::array();
  for (const Graph_agent& a : g.agents)
    as.push_back({{"id", a.id}, {"start", a.start + 1}, {"speed", to_exact_string(a.speed)},
                  {"release", to_exact_string(a.release)}});
  return nlohmann::json{{"agents", as}, {"source", g.source + 1}, {"target", g.target + 1}}.dump();
}

// The agents file of a DOT or GraphML instance (the nodes' names).
std::string agents_file_by_name(const Graph_instance& g) {
  nlohmann::json as = nlohmann::json::array();
  for (const Graph_agent& a : g.agents)
    as.push_back({{"id", a.id}, {"start", g.node_ids[a.start]}, {"speed", to_exact_string(a.speed)},
                  {"release", to_exact_string(a.release)}});
  return nlohmann::json{{"agents", as}, {"source", g.node_ids[g.source]}, {"target", g.node_ids[g.target]}}.dump();
}

// What `parse` (parse_dot, parse_graphml) says of `text`: its Input_error
// message, or "no error".
template <class Parse>
std::string message_of(Parse parse, const std::string& file, const std::string& text, const std::string& agents) {
  std::istringstream in(text);
  try {
    parse(in, file, agents, Graph_limits{});
  } catch (const Input_error& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

TEST(GraphIo, RoundTripsAndReplaysOnRandomGraphs) {
  std::mt19937_64 rng(2027);
  for (int trial = 0; trial < 400; ++trial) {
    const Graph_instance g = random_graph(rng, trial % 2 == 0);
    const Graph_instance back = parse_graph_json(to_json(g, trial % 3 == 0 ? -1 : 2));
    expect_same(g, back);
    const Graph_delivery d = solve(g), d2 = solve(back);
    ASSERT_EQ(d.reachable, d2.reachable);
    if (!d.reachable) continue;
    EXPECT_EQ(d.time, d2.time) << trial;
    replay(g, d);
    replay(g, solve(g, false));
    EXPECT_LE(d.time, solve(g, false).time);  // inside-edge handovers never hurt
    // the result names nodes and agents as the file does; times exact
    const nlohmann::json j = nlohmann::json::parse(to_json(g, d));
    EXPECT_EQ(j["delivery_time"]["lower"], to_exact_string(d.time));
    EXPECT_EQ(j["delivery_time"]["upper"], to_exact_string(d.time));
    EXPECT_EQ(j["route"].size(), d.legs.size());
    if (trial % 2 == 0) {  // integer lengths: DIMACS, written here and read back
      std::istringstream gr(to_dimacs(g));
      const Graph_instance dim = parse_dimacs(gr, "t.gr", agents_file(g));
      ASSERT_EQ(dim.edges.size(), g.edges.size());
      EXPECT_EQ(solve(dim).time, d.time) << trial;
    }
  }
}

// The same random graphs written as DOT here (quoted names, lengths as
// exact strings, undirected and as digraphs) read back by Boost.Graph's
// reader give the same delivery times.
TEST(GraphIo, DotGraphsGiveTheSameTimes) {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 100; ++trial) {
    const Graph_instance g = random_graph(rng, trial % 2 == 0);
    const bool directed = trial % 3 == 0;
    std::string dot = std::string(directed ? "digraph" : "graph") + " t {\n";
    for (std::size_t i = 0; i < g.node_ids.size(); ++i)
      dot += "  \"" + g.node_ids[i] + "\" [pos=\"" + std::to_string(g.coordinates[i]->first) + "," +
             std::to_string(g.coordinates[i]->second) + "\"];\n";
    for (const Graph_edge& e : g.edges)
      dot += "  \"" + g.node_ids[e.u] + "\" " + (directed ? "->" : "--") + " \"" + g.node_ids[e.v] +
             "\" [length=\"" + to_exact_string(e.length) + "\"];\n";
    dot += "}\n";
    const std::string agents = agents_file_by_name(g);
    std::istringstream in(dot);
    const Graph_instance d = parse_dot(in, "t.dot", agents);
    ASSERT_EQ(d.edges.size(), g.edges.size()) << dot;
    ASSERT_EQ(d.coordinates.size(), g.node_ids.size());
    const Graph_delivery a = solve(g), b = solve(d);
    ASSERT_EQ(a.reachable, b.reachable) << trial;
    if (a.reachable) {
      EXPECT_EQ(a.time, b.time) << trial;
    }
  }
  const auto message = [](const std::string& dot, const std::string& agents) {
    return message_of(parse_dot, "x.dot", dot, agents);
  };
  const std::string ab = R"({"source": "a", "target": "b", "agents": [{"start": "a", "speed": 1}]})";
  EXPECT_EQ(message("graph { a -- b [length=\"3/2\"] }", ab), "no error");
  EXPECT_EQ(message("graph { a -- b }", ab), "x.dot edge 0 (a - b): no length (an attribute 'length' or 'weight')");
  EXPECT_EQ(message("graph { a -- b [length=0] }", ab), "x.dot edge 0 (a - b): length must be positive, got 0");
  EXPECT_EQ(message("graph { a -- b [length=x] }", ab).rfind("x.dot edge 0 (a - b): length: ", 0), 0u);
  EXPECT_EQ(message("graph { a -- ", ab).rfind("x.dot: ", 0), 0u);
  EXPECT_EQ(message("graph { a -- b [length=1] }", R"({"source": "a", "target": "c", "agents": [{"start": "a", "speed": 1}]})"),
            "target: unknown node 'c'");
  // Subgraphs or HTML strings nested 10^5 deep overflowed the reader's stack.
  EXPECT_EQ(message("graph { " + std::string(100000, '{') + " a -- b }", ab),
            "x.dot: subgraphs and attribute lists nested deeper than 64 levels");
  EXPECT_EQ(message("graph { a -- b [length=1, label=" + std::string(100000, '<') + "] }", ab),
            "x.dot: HTML strings nested deeper than 64 levels");
  // braces inside strings and comments do not count
  EXPECT_EQ(message("graph { /* {{{{ */ a -- b [length=1, label=\"" + std::string(100, '{') + "\"] // {{\n }", ab),
            "no error");
  // An unquoted 1e3 is two DOT tokens (1, then an attribute e3): the reader
  // took length 1 without a word. Refused; quoted, it is exact.
  EXPECT_EQ(message("graph {\n a -- b [length=1e3] }", ab),
            "x.dot line 2: badly delimited number '1e3' (DOT would read it as two tokens; quote it, e.g. "
            "length=\"1e3\")");
  EXPECT_EQ(message("graph { a -- b [length=1.5.5] }", ab).rfind("x.dot line 1: badly delimited number '1.5.5'", 0),
            0u);
  EXPECT_EQ(message("graph { a -- b [length=0x10] }", ab).rfind("x.dot line 1: badly delimited number '0x10'", 0), 0u);
  EXPECT_EQ(message("graph { a -- b [length=\"1e3\", pos=\"1.5,-2\"] a1 -- b [length=-2.5] }", ab)
                .find("badly delimited"),
            std::string::npos);
}

// The same random graphs written as GraphML here (lengths and coordinates
// as <data> of declared keys, the agents file with the node ids) give the
// same delivery times; malformed files name the element.
TEST(GraphIo, GraphmlGraphsGiveTheSameTimes) {
  std::mt19937_64 rng(314);
  auto xml_escape = [](const std::string& t) {
    std::string o;
    for (char c : t) o += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '"' ? "&quot;" : std::string(1, c);
    return o;
  };
  for (int trial = 0; trial < 100; ++trial) {
    const Graph_instance g = random_graph(rng, trial % 2 == 0);
    std::string xml = R"(<?xml version="1.0" encoding="UTF-8"?>
<graphml xmlns="http://graphml.graphdrawing.org/xmlns">
  <key id="len" for="edge" attr.name="length" attr.type="string"/>
  <key id="kx" for="node" attr.name="x" attr.type="double"/>
  <key id="ky" for="node" attr.name="y" attr.type="double"/>
  <graph id="G" edgedefault=")" + std::string(trial % 3 == 0 ? "directed" : "undirected") + "\">\n";
    for (std::size_t i = 0; i < g.node_ids.size(); ++i)
      xml += "    <node id=\"" + xml_escape(g.node_ids[i]) + "\"><data key=\"kx\">" +
             std::to_string(g.coordinates[i]->first) + "</data><data key=\"ky\">" +
             std::to_string(g.coordinates[i]->second) + "</data></node>\n";
    for (const Graph_edge& e : g.edges)
      xml += "    <edge source=\"" + xml_escape(g.node_ids[e.u]) + "\" target=\"" + xml_escape(g.node_ids[e.v]) +
             "\"><data key=\"len\">" + to_exact_string(e.length) + "</data></edge>\n";
    xml += "  </graph>\n</graphml>\n";
    const std::string agents = agents_file_by_name(g);
    std::istringstream in(xml);
    const Graph_instance d = parse_graphml(in, "t.graphml", agents);
    ASSERT_EQ(d.node_ids, g.node_ids);
    ASSERT_EQ(d.edges.size(), g.edges.size()) << xml;
    for (std::size_t i = 0; i < g.edges.size(); ++i) {
      EXPECT_EQ(d.edges[i].u, g.edges[i].u);
      EXPECT_EQ(d.edges[i].v, g.edges[i].v);
      EXPECT_EQ(d.edges[i].length, g.edges[i].length);
    }
    ASSERT_EQ(d.coordinates.size(), g.node_ids.size());
    const Graph_delivery a = solve(g), b = solve(d);
    ASSERT_EQ(a.reachable, b.reachable) << trial;
    if (a.reachable) {
      EXPECT_EQ(a.time, b.time) << trial;
    }
  }
  const auto message = [](const std::string& xml, const std::string& agents) {
    return message_of(parse_graphml, "x.graphml", xml, agents);
  };
  const std::string ab = R"({"source": "a", "target": "b", "agents": [{"start": "a", "speed": 1}]})";
  const std::string key = R"(<key id="w" for="edge" attr.name="weight"/>)";
  auto doc = [&](const std::string& body) { return "<graphml>" + key + "<graph>" + body + "</graph></graphml>"; };
  EXPECT_EQ(message(doc(R"(<node id="a"/><node id="b"/><edge source="a" target="b"><data key="w">3/2</data></edge>)"), ab),
            "no error");
  EXPECT_EQ(message(doc(R"(<node id="a"/><node id="b"/><edge source="a" target="b"/>)"), ab),
            "x.graphml edge 0 (a - b): no length (an attribute 'length' or 'weight')");
  EXPECT_EQ(message(doc(R"(<node id="a"/><node id="b"/><edge source="a" target="b"><data key="w">-1</data></edge>)"), ab),
            "x.graphml edge 0 (a - b): length must be positive, got -1");
  EXPECT_EQ(message(doc(R"(<node id="a"/><node id="a"/>)"), ab), "x.graphml node 1: duplicate id 'a'");
  EXPECT_EQ(message(doc(R"(<node id="a"/><edge source="a" target="c"/>)"), ab), "x.graphml edge 0 (a - c): unknown node 'c'");
  EXPECT_EQ(message(doc(R"(<node/>)"), ab), "x.graphml node 0: no id");
  EXPECT_EQ(message("<graphml><graph><node id=", ab), "x.graphml: <node> is not closed");
  EXPECT_EQ(message("<graphml><graph><node id=\"a\" <//></graph></graphml>", ab).rfind("x.graphml: line ", 0), 0u);
  EXPECT_EQ(message("<gexf/>", ab), "x.graphml: not GraphML (no <graphml> element)");
  EXPECT_EQ(message("<graphml/>", ab), "x.graphml: no <graph> element");
  EXPECT_EQ(message(doc(""), ab), "x.graphml: no nodes");
  // Nesting 10^5 deep overflowed the XML parser's stack: refused first.
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<g>";
  EXPECT_EQ(message("<graphml>" + deep, ab), "x.graphml: XML elements nested deeper than 64 levels");
  // self-closing elements, comments, CDATA and quoted '>' do not nest
  std::string flat = "<graphml><!-- <a><b> --><graph>";
  for (int i = 0; i < 200; ++i) flat += R"(<node id="n)" + std::to_string(i) + R"(" note="a>b"/><![CDATA[<x>]]>)";
  EXPECT_EQ(message(flat + "</graph></graphml>", ab), "agents[0].start: unknown node 'a'");  // parsed to the end
  // what the adversarial review found: a DTD hid tags from the nesting scan
  // (a crash), keys and values given twice, names that are not UTF-8
  EXPECT_EQ(message("<!DOCTYPE g [ <!ENTITY e \"</a></a>\"> ]><graphml>" + deep, ab),
            "x.graphml: DTD declarations (<!DOCTYPE>, <!ENTITY>) are not supported");
  EXPECT_EQ(message("<graphml></a></a>" + deep, ab), "x.graphml: </a> closes <graphml>");
  EXPECT_EQ(message("</graphml>", ab), "x.graphml: a closing tag without its opening tag");
  EXPECT_EQ(message("<graphml/><graphml/>", ab), "x.graphml: more than one root element");
  EXPECT_EQ(message("<graphml>" + key + key + "<graph><node id=\"a\"/></graph></graphml>", ab),
            "x.graphml: duplicate <key> id 'w'");
  EXPECT_EQ(message(doc(R"(<node id="a"/><node id="b"/><edge source="a" target="b"><data key="w">1</data><data key="w">7</data></edge>)"), ab),
            "x.graphml edge 0 (a - b): two values for 'weight'");
  EXPECT_EQ(message(doc("<node id=\"a\xff\"/><node id=\"b\"/>"), ab),
            "x.graphml node 0 ('a\\xff'): the name is not valid UTF-8");
}

TEST(GraphIo, InsideEdgeHandoverIsNamedWithItsOffset) {
  // s -1- m -1- y; slow at s (speed 1), fast at y (speed 3): they meet
  // inside edge s-m at 1/2 from s at time 1/2; the fast one is at y at 1.
  const Graph_instance g = parse_graph_json(
      R"({"nodes": ["s", "m", "y"], "edges": [["s", "m", 1], ["m", "y", 1]],
          "agents": [{"id": "slow", "start": "s", "speed": 1}, {"id": "fast", "start": "y", "speed": 3}],
          "source": "s", "target": "y"})");
  const Graph_delivery d = solve(g);
  replay(g, d);
  const nlohmann::json j = nlohmann::json::parse(to_json(g, d));
  EXPECT_EQ(j["delivery_time"]["lower"], "1");
  EXPECT_EQ(j["chain"], nlohmann::json({"slow", "fast"}));
  EXPECT_EQ(j["handovers"][0]["edge"], nlohmann::json({{"u", "s"}, {"v", "m"}, {"offset", "0.5"}}));
  EXPECT_EQ(j["handovers"][0]["time"]["lower"], "0.5");
  // nodes only: the fast one walks to s and back (2/3 + 2/3)
  EXPECT_EQ(solve(g, false).time, Rational(4, 3));
}

std::string message(const std::string& text) {
  try {
    parse_graph_json(text);
  } catch (const Input_error& e) {
    return e.what();
  }
  return "no error";
}

std::string dimacs_message(const std::string& gr, const std::string& agents) {
  std::istringstream in(gr);
  try {
    parse_dimacs(in, "g.gr", agents);
  } catch (const Input_error& e) {
    return e.what();
  }
  return "no error";
}

// Pictures of degenerate drawings: nodes all at one point are drawn around
// it (no NaN coordinates); a node without coordinates is refused by name.
TEST(GraphIo, SvgOfOnePointAndOfMissingCoordinates) {
  const std::string agents = R"("agents": [{"start": "a", "speed": 1}], "source": "a", "target": "b")";
  const Graph_instance one = parse_graph_json(
      R"({"nodes": [{"id": "a", "x": 3, "y": 3}, {"id": "b", "x": 3, "y": 3}], "edges": [["a", "b", 1]], )" + agents + "}");
  const std::string svg = render_graph_svg(one, fast_delivery(2, one.edges, one.agents, one.source, one.target));
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_NE(svg.find("<circle"), std::string::npos);
  const Graph_instance partial = parse_graph_json(
      R"({"nodes": [{"id": "a", "x": 0, "y": 0}, "b"], "edges": [["a", "b", 1]], )" + agents + "}");
  try {
    render_graph_svg(partial, fast_delivery(2, partial.edges, partial.agents, partial.source, partial.target));
    ADD_FAILURE() << "drawn";
  } catch (const Input_error& e) {
    EXPECT_EQ(std::string(e.what()), "--svg: node 'b' has no coordinates");
  }
}

TEST(GraphIo, MalformedFilesAreNamed) {
  const std::string agents = R"("agents": [{"start": 0, "speed": 1}], "source": 0, "target": 1)";
  EXPECT_EQ(message(R"({"nodes": 2, "edges": [[0, 5, 1]], )" + agents + "}"), "edges[0][1]: unknown node '5'");
  EXPECT_EQ(message(R"({"nodes": 2, "edges": [[0, 1, -1]], )" + agents + "}"),
            "edges[0][2]: must be positive, got -1");
  EXPECT_EQ(message(R"({"nodes": 2, "edges": [{"u": 0, "v": 1, "length": "0"}], )" + agents + "}"),
            "edges[0].length: must be positive, got 0");
  EXPECT_EQ(message(R"({"nodes": 2, "edges": [], "agents": [{"start": 0, "speed": 1}], "source": 0})"),
            "target: missing");
  EXPECT_EQ(message(R"({"nodes": ["a", "a"], "edges": [], "agents": [], "source": "a", "target": "a"})"),
            "nodes[1]: duplicate node id 'a'");
  EXPECT_EQ(message(R"({"nodes": 2, "edges": [], "agents": [{"id": "x", "start": 0, "speed": 1},
                       {"id": "x", "start": 1, "speed": 2}], "source": 0, "target": 1})"),
            "agents[1].id: duplicate id 'x'");
  EXPECT_EQ(message(R"({"nodes": 2, "edges": [], "agents": [{"start": 0, "speed": "1/0"}], "source": 0, "target": 1})")
                .rfind("agents[0].speed: ", 0),
            0u);
  EXPECT_EQ(message(R"({"nodes": 2, "edges": [], "agents": [{"start": 0, "speed": 1, "colour": 1}], "source": 0, "target": 1})"),
            "agents[0].colour: unknown field");
  EXPECT_EQ(message(R"({"nodes": 2, "edges": [], "agents": [], "source": 0, "target": 1})"),
            "agents: at least one agent is required");
  EXPECT_EQ(message(R"({"nodes": 0, "edges": []})").rfind("nodes: expected a count from 1", 0), 0u);
  EXPECT_EQ(message(R"({"nodes": 2, "nodes": 3})"), "input: duplicate field 'nodes'");
  EXPECT_EQ(message("[1]"), "input: expected a JSON object");
  EXPECT_EQ(message("{").rfind("input: malformed JSON at byte", 0), 0u);
  EXPECT_EQ(message(std::string(40, '[')), "input: JSON nested deeper than 32 levels");

  const std::string ag = R"({"source": 1, "target": 2, "agents": [{"start": 1, "speed": 1}]})";
  EXPECT_EQ(dimacs_message("p sp 2 1\na 1 2 3\n", ag), "no error");
  EXPECT_EQ(dimacs_message("c x\r\np sp 2 1\r\na 1 2 3\r\n", ag), "no error");  // CRLF
  EXPECT_EQ(dimacs_message("a 1 2 3\n", ag), "g.gr line 1: an arc before the problem line 'p sp NODES ARCS'");
  EXPECT_EQ(dimacs_message("p sp 2 1\na 1 3 3\n", ag), "g.gr line 2: node 3 out of range 1..2");
  EXPECT_EQ(dimacs_message("p sp 2 1\na 1 2 0\n", ag), "g.gr line 2: arc length must be positive, got 0");
  EXPECT_EQ(dimacs_message("p sp 2 1\na 1 2 3 4\n", ag), "g.gr line 2: unexpected '4' at the end");
  EXPECT_EQ(dimacs_message("p sp 2 2\na 1 2 3\n", ag), "g.gr: 1 arcs, the problem line says 2");
  EXPECT_EQ(dimacs_message("p sp 2 1\na 1 2 3\na 2 1 3\n", ag), "g.gr line 3: more arcs than the 1 of the problem line");
  EXPECT_EQ(dimacs_message("p max 2 1\n", ag), "g.gr line 1: expected the problem line 'p sp NODES ARCS'");
  EXPECT_EQ(dimacs_message("p sp x 1\n", ag), "g.gr line 1: expected a node count, got 'x'");
  EXPECT_EQ(dimacs_message("", ag), "g.gr: no problem line 'p sp NODES ARCS'");
  EXPECT_EQ(dimacs_message("p sp 2 1\na 1 2 3\n", R"({"source": 1, "target": 3, "agents": [{"start": 1, "speed": 1}]})"),
            "target: unknown node '3'");
  EXPECT_EQ(dimacs_message("p sp 2 1\na 1 2 3\n", R"({"source": 1, "agents": [{"start": 1, "speed": 1}]})"),
            "target: missing");
  EXPECT_THROW(to_dimacs(parse_graph_json(R"({"nodes": 2, "edges": [[0, 1, "1/2"]], )" + agents + "}")),
               Input_error);
}

}  // namespace
}  // namespace ponyx
