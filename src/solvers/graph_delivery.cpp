// SPDX-License-Identifier: LGPL-3.0-or-later
// Fast delivery on a graph (include/ponyx/graph_delivery.hpp). Agents'
// arrival times come from Boost.Graph's Dijkstra (one run per agent, exact
// rational distances); the package search is a Dijkstra over states
// (node, carrier), O(k (n k log(nk) + m k^2)) with the inside-edge scans.
#include <ponyx/error.hpp>
#include <ponyx/graph_delivery.hpp>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <optional>
#include <queue>

namespace ponyx {
namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, Rational>>;

struct Takeover {
  std::size_t agent;
  Rational time, offset;
};

// How the package reached a node: along edge (from -> node), carried from
// `from` by `carrier` leaving at `depart`, then taken over inside the edge.
struct Arrival {
  std::size_t from = 0, carrier = 0;
  Rational length, depart;
  std::vector<Takeover> takeovers;
};

}  // namespace

Graph_delivery fast_delivery(std::size_t n, const std::vector<Graph_edge>& edges,
                             const std::vector<Graph_agent>& agents, std::size_t s, std::size_t y,
                             const Graph_delivery_options& options) {
  if (n == 0) throw Input_error("graph: at least one node");
  if (s >= n || y >= n) throw Input_error("graph: source or target out of range");
  if (agents.empty()) throw Input_error("graph: at least one agent");
  Graph g(n);
  Rational total = 1;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const Graph_edge& ed = edges[e];
    if (ed.u >= n || ed.v >= n) throw Input_error("graph: edge " + std::to_string(e) + " out of range");
    if (ed.length <= 0) throw Input_error("graph: edge " + std::to_string(e) + " length must be positive");
    boost::add_edge(ed.u, ed.v, ed.length, g);
    total += ed.length;
  }
  for (std::size_t j = 0; j < agents.size(); ++j) {
    if (agents[j].start >= n) throw Input_error("graph: agent " + std::to_string(j) + " start out of range");
    if (agents[j].speed <= 0) throw Input_error("graph: agent " + std::to_string(j) + " speed must be positive");
    if (agents[j].release < 0) throw Input_error("graph: agent " + std::to_string(j) + " release must be >= 0");
  }
  // a_j(u) = release_j + dist(start_j, u)/v_j; `total` exceeds every path: unreachable.
  const std::size_t k = agents.size();
  std::vector<std::vector<std::optional<Rational>>> a(k, std::vector<std::optional<Rational>>(n));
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

  // Package states (u, c): at node u, carried by agent c. By the relay-chain
  // lemma (docs/math.md §1) some optimal delivery hands over to strictly faster
  // agents only, so every agent carries one contiguous stretch and its
  // first pick-up time is max(E, a_c(u)): each reconstructed schedule is
  // feasible by construction. Transitions: hand over at u to a faster
  // agent; carry along an edge, with head-on takeovers by faster agents
  // inside it. The package lies at s from time 0 (state "no carrier").
  const std::size_t none = k;
  auto id = [&](std::size_t u, std::size_t c) { return u * (k + 1) + c; };
  std::vector<std::optional<Rational>> E(n * (k + 1));
  struct Step {
    std::size_t prev = 0;  // previous state
    bool along_edge = false;
    Arrival via;           // for edge moves
  };
  std::vector<Step> how(n * (k + 1));
  std::vector<char> settled(n * (k + 1), 0);
  using Item = std::pair<Rational, std::size_t>;
  auto later = [](const Item& p, const Item& q) { return p.first > q.first; };
  std::priority_queue<Item, std::vector<Item>, decltype(later)> open(later);
  auto offer = [&](std::size_t state, const Rational& t, Step step) {
    if (settled[state] || (E[state] && !(t < *E[state]))) return;
    E[state] = t;
    how[state] = std::move(step);
    open.push({t, state});
  };
  E[id(s, none)] = Rational(0);
  open.push({0, id(s, none)});
  Graph_delivery r;
  std::optional<std::size_t> goal;
  std::vector<char> node_seen(n, 0);
  while (!open.empty()) {
    auto [t, state] = open.top();
    open.pop();
    if (settled[state] || t != *E[state]) continue;
    settled[state] = 1;
    const std::size_t u = state / (k + 1), c = state % (k + 1);
    if (!node_seen[u]) node_seen[u] = 1, ++r.settled;
    if (u == y) {
      goal = state;
      break;
    }
    // Hand over at u to a faster agent (any agent when nobody carries yet).
    for (std::size_t j = 0; j < k; ++j)
      if (a[j][u] && (c == none || agents[c].speed < agents[j].speed))
        offer(id(u, j), std::max(t, *a[j][u]), {state, false, {}});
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
          if (!(agents[j].speed > speed) || !a[j][w] || !(*a[j][w] < reach_w)) continue;
          // j walks from w towards the package and meets it head-on at
          // (l - pos + now v + a_j(w) v_j)/(v + v_j), or at once if earlier.
          Rational meet = (l - pos + now * speed + *a[j][w] * agents[j].speed) / (speed + agents[j].speed);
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
      offer(id(w, carrier), now + (l - pos) / speed, {state, true, std::move(via)});
    }
  }
  if (!goal) return r;
  r.reachable = true;
  r.time = *E[*goal];
  // The route, from y back to s.
  std::vector<std::vector<Graph_leg>> per_edge;  // from y back to s; each in order
  for (std::size_t st = *goal; st != id(s, none); st = how[st].prev) {
    if (!how[st].along_edge) continue;
    const Arrival& h = how[st].via;
    const std::size_t w = st / (k + 1);
    std::vector<Graph_leg> legs;
    std::size_t carrier = h.carrier;
    Rational from_offset = 0, depart = h.depart;
    for (const Takeover& tk : h.takeovers) {
      Rational arrive = depart + (tk.offset - from_offset) / agents[carrier].speed;
      // a takeover where the piece starts (at u, at once) leaves no leg
      if (tk.offset != from_offset) legs.push_back({carrier, h.from, w, h.length, from_offset, tk.offset, depart, arrive});
      carrier = tk.agent;
      from_offset = tk.offset;
      depart = tk.time;
    }
    legs.push_back({carrier, h.from, w, h.length, from_offset, h.length, depart,
                    depart + (h.length - from_offset) / agents[carrier].speed});
    per_edge.push_back(std::move(legs));
  }
  for (auto it = per_edge.rbegin(); it != per_edge.rend(); ++it)
    r.legs.insert(r.legs.end(), it->begin(), it->end());
  for (const Graph_leg& leg : r.legs) {
    if (r.chain.empty() || r.chain.back() != leg.agent) {
      if (!r.chain.empty())
        r.handovers.push_back({r.chain.back(), leg.agent, leg.u, leg.v, leg.enter_offset, leg.depart});
      r.chain.push_back(leg.agent);
    }
  }
  if (r.chain.empty()) r.time = 0;  // s = y: the package is there at time 0
  return r;
}

}  // namespace ponyx
