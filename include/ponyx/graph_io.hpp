// SPDX-License-Identifier: LGPL-3.0-or-later
// Fast delivery on graphs from files: the JSON graph format and the DIMACS
// shortest-path format with an agents file, the JSON result and an SVG
// picture (docs/cli.md "graph").
#ifndef PONYX_GRAPH_IO_HPP
#define PONYX_GRAPH_IO_HPP
#include <ponyx/export.hpp>
#include <ponyx/graph_delivery.hpp>
#include <ponyx/number.hpp>

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// A graph delivery instance as read from a file: nodes by index with
/// their names (and coordinates, for pictures), edges, agents, s and y.
struct Graph_instance {
  std::vector<std::string> node_ids;  ///< index -> the name the file uses
  /// Per node, or empty: drawing coordinates (not used by the solver).
  std::vector<std::optional<std::pair<double, double>>> coordinates;
  Graph_edges edges;
  std::vector<Graph_agent> agents;
  std::size_t source = 0, target = 0;
};

struct Graph_limits {
  std::size_t max_bytes = std::size_t(1) << 31;  ///< 2 GiB of text
  std::size_t max_nodes = 100000000;
  std::size_t max_edges = 500000000;
  std::size_t max_agents = 1000000;
  Number_limits numbers;
};

/// Replaces the agents, source and target of `graph` by those of an agents
/// file {"source", "target", "agents": [...]} naming its nodes (node names
/// must be distinct); Input_error naming the field. One graph, many agent
/// sets (`ponyx graph --agents FILE.jsonl`).
void set_agents(Graph_instance& graph, std::string_view agents_json, const Graph_limits& limits = {});

/// The JSON graph format: {"nodes": [...], "edges": [...], "agents": [...],
/// "source": ID, "target": ID}. Numbers exact (literal text, or strings
/// with decimals or p/q). Throws Input_error naming the field (e.g.
/// "edges[3].length: must be positive, got -1").
Graph_instance parse_graph_json(std::string_view text, const Graph_limits& limits = {});
/// The same with `agents`, `source` and `target` optional (all three or
/// none): a graph for set_agents.
Graph_instance parse_graph_json(std::string_view text, bool agents_required, const Graph_limits& limits = {});

/// The DIMACS shortest-path format (9th challenge): "c" comments, one
/// "p sp N M" line, then "a U V W" arcs (nodes 1..N, integer W > 0; each arc
/// an undirected edge of length W). `agents_json` holds
/// {"source": U, "target": V, "agents": [{"id", "start", "speed"[, "release"]}]}
/// with DIMACS node numbers (empty: the graph alone, for set_agents).
/// `coordinates` ("v ID X Y" lines of a .co
/// file) may be null. Errors name the file and line (`name` line K: ...).
Graph_instance parse_dimacs(std::istream& gr, const std::string& name, std::string_view agents_json,
                            std::istream* coordinates = nullptr, const Graph_limits& limits = {});

/// A Graphviz DOT graph (Boost.Graph's reader): `graph { a -- b [length=2] }`
/// or a digraph (each arc an undirected edge); nodes named as in the file;
/// edge lengths from the attribute `length` (else `weight`), exact
/// (quote fractions: length="3/2"); drawing coordinates from `pos="x,y"` or
/// `x`, `y`. The agents, source and target come from `agents_json` as for
/// parse_dimacs, with the file's node names.
Graph_instance parse_dot(std::istream& dot, const std::string& name, std::string_view agents_json,
                         const Graph_limits& limits = {});

/// A GraphML graph (read with Boost.PropertyTree's XML parser, as
/// Boost.Graph's read_graphml does, keeping the node ids): the first
/// <graph>, its <node id> elements and <edge source target> elements (each
/// an undirected edge, whatever edgedefault says); edge lengths from the
/// <data> of the <key> whose attr.name is `length` (else `weight`), exact;
/// drawing coordinates from keys named `x` and `y`. The agents, source and
/// target come from `agents_json` as for parse_dot, with the node ids.
/// Errors name the file and the element (`name` edge K (a - b): ...).
Graph_instance parse_graphml(std::istream& graphml, const std::string& name, std::string_view agents_json,
                             const Graph_limits& limits = {});

/// The instance in the JSON graph format (exact strings): parse_graph_json
/// reads it back to the same instance.
std::string to_json(const Graph_instance& instance, int indent = 2);
/// The graph in DIMACS .gr form (integer lengths only; Input_error otherwise).
std::string to_dimacs(const Graph_instance& instance);

/// The result object of `ponyx graph` (docs/cli.md): node and agent names
/// as in the file, exact times as certified numbers with lower = upper.
std::string to_json(const Graph_instance& instance, const Graph_delivery& delivery, int indent = 2);

/// Nodes with coordinates and every edge between two of them, the
/// package's route coloured by carrier, handovers marked, S and D labelled
/// (Input_error without coordinates).
std::string render_graph_svg(const Graph_instance& instance, const Graph_delivery& delivery);

}  // namespace ponyx
PONYX_END_EXPORTS
#endif
