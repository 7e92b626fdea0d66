// SPDX-License-Identifier: LGPL-3.0-or-later
// Fast delivery on a weighted graph (Carvalho, Erlebach, Papadopoulos,
// FCT 2019; docs/math.md §4.3): k agents with start nodes and speeds carry a
// package from s to y, handing it over at nodes or inside edges. Exact:
// rational lengths and speeds, every comparison in Q.
#ifndef PONYX_GRAPH_DELIVERY_HPP
#define PONYX_GRAPH_DELIVERY_HPP

#include <ponyx/export.hpp>

#include <ponyx/number.hpp>

#include <cstddef>
#include <string>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// An undirected edge of positive rational length.
struct Graph_edge {
  std::size_t u, v;
  Rational length;
};

/// An agent: start node, speed > 0, and the time it is released there
/// (default 0).
struct Graph_agent {
  std::string id;
  std::size_t start;
  Rational speed;
  Rational release = 0;
};

/// A handover: `from` gives the package to `to` at `time`, at node `u` when
/// `offset` is 0, else inside edge (u, v) at distance `offset` from u.
struct Graph_handover {
  std::size_t from, to;  ///< agent indices
  std::size_t u, v;
  Rational offset;
  Rational time;
};

/// A piece of the package's route: carried by `agent` along edge (u, v)
/// from distance `enter_offset` to `exit_offset` from u (0 and `length` for
/// the whole edge; inside values where agents met), leaving at `depart`.
struct Graph_leg {
  std::size_t agent;
  std::size_t u, v;
  Rational length;  ///< of the edge (u, v) travelled (parallel edges may differ)
  Rational enter_offset, exit_offset, depart, arrive;
};

struct Graph_delivery {
  bool reachable = false;
  Rational time;                         ///< earliest delivery time at y
  std::vector<std::size_t> chain;        ///< agents carrying the package, in order
  std::vector<Graph_handover> handovers;
  std::vector<Graph_leg> legs;           ///< the package's route
  std::size_t settled = 0;               ///< nodes settled by the package search
};

struct Graph_delivery_options {
  bool inside_edges = true;  ///< false: handovers at nodes only
};

/// Earliest delivery. With a_j(u) = release_j + dist(start_j, u)/v_j, a
/// Dijkstra over package states (node u, carrier c) in order of time (FIFO):
/// at u the package passes to a strictly faster agent j at max(E, a_j(u))
/// (relay-chain lemma, docs/math.md §1: speeds increase along an optimal chain,
/// so each agent carries one stretch and every schedule found is feasible);
/// along an edge (u, w) carrier c takes it to w in l/v_c, unless faster
/// agents arriving at w walk towards it, meet it head-on and carry it back
/// to w, each taking over from the slower one (simulated greedily: a
/// takeover by a faster agent never delays the package).
/// Throws Input_error on bad input (node out of range, length or speed <= 0).
Graph_delivery fast_delivery(std::size_t nodes, const std::vector<Graph_edge>& edges,
                             const std::vector<Graph_agent>& agents, std::size_t s,
                             std::size_t y, const Graph_delivery_options& options = {});

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
