// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx graph FILE: fast delivery on a graph file (docs/cli.md "graph").
#include "cli/cli.hpp"

#include <ponyx/error.hpp>
#include <ponyx/graph_delivery.hpp>
#include <ponyx/graph_io.hpp>

#include <fstream>
#include <iostream>
#include <memory>

namespace ponyx::cli {

Command add_graph(CLI::App& app) {
  struct Flags {
    std::string file, format = "auto", agents, coordinates, svg_out;
    bool nodes_only = false;
    Limits limits;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("graph", "Fast delivery on a graph file (JSON, or DIMACS with an agents file)");
  sub->add_option("FILE", f->file, "Graph file (JSON graph, or DIMACS .gr), or - for standard input")->required();
  sub->add_option("--format", f->format, "json | dimacs | dot | auto (dimacs for .gr, dot for .dot and .gv files)")
      ->check(CLI::IsMember({"auto", "json", "dimacs", "dot"}))
      ->capture_default_str();
  sub->add_option("--agents", f->agents, "DIMACS, DOT: the agents, source and target (a JSON file)");
  sub->add_option("--coordinates", f->coordinates, "DIMACS: node coordinates (.co file), for --svg");
  sub->add_flag("--nodes-only", f->nodes_only, "Hand over at nodes only (default: inside edges too)");
  sub->add_option("--svg", f->svg_out, "Also draw the route into OUT.svg (nodes need coordinates)");
  add_limit_options(*sub, f->limits);
  return {sub, [f] {
            apply_limits(f->limits);
            if (f->svg_out == "-")
              throw Input_error("--svg: '-' would mix the picture into the JSON on standard output");
            std::string format = f->format;
            if (format == "auto") {
              const std::string& p = f->file;
              const auto ends = [&p](const char* e) {
                const std::size_t k = std::char_traits<char>::length(e);
                return p.size() > k && p.compare(p.size() - k, k, e) == 0;
              };
              format = ends(".gr") ? "dimacs" : ends(".dot") || ends(".gv") ? "dot" : "json";
            }
            Graph_instance g;
            if (format == "json") {
              if (!f->agents.empty() || !f->coordinates.empty())
                throw Input_error("--agents, --coordinates: for --format dimacs only (a JSON graph holds its agents)");
              g = parse_graph_json(read_input(f->file));
            } else {
              if (f->agents.empty()) throw Input_error("--agents: required with a DIMACS or DOT graph");
              if (f->file == "-") require_readable_stdin();
              std::ifstream file;
              if (f->file != "-") {
                file.open(f->file, std::ios::binary);
                if (!file) throw Input_error("FILE: cannot open '" + f->file + "'");
              }
              const std::string agents = read_input(f->agents);
              std::ifstream co;
              if (!f->coordinates.empty()) {
                co.open(f->coordinates, std::ios::binary);
                if (!co) throw Input_error("--coordinates: cannot open '" + f->coordinates + "'");
              }
              if (format == "dot") {
                if (!f->coordinates.empty()) throw Input_error("--coordinates: DIMACS only (DOT nodes have pos)");
                g = parse_dot(f->file == "-" ? std::cin : file, f->file, agents);
              } else {
                g = parse_dimacs(f->file == "-" ? std::cin : file, f->file, agents,
                                 f->coordinates.empty() ? nullptr : &co);
              }
            }
            Graph_delivery_options o;
            o.inside_edges = !f->nodes_only;
            const Graph_delivery d = fast_delivery(g.node_ids.size(), g.edges, g.agents, g.source, g.target, o);
            if (!f->svg_out.empty()) write_svg(f->svg_out, render_graph_svg(g, d), "--svg");
            std::cout << to_json(g, d) << '\n';
          }};
}

}  // namespace ponyx::cli
