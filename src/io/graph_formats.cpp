// SPDX-License-Identifier: LGPL-3.0-or-later
// Graphviz DOT graphs through Boost.Graph's reader
// (include/ponyx/graph_io.hpp). Every attribute is read as text, so edge
// lengths stay exact (parse_rational); the agents come from a JSON file.
#include <ponyx/error.hpp>
#include <ponyx/graph_io.hpp>

#include "io/graph_io_internal.hpp"
#include "io/text.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphviz.hpp>
#include <boost/property_map/dynamic_property_map.hpp>

#include <istream>
#include <sstream>
#include <string>

namespace ponyx {

namespace {

struct Vertex_attributes {
  std::string id, x, y, pos;
};
struct Edge_attributes {
  std::string length, weight;
};
// Directed storage: each edge of the file, directed or not, becomes one
// undirected edge of the instance.
using File_graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, Vertex_attributes,
                                         Edge_attributes>;
using File_graph_undirected = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                                    Vertex_attributes, Edge_attributes>;

template <class G>
boost::dynamic_properties properties(G& g, bool graphml) {
  boost::dynamic_properties dp(boost::ignore_other_properties);
  if (!graphml) dp.property("node_id", boost::get(&Vertex_attributes::id, g));
  dp.property("x", boost::get(&Vertex_attributes::x, g));
  dp.property("y", boost::get(&Vertex_attributes::y, g));
  dp.property("pos", boost::get(&Vertex_attributes::pos, g));
  dp.property("length", boost::get(&Edge_attributes::length, g));
  dp.property("weight", boost::get(&Edge_attributes::weight, g));
  return dp;
}

// The instance from a graph read: node names (GraphML: the node ids, kept
// by the reader as the vertex order; DOT: node_id), lengths, coordinates.
template <class G>
Graph_instance to_instance(const G& g, const std::vector<std::string>& names, const std::string& name,
                           std::string_view agents_json, const Graph_limits& limits) {
  Graph_instance out;
  const std::size_t n = boost::num_vertices(g);
  if (n == 0) throw Input_error(name + ": no nodes");
  if (n > limits.max_nodes) throw Input_error(name + ": more than " + std::to_string(limits.max_nodes) + " nodes");
  out.node_ids = names;
  bool any = false;
  out.coordinates.assign(n, std::nullopt);
  for (std::size_t v = 0; v < n; ++v) {
    const Vertex_attributes& a = g[v];
    double x = 0, y = 0;
    char comma = 0;
    if (!a.x.empty() && !a.y.empty()) {
      std::istringstream xs(a.x), ys(a.y);
      if (xs >> x && ys >> y) out.coordinates[v] = std::make_pair(x, y), any = true;
    } else if (!a.pos.empty()) {
      std::istringstream ps(a.pos);
      if (ps >> x >> comma >> y && comma == ',') out.coordinates[v] = std::make_pair(x, y), any = true;
    }
  }
  if (!any) out.coordinates.clear();
  std::size_t i = 0;
  for (auto [e, end] = boost::edges(g); e != end; ++e, ++i) {
    const Edge_attributes& a = g[*e];
    const std::string& text = !a.length.empty() ? a.length : a.weight;
    const std::string field = name + " edge " + std::to_string(i) + " (" + names[boost::source(*e, g)] + " - " +
                              names[boost::target(*e, g)] + ")";
    if (text.empty()) throw Input_error(field + ": no length (an attribute 'length' or 'weight')");
    Rational q;
    std::string why;
    if (!parse_rational(text, q, why, limits.numbers)) throw Input_error(field + ": length: " + why);
    if (q <= 0) throw Input_error(field + ": length must be positive, got " + to_exact_string(q));
    out.edges.push_back({boost::source(*e, g), boost::target(*e, g), std::move(q)});
  }
  if (out.edges.size() > limits.max_edges)
    throw Input_error(name + ": more than " + std::to_string(limits.max_edges) + " edges");
  // The agents, source and target name nodes as the file does.
  internal::read_agents_file(out, agents_json, limits);
  return out;
}

template <class G>
Graph_instance read_dot(const std::string& text, const std::string& name, std::string_view agents_json,
                        const Graph_limits& limits) {
  G g;
  boost::dynamic_properties dp = properties(g, false);
  if (!boost::read_graphviz(text, g, dp, "node_id")) throw Input_error(name + ": not a DOT graph");
  std::vector<std::string> names;
  for (std::size_t v = 0; v < boost::num_vertices(g); ++v) names.push_back(g[v].id);
  return to_instance(g, names, name, agents_json, limits);
}

}  // namespace

Graph_instance parse_dot(std::istream& dot, const std::string& name, std::string_view agents_json,
                         const Graph_limits& limits) {
  std::ostringstream ss;
  ss << dot.rdbuf();
  if (dot.bad()) throw Input_error("cannot read " + name);
  const std::string text = ss.str();
  if (text.size() > limits.max_bytes) throw Input_error(name + ": more than " + std::to_string(limits.max_bytes) + " bytes");
  try {
    try {
      return read_dot<File_graph_undirected>(text, name, agents_json, limits);
    } catch (const boost::directed_graph_error&) {  // a digraph: its arcs as undirected edges
      return read_dot<File_graph>(text, name, agents_json, limits);
    }
  } catch (const boost::bad_graphviz_syntax& e) {
    throw Input_error(name + ": " + internal::escape_invalid_utf8(e.what()));
  } catch (const boost::graph_exception& e) {
    throw Input_error(name + ": " + internal::escape_invalid_utf8(e.what()));
  }
}

}  // namespace ponyx
