// SPDX-License-Identifier: LGPL-3.0-or-later
// Graphviz DOT graphs through Boost.Graph's reader, GraphML through
// Boost.PropertyTree's XML parser (include/ponyx/graph_io.hpp). Every
// attribute is read as text, so edge lengths stay exact (parse_rational);
// the agents come from a JSON file.
#include <ponyx/error.hpp>
#include <ponyx/graph_io.hpp>

#include "io/graph_io_internal.hpp"
#include "io/text.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphviz.hpp>
#include <boost/property_map/dynamic_property_map.hpp>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <algorithm>
#include <cctype>
#include <istream>
#include <map>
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
boost::dynamic_properties properties(G& g) {
  boost::dynamic_properties dp(boost::ignore_other_properties);
  dp.property("node_id", boost::get(&Vertex_attributes::id, g));
  dp.property("x", boost::get(&Vertex_attributes::x, g));
  dp.property("y", boost::get(&Vertex_attributes::y, g));
  dp.property("pos", boost::get(&Vertex_attributes::pos, g));
  dp.property("length", boost::get(&Edge_attributes::length, g));
  dp.property("weight", boost::get(&Edge_attributes::weight, g));
  return dp;
}

// The instance from a graph read: node names (GraphML: the node ids; DOT:
// node_id), lengths, coordinates.
template <class G>
Graph_instance to_instance(const G& g, const std::vector<std::string>& names, const std::string& name,
                           std::string_view agents_json, const Graph_limits& limits) {
  Graph_instance out;
  const std::size_t n = boost::num_vertices(g);
  if (n == 0) throw Input_error(name + ": no nodes");
  if (n > limits.max_nodes) throw Input_error(name + ": more than " + std::to_string(limits.max_nodes) + " nodes");
  for (std::size_t v = 0; v < n; ++v)
    if (internal::escape_invalid_utf8(names[v]) != names[v])
      throw Input_error(name + " node " + std::to_string(v) + " ('" + internal::escape_invalid_utf8(names[v]) +
                        "'): the name is not valid UTF-8");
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
  boost::dynamic_properties dp = properties(g);
  if (!boost::read_graphviz(text, g, dp, "node_id")) throw Input_error(name + ": not a DOT graph");
  std::vector<std::string> names;
  for (std::size_t v = 0; v < boost::num_vertices(g); ++v) names.push_back(g[v].id);
  return to_instance(g, names, name, agents_json, limits);
}

// The parsers recurse once per nesting level (elements; subgraphs and
// HTML strings): a file nested 10^5 deep would overflow the stack. These
// scans refuse more than max_nesting levels first, in one pass.
constexpr int max_nesting = 64;
std::string too_deep(const std::string& name, const char* what) {
  return name + ": " + what + " nested deeper than " + std::to_string(max_nesting) + " levels";
}

// Also the well-formedness the XML parser leaves unchecked: closing tags
// match their opening tags, one root element, none left open.
void check_xml_nesting(const std::string& t, const std::string& name) {
  std::vector<std::string> open;  // at most max_nesting names
  bool had_root = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] != '<') continue;
    auto skip_to = [&](const char* end) {  // past the next `end`, or to the end
      const std::size_t k = t.find(end, i);
      i = k == std::string::npos ? t.size() : k + std::char_traits<char>::length(end) - 1;
    };
    if (t.compare(i, 4, "<!--") == 0) { skip_to("-->"); continue; }
    if (t.compare(i, 9, "<![CDATA[") == 0) { skip_to("]]>"); continue; }
    if (t.compare(i, 2, "<?") == 0) { skip_to("?>"); continue; }
    if (t.compare(i, 2, "<!") == 0)  // a DTD could hide tags from this scan
      throw Input_error(name + ": DTD declarations (<!DOCTYPE>, <!ENTITY>) are not supported");
    const bool closing = i + 1 < t.size() && t[i + 1] == '/';
    std::size_t k = i + (closing ? 2 : 1);
    const std::size_t name_start = k;
    while (k < t.size() && t[k] != '>' && t[k] != '/' && t[k] != ' ' && t[k] != '\t' && t[k] != '\r' &&
           t[k] != '\n')
      ++k;
    const std::string tag = t.substr(name_start, k - name_start);
    // to the tag's '>' outside quoted attribute values
    char quote = 0, last = 0;
    for (; k < t.size(); ++k) {
      const char c = t[k];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        break;
      } else if (c != ' ' && c != '\t' && c != '\r' && c != '\n') {
        last = c;
      }
    }
    i = k;
    if (closing) {
      if (open.empty()) throw Input_error(name + ": a closing tag without its opening tag");
      if (open.back() != tag)
        throw Input_error(name + ": </" + internal::escape_invalid_utf8(tag) + "> closes <" +
                          internal::escape_invalid_utf8(open.back()) + ">");
      open.pop_back();
      continue;
    }
    if (open.empty()) {
      if (had_root) throw Input_error(name + ": more than one root element");
      had_root = true;
    }
    if (last == '/') continue;  // self-closing
    if (open.size() >= static_cast<std::size_t>(max_nesting)) throw Input_error(too_deep(name, "XML elements"));
    open.push_back(tag);
  }
  if (!open.empty()) throw Input_error(name + ": <" + internal::escape_invalid_utf8(open.back()) + "> is not closed");
}

