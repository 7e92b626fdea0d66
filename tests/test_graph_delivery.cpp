// SPDX-License-Identifier: LGPL-3.0-or-later
// Fast delivery on graphs against an independent brute force: every ordered
// sequence of distinct agents (any speeds), handovers restricted to the
// nodes of the graph with each edge cut into K equal pieces, each sequence
// solved by its own multi-source Dijkstra (O(n^2), written here, not Boost).
// K = 1 is exactly the node-handover model; K > 1 gives feasible schedules
// of the full model, so the full algorithm must never be slower, and it
// must be within the discretisation error of them.
#include "solvers/graph_delivery_internal.hpp"

#include <ponyx/error.hpp>
#include <ponyx/graph_delivery.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <optional>
#include <random>

namespace ponyx {
namespace {

struct Brute_graph {
  std::size_t n = 0;
  std::vector<std::vector<std::pair<std::size_t, Rational>>> adj;
};

Brute_graph subdivide(std::size_t n, const std::vector<Graph_edge>& edges, int K) {
  Brute_graph b;
  b.n = n;
  b.adj.resize(n);
  auto link = [&](std::size_t u, std::size_t v, const Rational& l) {
    b.adj[u].push_back({v, l});
    b.adj[v].push_back({u, l});
  };
  for (const Graph_edge& e : edges) {
    Rational piece = e.length / K;
    std::size_t prev = e.u;
    for (int i = 1; i < K; ++i) {
      b.adj.emplace_back();
      std::size_t mid = b.n++;
      link(prev, mid, piece);
      prev = mid;
    }
    link(prev, e.v, piece);
  }
  return b;
}

// Dijkstra with initial labels (nullopt: not a source); costs divided by v.
std::vector<std::optional<Rational>> spread(const Brute_graph& b, std::vector<std::optional<Rational>> label,
                                            const Rational& v) {
  std::vector<char> done(b.n, 0);
  for (;;) {
    std::optional<std::size_t> u;
    for (std::size_t i = 0; i < b.n; ++i)
      if (!done[i] && label[i] && (!u || *label[i] < *label[*u])) u = i;
    if (!u) return label;
    done[*u] = 1;
    for (const auto& [w, l] : b.adj[*u]) {
      Rational t = *label[*u] + l / v;
      if (!label[w] || t < *label[w]) label[w] = t;
    }
  }
}

std::optional<Rational> brute_force(std::size_t n, const std::vector<Graph_edge>& edges,
                                    const std::vector<Graph_agent>& agents, std::size_t s, std::size_t y, int K) {
  if (s == y) return Rational(0);  // the package is already there
  Brute_graph b = subdivide(n, edges, K);
  std::vector<std::vector<std::optional<Rational>>> a;
  for (const Graph_agent& ag : agents) {
    std::vector<std::optional<Rational>> start(b.n);
    start[ag.start] = ag.release;
    a.push_back(spread(b, start, ag.speed));
  }
  std::optional<Rational> best;
  const std::size_t k = agents.size();
  for (unsigned mask = 1; mask < (1u << k); ++mask) {
    std::vector<std::size_t> seq;
    for (std::size_t j = 0; j < k; ++j)
      if (mask & (1u << j)) seq.push_back(j);
    do {
      std::vector<std::optional<Rational>> f(b.n);
      f[s] = Rational(0);  // the package lies at s
      for (std::size_t j : seq) {
        std::vector<std::optional<Rational>> pick(b.n);
        for (std::size_t z = 0; z < b.n; ++z)
          if (f[z] && a[j][z]) pick[z] = std::max(*f[z], *a[j][z]);
        f = spread(b, pick, agents[j].speed);
      }
      if (f[y] && (!best || *f[y] < *best)) best = f[y];
    } while (std::next_permutation(seq.begin(), seq.end()));
  }
  return best;
}

Rational rnd(std::mt19937_64& g, long lo, long hi, long den) {
  Rational q(lo + static_cast<long>(g() % static_cast<unsigned long>(hi - lo + 1)), den);
  q.canonicalize();
  return q;
}

struct Random_case {
  std::size_t n;
  std::vector<Graph_edge> edges;
  std::vector<Graph_agent> agents;
};

Random_case random_case(std::mt19937_64& g) {
  Random_case c;
  c.n = 3 + g() % 4;
  for (std::size_t v = 1; v < c.n; ++v) c.edges.push_back({static_cast<std::size_t>(g() % v), v, rnd(g, 1, 12, 2)});
  for (int extra = static_cast<int>(g() % 3); extra > 0; --extra) {
    std::size_t u = g() % c.n, v = g() % c.n;
    if (u != v) c.edges.push_back({u, v, rnd(g, 1, 12, 2)});
  }
  std::size_t k = 2 + g() % 3;
  for (std::size_t j = 0; j < k; ++j)
    c.agents.push_back({"a" + std::to_string(j), static_cast<std::size_t>(g() % c.n), rnd(g, 1, 9, 2),
                        j == 0 ? Rational(0) : rnd(g, 0, 2, 2)});
  return c;
}

// Replays a schedule: the package's legs follow each other, and every agent
// can reach the start of each of its legs in time (walking from its start or
// from the end of its previous leg along shortest paths of the graph).
void expect_feasible(const Random_case& c, const Graph_delivery& r, std::size_t s, std::size_t y) {
  Brute_graph b = subdivide(c.n, c.edges, 1);
  auto dist_from = [&](std::size_t u) { return spread(b, [&] { std::vector<std::optional<Rational>> l(b.n); l[u] = Rational(0); return l; }(), 1); };
  auto has_edge = [&](std::size_t u, std::size_t v, const Rational& l) {
    for (const Graph_edge& e : c.edges)
      if (((e.u == u && e.v == v) || (e.u == v && e.v == u)) && e.length == l) return true;
    return false;
  };
  // A place: a node (l = 0) or the point at `offset` from u on an edge (u, v) of length l.
  struct Place {
    std::size_t u, v;
    Rational l, offset;
  };
  auto distance = [&](const Place& p, const Place& q) {
    std::optional<Rational> best;
    if (p.l != 0 && p.u == q.u && p.v == q.v && p.l == q.l) best = abs(p.offset - q.offset);
    for (auto [a, ca] : {std::make_pair(p.u, p.offset), std::make_pair(p.v, Rational(p.l - p.offset))}) {
      auto d = dist_from(a);
      for (auto [b2, cb] : {std::make_pair(q.u, q.offset), std::make_pair(q.v, Rational(q.l - q.offset))}) {
        if (!d[b2]) continue;
        Rational t = ca + *d[b2] + cb;
        if (!best || t < *best) best = t;
      }
    }
    return *best;
  };
  std::size_t at = s;
  Rational package_time = 0, offset = 0;
  std::vector<std::optional<std::pair<Place, Rational>>> last(c.agents.size());  // where, when
  for (const Graph_leg& leg : r.legs) {
    EXPECT_EQ(leg.enter_offset, offset);  // the package continues where it was
    if (leg.enter_offset == 0) {
      EXPECT_EQ(leg.u, at);
    }
    EXPECT_GE(leg.depart, package_time);
    const Graph_agent& ag = c.agents[leg.agent];
    Place start{leg.u, leg.v, leg.length, leg.enter_offset};
    auto [from, free] = last[leg.agent] ? *last[leg.agent] : std::make_pair(Place{ag.start, ag.start, 0, 0}, ag.release);
    EXPECT_LE(free + distance(from, start) / ag.speed, leg.depart) << "agent " << leg.agent << " cannot be there";
    EXPECT_TRUE(has_edge(leg.u, leg.v, leg.length));
    EXPECT_EQ(leg.arrive, leg.depart + (leg.exit_offset - leg.enter_offset) / ag.speed);
    package_time = leg.arrive;
    last[leg.agent] = std::make_pair(Place{leg.u, leg.v, leg.length, leg.exit_offset}, leg.arrive);
    if (leg.exit_offset == leg.length) {
      at = leg.v;
      offset = 0;
    } else {
      offset = leg.exit_offset;
    }
  }
  EXPECT_EQ(at, y);
  if (!r.legs.empty()) {
    EXPECT_EQ(package_time, r.time);
  }
}

TEST(GraphDelivery, OneEdgeHandoverInside) {
  // s --1-- y; slow agent (speed 1) at s, fast (3) at y: they meet at 1/4 at
  // time 1/4 and the fast one is back at y at 1/4 + (3/4)/3 = 1/2. Handovers
  // at nodes only: min(slow walks: 1, fast fetches: 2/3) = 2/3.
  std::vector<Graph_edge> e{{0, 1, 1}};
  std::vector<Graph_agent> a{{"slow", 0, 1}, {"fast", 1, 3}};
  Graph_delivery full = fast_delivery(2, e, a, 0, 1);
  EXPECT_EQ(full.time, Rational(1, 2));
  ASSERT_EQ(full.handovers.size(), 1u);
  EXPECT_EQ(full.handovers[0].offset, Rational(1, 4));
  EXPECT_EQ(full.handovers[0].time, Rational(1, 4));
  EXPECT_EQ(fast_delivery(2, e, a, 0, 1, {false}).time, Rational(2, 3));
}

TEST(GraphDelivery, AgainstBruteForceOnRandomGraphs) {
  std::mt19937_64 g(20261214);
  int inside_helped = 0, cases = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Random_case c = random_case(g);
    std::size_t s = g() % c.n, y = g() % c.n;
    Graph_delivery node_only = fast_delivery(c.n, c.edges, c.agents, s, y, {false});
    Graph_delivery full = fast_delivery(c.n, c.edges, c.agents, s, y);
    std::optional<Rational> b1 = brute_force(c.n, c.edges, c.agents, s, y, 1);
    ASSERT_EQ(node_only.reachable, b1.has_value());
    if (!b1) continue;
    ++cases;
    EXPECT_EQ(node_only.time, *b1) << trial;  // the node model, exactly
    EXPECT_LE(full.time, node_only.time);
    expect_feasible(c, node_only, s, y);
    expect_feasible(c, full, s, y);
    Rational lmax = 0, vmin = c.agents[0].speed;
    for (const Graph_edge& e : c.edges) lmax = std::max(lmax, e.length);
    for (const Graph_agent& ag : c.agents) vmin = std::min(vmin, ag.speed);
    for (int K : {2, 4, 8}) {
      std::optional<Rational> bk = brute_force(c.n, c.edges, c.agents, s, y, K);
      EXPECT_LE(full.time, *bk) << trial << " K=" << K;  // brute force: feasible schedules
      // Moving each of <= k handovers to the nearest cut point costs at most
      // l/(2K) walking each way for both agents involved.
      EXPECT_LE(*bk - full.time, Rational(static_cast<long>(2 * c.agents.size())) * lmax / (K * vmin))
          << trial << " K=" << K;
    }
    inside_helped += full.time < node_only.time;
  }
  EXPECT_GT(cases, 300);
  EXPECT_GE(inside_helped, 15);  // the sample exercises handovers inside edges
}

// Larger random graphs, beyond the brute force: the engine (fronts, filtered
// times) against the reference engine (every agent at every state, times
// in rationals), exactly; lengths integer or rational, releases, repeated
// speeds. Each schedule is replayed.
Random_case larger_case(std::mt19937_64& g, bool integer) {
  Random_case c;
  c.n = 10 + g() % 60;
  const long den = integer ? 1 : 1 + static_cast<long>(g() % 6);
  for (std::size_t v = 1; v < c.n; ++v) c.edges.push_back({static_cast<std::size_t>(g() % v), v, rnd(g, 1, 40, den)});
  for (std::size_t extra = c.n; extra > 0; --extra) {
    std::size_t u = g() % c.n, v = g() % c.n;
    if (u != v) c.edges.push_back({u, v, rnd(g, 1, 40, den)});
  }
  const std::size_t k = 1 + g() % 24;
  for (std::size_t j = 0; j < k; ++j)
    c.agents.push_back({"a" + std::to_string(j), static_cast<std::size_t>(g() % c.n), rnd(g, 1, 8, 1 + g() % 3),
                        g() % 3 == 0 ? rnd(g, 0, 30, 2) : Rational(0)});
  return c;
}

TEST(GraphDelivery, EngineAgreesWithTheReference) {
  std::mt19937_64 g(20261223);
  int cases = 0, inside = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Random_case c = larger_case(g, trial % 2 == 0);
    const std::size_t s = g() % c.n, y = g() % c.n;
    for (bool inside_edges : {false, true}) {
      const Graph_delivery fast = fast_delivery(c.n, c.edges, c.agents, s, y, {inside_edges});
      const Graph_delivery ref = internal::fast_delivery_reference(c.n, c.edges, c.agents, s, y, {inside_edges});
      ASSERT_EQ(fast.reachable, ref.reachable) << trial;
      if (!ref.reachable) continue;
      EXPECT_EQ(fast.time, ref.time) << trial << (inside_edges ? " inside" : " nodes");
      if (trial % 5 == 0) expect_feasible(c, fast, s, y);
      cases += inside_edges;
      inside += inside_edges && !fast.handovers.empty() && fast.handovers.front().offset != 0;
    }
  }
  EXPECT_GT(cases, 400);
  EXPECT_GT(inside, 20);  // handovers inside edges are exercised
}

