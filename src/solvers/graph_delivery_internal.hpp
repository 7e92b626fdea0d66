// SPDX-License-Identifier: LGPL-3.0-or-later
// Inside the graph delivery solvers: the input checks both engines share,
// and the reference engine (a Dijkstra over package states scanning every
// agent), which serves inputs whose lengths do not scale to 64-bit integers
// and is the tests' oracle for the fast engine.
#ifndef PONYX_SOLVERS_GRAPH_DELIVERY_INTERNAL_HPP
#define PONYX_SOLVERS_GRAPH_DELIVERY_INTERNAL_HPP

#include <ponyx/export.hpp>
#include <ponyx/graph_delivery.hpp>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// A head-on takeover inside an edge: `agent` takes the package at `time`,
/// at `offset` from the edge's tail.
struct Graph_takeover {
  std::size_t agent;
  Rational time, offset;
};

/// The legs of the package along one edge (tail, head) of `length`: carried
/// by `carrier` from the tail leaving at `depart`, then by each takeover's
/// agent (a takeover at the piece's start leaves no leg), to the head.
void append_edge_legs(std::vector<Graph_leg>& legs, const std::vector<Graph_agent>& agents, std::size_t carrier,
                      std::size_t tail, std::size_t head, const Rational& length, Rational depart,
                      const std::vector<Graph_takeover>& takeovers);

/// The delivery's chain and handovers, read off its legs.
void chain_from_legs(Graph_delivery& delivery);

/// Input_error on a node out of range, a length or speed <= 0, a release < 0.
void check_graph_input(std::size_t nodes, const Graph_edges& edges, const std::vector<Graph_agent>& agents,
                       std::size_t s, std::size_t y);

/// The same delivery time as fast_delivery (docs/math.md §4.3), by the
/// straightforward method: k full Dijkstras, then the package search over
/// states (node, carrier) in rationals.
Graph_delivery fast_delivery_reference(std::size_t nodes, const std::vector<Graph_edge>& edges,
                                       const std::vector<Graph_agent>& agents, std::size_t s, std::size_t y,
                                       const Graph_delivery_options& options = {});

}  // namespace ponyx::internal
PONYX_END_EXPORTS

#endif