// A character that continues a DOT identifier or numeral.
bool id_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || static_cast<unsigned char>(c) >= 0x80;
}

void check_dot_nesting(const std::string& t, const std::string& name) {
  int braces = 0, angles = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (angles > 0) {  // an HTML string <...>, which nests its brackets
      if (c == '<' && ++angles > max_nesting) throw Input_error(too_deep(name, "HTML strings"));
      if (c == '>') --angles;
      continue;
    }
    if (c == '"') {  // a quoted string, with \" escapes
      for (++i; i < t.size() && t[i] != '"'; ++i)
        if (t[i] == '\\') ++i;
    } else if (c == '/' && i + 1 < t.size() && t[i + 1] == '/') {
      while (i < t.size() && t[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < t.size() && t[i + 1] == '*') {
      const std::size_t k = t.find("*/", i + 2);
      i = k == std::string::npos ? t.size() : k + 1;
    } else if (c == '{' || c == '[') {
      if (++braces > max_nesting) throw Input_error(too_deep(name, "subgraphs and attribute lists"));
    } else if (c == '}' || c == ']') {
      --braces;
    } else if (c == '<') {
      angles = 1;
    } else if ((std::isdigit(static_cast<unsigned char>(c)) || c == '.') && !(i > 0 && id_char(t[i - 1]))) {
      // A DOT numeral, -?(.[0-9]+ | [0-9]+(.[0-9]*)?): a letter, digit or
      // dot right after it makes the reader split it into two tokens
      // silently (length=1e3 would be length=1, then an attribute e3).
      std::size_t j = i;
      while (j < t.size() && std::isdigit(static_cast<unsigned char>(t[j]))) ++j;
      if (j < t.size() && t[j] == '.')
        for (++j; j < t.size() && std::isdigit(static_cast<unsigned char>(t[j]));) ++j;
      if (j < t.size() && id_char(t[j])) {
        std::size_t end = j;
        while (end < t.size() && id_char(t[end])) ++end;
        const auto line = 1 + std::count(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(i), '\n');
        throw Input_error(name + " line " + std::to_string(line) + ": badly delimited number '" +
                          internal::escape_invalid_utf8(t.substr(i, std::min<std::size_t>(end - i, 40))) +
                          "' (DOT would read it as two tokens; quote it, e.g. length=\"1e3\")");
      }
      i = j - 1;
    }
  }
}

// GraphML: <key id for attr.name> declarations, then the first <graph>.
Graph_instance read_graphml(const std::string& text, const std::string& name, std::string_view agents_json,
                            const Graph_limits& limits) {
  namespace pt = boost::property_tree;
  pt::ptree doc;
  std::istringstream in(text);
  try {
    pt::read_xml(in, doc);
  } catch (const pt::xml_parser_error& e) {
    throw Input_error(name + ": line " + std::to_string(e.line()) + ": " +
                      internal::escape_invalid_utf8(e.message()));
  }
  const auto root = doc.get_child_optional("graphml");
  if (!root) throw Input_error(name + ": not GraphML (no <graphml> element)");
  auto attribute = [](const pt::ptree& element, const char* key) {  // '/' paths: "attr.name" has a dot
    return element.get<std::string>(pt::ptree::path_type(std::string("<xmlattr>/") + key, '/'), "");
  };
  auto text_of = [](const pt::ptree& data) {  // the element's text without surrounding blanks
    const std::string& t = data.data();
    const std::size_t b = t.find_first_not_of(" \t\r\n"), e = t.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? std::string() : t.substr(b, e - b + 1);
  };
  std::map<std::string, std::string> node_keys, edge_keys;  // key id -> attr.name
  const pt::ptree* graph = nullptr;
  for (const auto& [tag, child] : *root) {
    if (tag == "key") {
      const std::string domain = attribute(child, "for"), id = attribute(child, "id");
      if (node_keys.count(id) || edge_keys.count(id)) throw Input_error(name + ": duplicate <key> id '" + id + "'");
      if (domain == "node" || domain == "all") node_keys[id] = attribute(child, "attr.name");
      if (domain == "edge" || domain == "all") edge_keys[id] = attribute(child, "attr.name");
    } else if (tag == "graph" && !graph) {
      graph = &child;
    }
  }
  if (!graph) throw Input_error(name + ": no <graph> element");
  // The element's <data> of the keys `keys` names as the slots `slot_of`
  // gives (null: not read); each slot at most once.
  auto read_data = [&](const pt::ptree& element, const std::map<std::string, std::string>& keys,
                       const std::string& field, auto slot_of) {
    for (const auto& [dtag, data] : element) {
      if (dtag != "data") continue;
      const auto key = keys.find(attribute(data, "key"));
      if (key == keys.end()) continue;
      std::string* slot = slot_of(key->second);
      if (!slot) continue;
      if (!slot->empty()) throw Input_error(field + ": two values for '" + key->second + "'");
      *slot = text_of(data);
    }
  };
  File_graph_undirected g;
  std::vector<std::string> names;
  std::map<std::string, std::size_t> index;
  for (const auto& [tag, child] : *graph) {
    if (tag != "node") continue;
    const std::string id = attribute(child, "id");
    const std::string field = name + " node " + std::to_string(names.size());
    if (id.empty()) throw Input_error(field + ": no id");
    if (!index.emplace(id, names.size()).second) throw Input_error(field + ": duplicate id '" + id + "'");
    if (names.size() >= limits.max_nodes)
      throw Input_error(name + ": more than " + std::to_string(limits.max_nodes) + " nodes");
    names.push_back(id);
    Vertex_attributes a;
    a.id = id;
    read_data(child, node_keys, field, [&a](const std::string& k) {
      return k == "x" ? &a.x : k == "y" ? &a.y : nullptr;
    });
    boost::add_vertex(a, g);
  }
  std::size_t i = 0;
  for (const auto& [tag, child] : *graph) {
    if (tag != "edge") continue;
    const std::string source = attribute(child, "source"), target = attribute(child, "target");
    const std::string field = name + " edge " + std::to_string(i) + " (" + source + " - " + target + ")";
    const auto u = index.find(source), v = index.find(target);
    if (u == index.end()) throw Input_error(field + ": unknown node '" + source + "'");
    if (v == index.end()) throw Input_error(field + ": unknown node '" + target + "'");
    if (i >= limits.max_edges) throw Input_error(name + ": more than " + std::to_string(limits.max_edges) + " edges");
    Edge_attributes a;
    read_data(child, edge_keys, field, [&a](const std::string& k) {
      return k == "length" ? &a.length : k == "weight" ? &a.weight : nullptr;
    });
    boost::add_edge(u->second, v->second, a, g);
    ++i;
  }
  return to_instance(g, names, name, agents_json, limits);
}

// The whole file, within the byte limit.
std::string read_whole(std::istream& in, const std::string& name, const Graph_limits& limits) {
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Input_error("cannot read " + name);
  std::string text = ss.str();
  if (text.size() > limits.max_bytes) throw Input_error(name + ": more than " + std::to_string(limits.max_bytes) + " bytes");
  return text;
}

}  // namespace

Graph_instance parse_graphml(std::istream& graphml, const std::string& name, std::string_view agents_json,
                             const Graph_limits& limits) {
  const std::string text = read_whole(graphml, name, limits);
  check_xml_nesting(text, name);
  return read_graphml(text, name, agents_json, limits);
}

Graph_instance parse_dot(std::istream& dot, const std::string& name, std::string_view agents_json,
                         const Graph_limits& limits) {
  const std::string text = read_whole(dot, name, limits);
  check_dot_nesting(text, name);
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