TEST(GraphDelivery, EngineOutsideTheFilterAndTheScale) {
  // Speeds of 10^-300 put the weights beyond the double filter (exact
  // comparisons only); denominators whose lcm passes 2^62 send the input to
  // the reference engine. Both give the reference's times.
  std::mt19937_64 g(7);
  for (int trial = 0; trial < 40; ++trial) {
    Random_case c = larger_case(g, true);
    const std::size_t s = g() % c.n, y = g() % c.n;
    if (trial % 2 == 0) {
      for (Graph_agent& a : c.agents) a.speed *= Rational(1, Integer("1" + std::string(300, '0')));
    } else {
      long p = 2;
      for (Graph_edge& e : c.edges) {
        e.length /= Rational(p);
        p = p * 3 % 1000003 + 2;
      }
    }
    const Graph_delivery fast = fast_delivery(c.n, c.edges, c.agents, s, y);
    const Graph_delivery ref = internal::fast_delivery_reference(c.n, c.edges, c.agents, s, y);
    ASSERT_EQ(fast.reachable, ref.reachable) << trial;
    if (ref.reachable) {
      EXPECT_EQ(fast.time, ref.time) << trial;
    }
  }
}

// Grids with many agents of repeated speeds: long fronts, many ties of
// exactly equal times (integer lengths), inside-edge cascades.
TEST(GraphDelivery, EngineAgreesOnGridsWithManyAgents) {
  std::mt19937_64 g(424242);
  for (int trial = 0; trial < 30; ++trial) {
    const std::size_t side = 6 + g() % 10, n = side * side;
    std::vector<Graph_edge> edges;
    for (std::size_t i = 0; i < side; ++i)
      for (std::size_t j = 0; j < side; ++j) {
        if (j + 1 < side) edges.push_back({i * side + j, i * side + j + 1, rnd(g, 2, 6, 1)});
        if (i + 1 < side && g() % 4 != 0) edges.push_back({i * side + j, (i + 1) * side + j, rnd(g, 2, 6, 1)});
      }
    std::vector<Graph_agent> agents;
    for (std::size_t a = 0, k = 5 + g() % 60; a < k; ++a)
      agents.push_back({"a" + std::to_string(a), static_cast<std::size_t>(g() % n), rnd(g, 1, 4, 1),
                        a % 7 == 3 ? rnd(g, 1, 9, 1) : Rational(0)});
    const std::size_t s = g() % n, y = g() % n;
    const Graph_delivery fast = fast_delivery(n, edges, agents, s, y);
    const Graph_delivery ref = internal::fast_delivery_reference(n, edges, agents, s, y);
    ASSERT_EQ(fast.reachable, ref.reachable) << trial;
    if (ref.reachable) {
      EXPECT_EQ(fast.time, ref.time) << trial;
    }
  }
}

