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
#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// An undirected edge of positive rational length.
struct Graph_edge {
  std::size_t u, v;
  Rational length;
};

/// The edges of a graph, held compactly: each length an integer over one
/// common denominator while every scaled length fits 62 bits (about 24 bytes
/// an edge; no GMP number per edge), rationals otherwise. Reads give
/// Graph_edge values; lengths are exact either way. Checks nothing (the
/// solvers and readers check ranges and signs).
class Graph_edges {
 public:
  class const_iterator {
   public:
    using value_type = Graph_edge;
    using difference_type = std::ptrdiff_t;
    using reference = Graph_edge;
    using pointer = void;
    using iterator_category = std::input_iterator_tag;
    const_iterator(const Graph_edges* edges, std::size_t i) : edges_(edges), i_(i) {}
    Graph_edge operator*() const { return (*edges_)[i_]; }
    const_iterator& operator++() { return ++i_, *this; }
    bool operator==(const const_iterator& o) const { return i_ == o.i_; }
    bool operator!=(const const_iterator& o) const { return i_ != o.i_; }

   private:
    const Graph_edges* edges_;
    std::size_t i_;
  };

  Graph_edges() = default;
  explicit Graph_edges(const std::vector<Graph_edge>& edges);

  std::size_t size() const { return u_.size(); }
  bool empty() const { return u_.empty(); }
  void reserve(std::size_t n);
  void push_back(const Graph_edge& e);
  /// An integer length: no rational built.
  void push_back(std::size_t u, std::size_t v, std::int64_t length);

  Graph_edge operator[](std::size_t i) const { return {u_[i], v_[i], length(i)}; }
  std::size_t u(std::size_t i) const { return u_[i]; }
  std::size_t v(std::size_t i) const { return v_[i]; }
  Rational length(std::size_t i) const;
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size()}; }

  /// True while every length is scaled(i) / denominator() with |scaled(i)| < 2^62.
  bool compact() const { return compact_; }
  const Integer& denominator() const { return den_; }
  std::int64_t scaled(std::size_t i) const { return scaled_[i]; }

 private:
  void widen();  // to rationals
  std::vector<std::size_t> u_, v_;
  std::vector<std::int64_t> scaled_;  // compact
  Integer den_ = 1;
  std::vector<Rational> rational_;  // otherwise
  bool compact_ = true;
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
  std::size_t agent_labels = 0;          ///< (node, agent) pairs on the agents' fronts
  std::size_t package_states = 0;        ///< (node, carrier) states settled by the package search
  std::size_t exact_comparisons = 0;     ///< comparisons of times the double filter left to rationals
};

struct Graph_delivery_options {
  bool inside_edges = true;  ///< false: handovers at nodes only
};

/// Earliest delivery, exact. With a_j(u) = release_j + dist(start_j, u)/v_j:
/// a first bound T_ub (the best lone agent), the agents' Pareto fronts up to
/// T_ub (at each node only the agents no other reached earlier at least as
/// fast), then a Dijkstra over package states (node u, carrier c) in order
/// of time (FIFO):
/// at u the package passes to a strictly faster agent j at max(E, a_j(u))
/// (relay-chain lemma, docs/math.md §1: speeds increase along an optimal chain,
/// so each agent carries one stretch and every schedule found is feasible);
/// along an edge (u, w) carrier c takes it to w in l/v_c, unless faster
/// agents arriving at w walk towards it, meet it head-on and carry it back
/// to w, each taking over from the slower one (simulated greedily: a
/// takeover by a faster agent never delays the package).
/// Throws Input_error on bad input (node out of range, length or speed <= 0).
Graph_delivery fast_delivery(std::size_t nodes, const Graph_edges& edges, const std::vector<Graph_agent>& agents,
                             std::size_t s, std::size_t y, const Graph_delivery_options& options = {});
/// The same for edges in a vector.
Graph_delivery fast_delivery(std::size_t nodes, const std::vector<Graph_edge>& edges,
                             const std::vector<Graph_agent>& agents, std::size_t s,
                             std::size_t y, const Graph_delivery_options& options = {});

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
