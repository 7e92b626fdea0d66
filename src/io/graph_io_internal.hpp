// SPDX-License-Identifier: LGPL-3.0-or-later
// Shared by the graph file readers (graph_io.cpp, graph_formats.cpp).
#ifndef PONYX_IO_GRAPH_IO_INTERNAL_HPP
#define PONYX_IO_GRAPH_IO_INTERNAL_HPP

#include <ponyx/graph_io.hpp>

#include <string_view>

namespace ponyx::internal {

/// Reads {"source", "target", "agents"} naming the nodes of g.node_ids
/// (which must be distinct) into g; Input_error naming the field.
void read_agents_file(Graph_instance& g, std::string_view agents_json, const Graph_limits& limits);

}  // namespace ponyx::internal
#endif
