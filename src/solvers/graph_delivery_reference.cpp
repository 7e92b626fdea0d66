// SPDX-License-Identifier: LGPL-3.0-or-later
// The reference fast delivery on a graph (solvers/graph_delivery_internal.hpp):
// every agent's arrival times from Boost.Graph's Dijkstra (one full run per
// agent, exact distances, in 64-bit integers when the lengths are integers),
// then a Dijkstra over package states (node, carrier) in rationals with
// dominance pruning that scans all k agents at every state:
// O(k (n k log(nk) + m k^2)) in the worst case. It serves inputs the fast
// engine cannot scale to 64-bit integers, and the tests as an oracle.
#include "solvers/graph_delivery_internal.hpp"

#include <ponyx/error.hpp>
#include <ponyx/graph_delivery.hpp>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <queue>
#include <unordered_map>

namespace ponyx {
namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, Rational>>;

using Takeover = internal::Graph_takeover;

// How the package reached a node: along edge (from -> node), carried from
// `from` by `carrier` leaving at `depart`, then taken over inside the edge.
struct Arrival {
  std::size_t from = 0, carrier = 0;
  Rational length, depart;
  std::vector<Takeover> takeovers;
};

}  // namespace

void internal::append_edge_legs(std::vector<Graph_leg>& legs, const std::vector<Graph_agent>& agents,
                                std::size_t carrier, std::size_t tail, std::size_t head, const Rational& length,
                                Rational depart, const std::vector<Graph_takeover>& takeovers) {
  Rational from_offset = 0;
  for (const Graph_takeover& tk : takeovers) {
    // a takeover where the piece starts (at the tail, at once) leaves no leg
    if (tk.offset != from_offset)
      legs.push_back({carrier, tail, head, length, from_offset, tk.offset, depart,
                      depart + (tk.offset - from_offset) / agents[carrier].speed});
    carrier = tk.agent;
    from_offset = tk.offset;
    depart = tk.time;
  }
  legs.push_back({carrier, tail, head, length, from_offset, length, depart,
                  depart + (length - from_offset) / agents[carrier].speed});
}

void internal::chain_from_legs(Graph_delivery& r) {
  for (const Graph_leg& leg : r.legs) {
    if (r.chain.empty() || r.chain.back() != leg.agent) {
      if (!r.chain.empty()) r.handovers.push_back({r.chain.back(), leg.agent, leg.u, leg.v, leg.enter_offset, leg.depart});
      r.chain.push_back(leg.agent);
    }
  }
}

void internal::check_graph_input(std::size_t n, const Graph_edges& edges, const std::vector<Graph_agent>& agents,
                                 std::size_t s, std::size_t y) {
  if (n == 0) throw Input_error("graph: at least one node");
  if (s >= n || y >= n) throw Input_error("graph: source or target out of range");
  if (agents.empty()) throw Input_error("graph: at least one agent");
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (edges.u(e) >= n || edges.v(e) >= n) throw Input_error("graph: edge " + std::to_string(e) + " out of range");
    if (edges.compact() ? edges.scaled(e) <= 0 : edges.length(e) <= 0)
      throw Input_error("graph: edge " + std::to_string(e) + " length must be positive");
  }
  for (std::size_t j = 0; j < agents.size(); ++j) {
    if (agents[j].start >= n) throw Input_error("graph: agent " + std::to_string(j) + " start out of range");
    if (agents[j].speed <= 0) throw Input_error("graph: agent " + std::to_string(j) + " speed must be positive");
    if (agents[j].release < 0) throw Input_error("graph: agent " + std::to_string(j) + " release must be >= 0");
  }
}

