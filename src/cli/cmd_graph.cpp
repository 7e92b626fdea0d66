// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx graph FILE: fast delivery on a graph file (docs/cli.md "graph").
#include "cli/cli.hpp"

#include <ponyx/batch.hpp>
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
  CLI::App* sub = app.add_subcommand("graph", "Fast delivery on a graph file (JSON, or DIMACS, DOT, GraphML with an agents file)");
  sub->add_option("FILE", f->file, "Graph file (JSON graph, DIMACS .gr, DOT, GraphML), or - for standard input")->required();
  sub->add_option("--format", f->format, "json | dimacs | dot | graphml | auto (dimacs for .gr, dot for .dot and .gv, graphml for .graphml files)")
      ->check(CLI::IsMember({"auto", "json", "dimacs", "dot", "graphml"}))
      ->capture_default_str();
  sub->add_option("--agents", f->agents,
                  "DIMACS, DOT, GraphML: the agents, source and target (a JSON file); FILE.jsonl (any format): one agent "
                  "set a line, one result line each");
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
              format = ends(".gr")                    ? "dimacs"
                       : ends(".dot") || ends(".gv")  ? "dot"
                       : ends(".graphml")             ? "graphml"
                                                      : "json";
            }
            const bool lines = f->agents.size() > 6 && f->agents.compare(f->agents.size() - 6, 6, ".jsonl") == 0;
            Graph_instance g;
            if (format == "json") {
              if ((!f->agents.empty() && !lines) || !f->coordinates.empty())
                throw Input_error("--agents, --coordinates: for a DIMACS, DOT or GraphML graph only (a JSON graph holds its agents; "
                                  "--agents FILE.jsonl gives it many agent sets)");
              g = parse_graph_json(read_input(f->file), !lines);
            } else if (lines) {
              std::ifstream file;
              if (f->file == "-") {
                require_readable_stdin();
              } else {
                file.open(f->file, std::ios::binary);
                if (!file) throw Input_error("FILE: cannot open '" + f->file + "'");
              }
              std::istream& in = f->file == "-" ? std::cin : file;
              // the graph alone (empty agents text): its agents come from the lines
              g = format == "dot"       ? parse_dot(in, f->file, "")
                  : format == "graphml" ? parse_graphml(in, f->file, "")
                                        : parse_dimacs(in, f->file, "");
            } else {
              if (f->agents.empty()) throw Input_error("--agents: required with a DIMACS, DOT or GraphML graph");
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
              if (format == "dot" || format == "graphml") {
                if (!f->coordinates.empty())
                  throw Input_error("--coordinates: DIMACS only (DOT nodes have pos, GraphML nodes x and y)");
                std::istream& in = f->file == "-" ? std::cin : file;
                g = format == "dot" ? parse_dot(in, f->file, agents) : parse_graphml(in, f->file, agents);
              } else {
                g = parse_dimacs(f->file == "-" ? std::cin : file, f->file, agents,
                                 f->coordinates.empty() ? nullptr : &co);
              }
            }
            Graph_delivery_options o;
            o.inside_edges = !f->nodes_only;
            if (lines) {  // one graph, an agent set a line: a result line each, as batch writes them
              if (!f->svg_out.empty()) throw Input_error("--svg: one picture, one agent set (not with FILE.jsonl)");
              std::ifstream in(f->agents, std::ios::binary);
              if (!in) throw Input_error("--agents: cannot open '" + f->agents + "'");
              std::size_t number = 0;
              for (std::string line; std::getline(in, line);) {
                ++number;
                std::string out;
                try {
                  if (line.find_first_not_of(" \t\r") == std::string::npos) throw Input_error("empty line");
                  set_agents(g, line);
                  out = to_json(g, fast_delivery(g.node_ids.size(), g.edges, g.agents, g.source, g.target, o), -1);
                  out.replace(0, 1, "{\"line\":" + std::to_string(number) + ",");
                } catch (const Input_error& e) {
                  out = batch_error_line(number, e.what());
                }
                std::cout << out << '\n';
                if (!std::cout) return;  // main reports the write error
              }
              return;
            }
            const Graph_delivery d = fast_delivery(g.node_ids.size(), g.edges, g.agents, g.source, g.target, o);
            if (!f->svg_out.empty()) write_svg(f->svg_out, render_graph_svg(g, d), "--svg");
            std::cout << to_json(g, d) << '\n';
          }};
}

}  // namespace ponyx::cli