TEST(GraphDelivery, CompactEdgesKeepLengthsExact) {
  // One denominator, then new ones (every length scaled to the lcm), then
  // one whose lcm passes 2^62 (rationals from then on): every length reads
  // back exactly, and the delivery is the same as from the vector.
  std::vector<Graph_edge> list{{0, 1, Rational(3)}, {1, 2, Rational(5, 2)}, {2, 3, Rational(7, 6)}};
  Graph_edges edges(list);
  EXPECT_TRUE(edges.compact());
  EXPECT_EQ(edges.denominator(), 6);
  EXPECT_EQ(edges.scaled(1), 15);
  edges.push_back(3, 4, 9);
  list.push_back({3, 4, Rational(9)});
  for (std::size_t i = 0; i < list.size(); ++i) EXPECT_EQ(edges.length(i), list[i].length);
  Rational huge(1, Integer("1000000000000000000000007"));
  list.push_back({4, 5, huge});
  edges.push_back(list.back());
  EXPECT_FALSE(edges.compact());
  for (std::size_t i = 0; i < list.size(); ++i) {
    EXPECT_EQ(edges[i].length, list[i].length) << i;
    EXPECT_EQ(edges[i].u, list[i].u);
  }
  const std::vector<Graph_agent> agents{{"a", 0, 1}, {"b", 5, 3}};
  EXPECT_EQ(fast_delivery(6, edges, agents, 0, 5).time, fast_delivery(6, list, agents, 0, 5).time);
  EXPECT_EQ(fast_delivery(6, edges, agents, 0, 5).time,
            internal::fast_delivery_reference(6, list, agents, 0, 5).time);
}

TEST(GraphDelivery, DegenerateAndBadInput) {
  std::vector<Graph_edge> e{{0, 1, 2}, {1, 2, 2}};
  std::vector<Graph_agent> a{{"x", 0, 1}};
  EXPECT_EQ(fast_delivery(3, e, a, 1, 1).time, 0);          // s = y
  EXPECT_EQ(fast_delivery(3, e, a, 0, 2).time, 4);          // one agent walks
  EXPECT_FALSE(fast_delivery(4, e, a, 0, 3).reachable);     // y unreachable
  std::vector<Graph_agent> same{{"p", 0, 2}, {"q", 0, 2}};  // equal speeds, same place
  EXPECT_EQ(fast_delivery(3, e, same, 0, 2).time, 2);
  EXPECT_THROW(fast_delivery(3, {{0, 1, 0}}, a, 0, 1), Input_error);
  EXPECT_THROW(fast_delivery(3, e, {{"z", 0, 0}}, 0, 1), Input_error);
  EXPECT_THROW(fast_delivery(3, e, a, 0, 7), Input_error);
}

}  // namespace
}  // namespace ponyx