Graph_delivery internal::fast_delivery_reference(std::size_t n, const std::vector<Graph_edge>& edges,
                                                 const std::vector<Graph_agent>& agents, std::size_t s,
                                                 std::size_t y, const Graph_delivery_options& options) {
  check_graph_input(n, Graph_edges(edges), agents, s, y);
  Graph g(n);
  Rational total = 1;
  for (const Graph_edge& ed : edges) {
    boost::add_edge(ed.u, ed.v, ed.length, g);
    total += ed.length;
  }
  // a_j(u) = release_j + dist(start_j, u)/v_j. Integer lengths whose sum
  // fits in 62 bits: the distances in 64-bit integers (exact), the times
  // formed when asked; otherwise rational distances.
  const std::size_t k = agents.size();
  bool integer = total < Rational(Integer(1) << 62);
  for (const Graph_edge& ed : edges) integer = integer && ed.length.get_den() == 1;
  std::vector<std::vector<std::int64_t>> di;           // -1: unreachable
  std::vector<std::vector<std::optional<Rational>>> a;  // the rational path
  if (integer) {
    using Int_graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                            boost::property<boost::edge_weight_t, std::int64_t>>;
    Int_graph gi(n);
    for (const Graph_edge& ed : edges) boost::add_edge(ed.u, ed.v, ed.length.get_num().get_si(), gi);
    const std::int64_t inf = std::numeric_limits<std::int64_t>::max();
    di.assign(k, std::vector<std::int64_t>(n));
    for (std::size_t j = 0; j < k; ++j) {
      std::vector<std::int64_t>& dist = di[j];
      boost::dijkstra_shortest_paths(
          gi, agents[j].start,
          boost::distance_map(boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, gi)))
              .distance_inf(inf)
              .distance_zero(std::int64_t{0}));
      for (std::int64_t& d : dist)
        if (d == inf) d = -1;
    }
  } else {
    // `total` exceeds every path: unreachable.
    a.assign(k, std::vector<std::optional<Rational>>(n));
    for (std::size_t j = 0; j < k; ++j) {
      std::vector<Rational> dist(n);
      boost::dijkstra_shortest_paths(
          g, agents[j].start,
          boost::distance_map(boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, g)))
              .distance_inf(total)
              .distance_zero(Rational(0)));
      for (std::size_t u = 0; u < n; ++u)
        if (dist[u] < total) a[j][u] = agents[j].release + dist[u] / agents[j].speed;
    }
  }
  const auto reaches = [&](std::size_t j, std::size_t u) { return integer ? di[j][u] >= 0 : a[j][u].has_value(); };
  const auto arrival = [&](std::size_t j, std::size_t u) -> Rational {
    return integer ? agents[j].release + Rational(di[j][u]) / agents[j].speed : *a[j][u];
  };
  // Speed ranks (equal speeds, equal ranks): integer comparisons below.
  std::vector<int> rank(k);
  {
    std::vector<std::size_t> order(k);
    for (std::size_t j = 0; j < k; ++j) order[j] = j;
    std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return agents[p].speed < agents[q].speed; });
    for (std::size_t i = 0; i < k; ++i)
      rank[order[i]] = i > 0 && agents[order[i]].speed == agents[order[i - 1]].speed ? rank[order[i - 1]]
                                                                                      : static_cast<int>(i);
  }

  // Package states (u, c): at node u, carried by agent c. By the relay-chain
  // lemma (docs/math.md §1) some optimal delivery hands over to strictly faster
  // agents only, so every agent carries one contiguous stretch and its
  // first pick-up time is max(E, a_c(u)): each reconstructed schedule is
  // feasible by construction. Transitions: hand over at u to a faster
  // agent; carry along an edge, with head-on takeovers by faster agents
  // inside it. The package lies at s from time 0 (state "no carrier").
  // Dominance: a state (u, c') settled earlier with v_c' >= v_c makes
  // (u, c) useless (c' can follow any continuation of c at least as fast,
  // handing over to the same faster agents), so at each node the settled
  // carriers get strictly faster and the states are kept sparse.
  const std::size_t none = k;
  const auto rank_of = [&](std::size_t c) { return c == none ? -1 : rank[c]; };
  std::vector<int> best_rank(n, -2);  // the fastest carrier settled at u
  struct State {
    std::size_t u, c;
    Rational E;
    std::uint32_t prev = 0;  // previous state
    std::uint32_t via = 0;   // edge moves: 1 + index into `vias`
    bool settled = false;
  };
  std::vector<State> states;
  std::vector<Arrival> vias;
  std::unordered_map<std::uint64_t, std::uint32_t> index;  // u (k + 1) + c -> state
  using Item = std::pair<Rational, std::uint32_t>;
  auto later = [](const Item& p, const Item& q) { return p.first > q.first; };
  std::priority_queue<Item, std::vector<Item>, decltype(later)> open(later);
  auto offer = [&](std::size_t u, std::size_t c, const Rational& t, std::uint32_t prev,
                   std::optional<Arrival> via) {
    if (rank_of(c) <= best_rank[u]) return;  // dominated by a state settled earlier
    const std::uint64_t key = static_cast<std::uint64_t>(u) * (k + 1) + c;
    auto [it, fresh] = index.emplace(key, static_cast<std::uint32_t>(states.size()));
    if (fresh) {
      if (states.size() >= std::numeric_limits<std::uint32_t>::max())
        throw Budget_error("graph: more than 2^32 package states");
      states.push_back({u, c, t, prev, 0, false});
    } else {
      State& st = states[it->second];
      if (st.settled || !(t < st.E)) return;
      st.E = t;
      st.prev = prev;
    }
    State& st = states[it->second];
    if (via) {
      vias.push_back(std::move(*via));
      st.via = static_cast<std::uint32_t>(vias.size());
    } else {
      st.via = 0;
    }
    open.push({t, it->second});
  };
  offer(s, none, Rational(0), 0, std::nullopt);
  Graph_delivery r;
  std::optional<std::uint32_t> goal;
  std::vector<char> node_seen(n, 0);
  while (!open.empty()) {
    auto [t, id] = open.top();
    open.pop();
    if (states[id].settled || t != states[id].E) continue;
    const std::size_t u = states[id].u, c = states[id].c;
    if (rank_of(c) <= best_rank[u]) continue;  // dominated
    states[id].settled = true;
    best_rank[u] = rank_of(c);
    if (!node_seen[u]) node_seen[u] = 1, ++r.settled;
    if (u == y) {
      goal = id;
      break;
    }
    // Hand over at u to a faster agent (any agent when nobody carries yet).
    for (std::size_t j = 0; j < k; ++j)
      if (rank[j] > rank_of(c) && rank[j] > best_rank[u] && reaches(j, u))
        offer(u, j, std::max(t, arrival(j, u)), id, std::nullopt);
    if (c == none) continue;
    for (auto [ei, ee] = boost::out_edges(u, g); ei != ee; ++ei) {
      const std::size_t w = boost::target(*ei, g);
      const Rational& l = boost::get(boost::edge_weight, g, *ei);
      Arrival via{u, c, l, t, {}};
      // The package moves from u towards w: at `pos` at time `now`.
      Rational pos = 0, now = t, speed = agents[c].speed;
      std::size_t carrier = c;
      while (options.inside_edges) {
        std::optional<std::size_t> best;
        Rational best_time, reach_w = now + (l - pos) / speed;
        for (std::size_t j = 0; j < k; ++j) {
          if (rank[j] <= rank[carrier] || !reaches(j, w)) continue;
          const Rational aw = arrival(j, w);
          if (!(aw < reach_w)) continue;
          // j walks from w towards the package and meets it head-on at
          // (l - pos + now v + a_j(w) v_j)/(v + v_j), or at once if earlier.
          Rational meet = (l - pos + now * speed + aw * agents[j].speed) / (speed + agents[j].speed);
          if (meet < now) meet = now;
          if (!best || meet < best_time || (meet == best_time && agents[j].speed > agents[*best].speed))
            best = j, best_time = meet;
        }
        if (!best) break;
        pos += (best_time - now) * speed;
        now = best_time;
        speed = agents[*best].speed;
        carrier = *best;
        via.takeovers.push_back({*best, now, pos});
      }
      if (rank_of(carrier) <= best_rank[w]) continue;
      offer(w, carrier, now + (l - pos) / speed, id, std::move(via));
    }
  }
  if (!goal) return r;
  r.reachable = true;
  r.time = states[*goal].E;
  // The route, from y back to s.
  std::vector<std::vector<Graph_leg>> per_edge;  // from y back to s; each in order
  for (std::uint32_t st = *goal; st != 0; st = states[st].prev) {
    if (!states[st].via) continue;
    const Arrival& h = vias[states[st].via - 1];
    std::vector<Graph_leg> legs;
    internal::append_edge_legs(legs, agents, h.carrier, h.from, states[st].u, h.length, h.depart, h.takeovers);
    per_edge.push_back(std::move(legs));
  }
  for (auto it = per_edge.rbegin(); it != per_edge.rend(); ++it)
    r.legs.insert(r.legs.end(), it->begin(), it->end());
  internal::chain_from_legs(r);
  if (r.chain.empty()) r.time = 0;  // s = y: the package is there at time 0
  return r;
}

}  // namespace ponyx
