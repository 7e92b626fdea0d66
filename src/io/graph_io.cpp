// SPDX-License-Identifier: LGPL-3.0-or-later
// Graph delivery files in and out (include/ponyx/graph_io.hpp).
#include <ponyx/certified.hpp>
#include <ponyx/error.hpp>
#include <ponyx/graph_io.hpp>

#include "io/json_dom.hpp"
#include "io/graph_io_internal.hpp"
#include "io/text.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <istream>
#include <sstream>
#include <unordered_map>

namespace ponyx {

namespace {

using json = nlohmann::json;

[[noreturn]] void bad(const std::string& field, const std::string& why) { throw Input_error(field + ": " + why); }

// A JSON tree whose numbers keep their literal text: every number becomes a
// JSON string holding it (exact values of any size). The formats read
// numbers and numeric strings alike, and node ids that are strings or
// integers alike, so nothing is lost. Repeated keys are an error.
class Literal_builder : public json::json_sax_t {
 public:
  explicit Literal_builder(std::size_t max_depth) : max_depth_(max_depth) {}
  json root;
  std::string error;

  bool null() override { return leaf(nullptr); }
  bool boolean(bool b) override { return leaf(b); }
  bool number_integer(number_integer_t v) override { return leaf(std::to_string(v)); }
  bool number_unsigned(number_unsigned_t v) override { return leaf(std::to_string(v)); }
  bool number_float(number_float_t, const string_t& s) override { return leaf(s); }
  bool string(string_t& s) override { return leaf(s); }
  bool binary(binary_t&) override { return fail("binary values are not JSON text"); }
  bool start_object(std::size_t) override { return open(json::object()); }
  bool key(string_t& k) override {
    key_.back() = k;
    if (stack_.back()->contains(k)) return fail("duplicate field '" + internal::escape_invalid_utf8(k) + "'");
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& e) override {
    error = "malformed JSON at byte " + std::to_string(pos) + ": " +
            internal::escape_invalid_utf8(internal::json_error_message(e.what()));
    return false;
  }

 private:
  bool fail(const std::string& m) {
    error = m;
    return false;
  }
  json* attach(json v) {
    if (stack_.empty()) {
      root = std::move(v);
      return &root;
    }
    json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    return &(top[key_.back()] = std::move(v));
  }
  bool leaf(json v) {
    attach(std::move(v));
    return true;
  }
  bool open(json v) {
    if (stack_.size() >= max_depth_) return fail("JSON nested deeper than " + std::to_string(max_depth_) + " levels");
    stack_.push_back(attach(std::move(v)));
    key_.emplace_back();
    return true;
  }
  bool close() {
    stack_.pop_back();
    key_.pop_back();
    return true;
  }
  std::size_t max_depth_;
  std::vector<json*> stack_;
  std::vector<std::string> key_;
};

json parse_tree(std::string_view text, const Graph_limits& limits, const std::string& what) {
  if (text.size() > limits.max_bytes)
    bad(what, "more than " + std::to_string(limits.max_bytes) + " bytes");
  Literal_builder b(32);
  if (!json::sax_parse(text.begin(), text.end(), &b, json::input_format_t::json, true, false))
    bad(what, b.error.empty() ? "malformed JSON" : b.error);
  if (!b.root.is_object()) bad(what, "expected a JSON object");
  return std::move(b.root);
}

void check_keys(const json& obj, const std::string& field, std::initializer_list<const char*> allowed) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || it.key() == a;
    if (!ok) bad((field.empty() ? "" : field + ".") + internal::escape_invalid_utf8(it.key()), "unknown field");
  }
}

Rational exact(const json* v, const std::string& field, const Number_limits& limits) {
  if (!v) bad(field, "missing");
  if (!v->is_string()) bad(field, "expected a number");
  Rational q;
  std::string why;
  if (!parse_rational(v->get_ref<const std::string&>(), q, why, limits)) bad(field, why);
  return q;
}

const json* member(const json& obj, const char* key) {
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

// A node's name: a string, or a number's literal text.
std::string name_of(const json* v, const std::string& field) {
  if (!v) bad(field, "missing");
  if (!v->is_string()) bad(field, "expected a node id (a string or an integer)");
  const std::string& s = v->get_ref<const std::string&>();
  if (s.empty()) bad(field, "must not be empty");
  return s;
}


// Node names to indices: a hash map, or, when the names are 1 .. N in
// order (DIMACS), their decimal value (no map to build).
struct Node_index {
  std::unordered_map<std::string, std::size_t> index;
  std::size_t numbered = 0;  // N when node i is named i + 1
  std::optional<std::size_t> find(const std::string& id) const {
    if (numbered > 0) {
      std::size_t k = 0;
      if (!id.empty() && id.size() <= 18 && id[0] != '0' && id.find_first_not_of("0123456789") == std::string::npos &&
          std::from_chars(id.data(), id.data() + id.size(), k).ec == std::errc() && k >= 1 && k <= numbered)
        return k - 1;
    } else if (auto it = index.find(id); it != index.end()) {
      return it->second;
    }
    return std::nullopt;
  }
  std::size_t at(const json* v, const std::string& field) const {
    const std::string id = name_of(v, field);
    const std::optional<std::size_t> i = find(id);
    if (!i) bad(field, "unknown node '" + internal::escape_invalid_utf8(id) + "'");
    return *i;
  }
};

void read_agents(const json* agents, Graph_instance& g, const Node_index& nodes, const Graph_limits& limits) {
  if (!agents) bad("agents", "missing");
  if (!agents->is_array()) bad("agents", "expected an array");
  if (agents->empty()) bad("agents", "at least one agent is required");
  if (agents->size() > limits.max_agents)
    bad("agents", "more than " + std::to_string(limits.max_agents) + " agents");
  std::unordered_map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < agents->size(); ++i) {
    const json& a = (*agents)[i];
    const std::string f = "agents[" + std::to_string(i) + "]";
    if (!a.is_object()) bad(f, "expected an object");
    check_keys(a, f, {"id", "start", "speed", "release", "name", "comment"});
    Graph_agent ag;
    if (const json* id = member(a, "id")) {
      if (!id->is_string() || id->get_ref<const std::string&>().empty()) bad(f + ".id", "expected a non-empty string");
      ag.id = id->get<std::string>();
    } else {
      ag.id = "a" + std::to_string(i);
    }
    if (!seen.emplace(ag.id, i).second)
      bad(f + ".id", "duplicate id '" + internal::escape_invalid_utf8(ag.id) + "'");
    ag.start = nodes.at(member(a, "start"), f + ".start");
    ag.speed = exact(member(a, "speed"), f + ".speed", limits.numbers);
    if (ag.speed <= 0) bad(f + ".speed", "must be positive, got " + to_exact_string(ag.speed));
    if (const json* r = member(a, "release")) ag.release = exact(r, f + ".release", limits.numbers);
    if (ag.release < 0) bad(f + ".release", "must be >= 0, got " + to_exact_string(ag.release));
    g.agents.push_back(std::move(ag));
  }
}

}  // namespace

namespace {
Node_index read_agents_and_ends(Graph_instance& g, std::string_view agents_json, const Graph_limits& limits) {
  Node_index nodes;
  char digits[24];
  bool numbered = true;
  for (std::size_t i = 0; numbered && i < g.node_ids.size(); ++i) {
    const auto end = std::to_chars(digits, digits + sizeof digits, i + 1).ptr;
    numbered = std::string_view(digits, static_cast<std::size_t>(end - digits)) == g.node_ids[i];
  }
  if (numbered) {
    nodes.numbered = g.node_ids.size();
  } else {
    nodes.index.reserve(g.node_ids.size());
    for (std::size_t i = 0; i < g.node_ids.size(); ++i)
      if (!nodes.index.emplace(g.node_ids[i], i).second)
        throw Input_error("node " + internal::escape_invalid_utf8(g.node_ids[i]) + ": a repeated name");
  }
  if (agents_json.empty()) return nodes;  // the graph alone (set_agents follows)
  const json root = parse_tree(agents_json, limits, "agents file");
  check_keys(root, "", {"agents", "source", "target", "name", "comment"});
  read_agents(member(root, "agents"), g, nodes, limits);
  g.source = nodes.at(member(root, "source"), "source");
  g.target = nodes.at(member(root, "target"), "target");
  return nodes;
}
}  // namespace

void internal::read_agents_file(Graph_instance& g, std::string_view agents_json, const Graph_limits& limits) {
  read_agents_and_ends(g, agents_json, limits);
}

void set_agents(Graph_instance& g, std::string_view agents_json, const Graph_limits& limits) {
  g.agents.clear();
  read_agents_and_ends(g, agents_json, limits);
}

Graph_instance parse_graph_json(std::string_view text, const Graph_limits& limits) {
  return parse_graph_json(text, true, limits);
}

Graph_instance parse_graph_json(std::string_view text, bool agents_required, const Graph_limits& limits) {
  const json root = parse_tree(text, limits, "input");
  check_keys(root, "", {"nodes", "edges", "agents", "source", "target", "name", "comment"});
  Graph_instance g;
  Node_index nodes;
  const json* ns = member(root, "nodes");
  if (!ns) bad("nodes", "missing");
  if (ns->is_string()) {  // a count: nodes "0" .. "N-1"
    Rational q = exact(ns, "nodes", limits.numbers);
    if (q.get_den() != 1 || q < 1 || q > static_cast<unsigned long>(limits.max_nodes))
      bad("nodes", "expected a count from 1 to " + std::to_string(limits.max_nodes) + " or an array");
    const std::size_t n = q.get_num().get_ui();
    for (std::size_t i = 0; i < n; ++i) {
      g.node_ids.push_back(std::to_string(i));
      nodes.index.emplace(g.node_ids.back(), i);
    }
  } else if (ns->is_array()) {
    if (ns->empty()) bad("nodes", "at least one node is required");
    if (ns->size() > limits.max_nodes) bad("nodes", "more than " + std::to_string(limits.max_nodes) + " nodes");
    bool any_coordinates = false;
    for (std::size_t i = 0; i < ns->size(); ++i) {
      const json& n = (*ns)[i];
      const std::string f = "nodes[" + std::to_string(i) + "]";
      std::string id;
      std::optional<std::pair<double, double>> xy;
      if (n.is_object()) {
        check_keys(n, f, {"id", "x", "y", "name", "comment"});
        id = name_of(member(n, "id"), f + ".id");
        const json *x = member(n, "x"), *y = member(n, "y");
        if (x || y) {
          xy = std::make_pair(to_nearest_double(exact(x, f + ".x", limits.numbers)),
                              to_nearest_double(exact(y, f + ".y", limits.numbers)));
          any_coordinates = true;
        }
      } else {
        id = name_of(&n, f);
      }
      if (!nodes.index.emplace(id, i).second) bad(f, "duplicate node id '" + internal::escape_invalid_utf8(id) + "'");
      g.node_ids.push_back(std::move(id));
      g.coordinates.push_back(xy);
    }
    if (!any_coordinates) g.coordinates.clear();
  } else {
    bad("nodes", "expected a count or an array of nodes");
  }
  const json* es = member(root, "edges");
  if (!es) bad("edges", "missing");
  if (!es->is_array()) bad("edges", "expected an array");
  if (es->size() > limits.max_edges) bad("edges", "more than " + std::to_string(limits.max_edges) + " edges");
  for (std::size_t i = 0; i < es->size(); ++i) {
    const json& e = (*es)[i];
    const std::string f = "edges[" + std::to_string(i) + "]";
    Graph_edge ed;
    if (e.is_array()) {
      if (e.size() != 3) bad(f, "expected [u, v, length] or an object");
      ed = {nodes.at(&e[0], f + "[0]"), nodes.at(&e[1], f + "[1]"), exact(&e[2], f + "[2]", limits.numbers)};
    } else if (e.is_object()) {
      check_keys(e, f, {"u", "v", "length", "name", "comment"});
      ed = {nodes.at(member(e, "u"), f + ".u"), nodes.at(member(e, "v"), f + ".v"),
            exact(member(e, "length"), f + ".length", limits.numbers)};
    } else {
      bad(f, "expected [u, v, length] or an object");
    }
    if (ed.length <= 0) bad(f + (e.is_array() ? "[2]" : ".length"), "must be positive, got " + to_exact_string(ed.length));
    g.edges.push_back(std::move(ed));
  }
  if (!agents_required && !member(root, "agents") && !member(root, "source") && !member(root, "target"))
    return g;
  read_agents(member(root, "agents"), g, nodes, limits);
  g.source = nodes.at(member(root, "source"), "source");
  g.target = nodes.at(member(root, "target"), "target");
  return g;
}

Graph_instance parse_dimacs(std::istream& gr, const std::string& name, std::string_view agents_json,
                            std::istream* coordinates, const Graph_limits& limits) {
  Graph_instance g;
  // The whole file, scanned in place: tokens are views into it.
  std::string text;
  {
    // A file of known size is read at once; a pipe in chunks.
    const std::istream::pos_type here = gr.tellg();
    if (here != std::istream::pos_type(-1) && gr.seekg(0, std::ios::end)) {
      const std::istream::pos_type size = gr.tellg();
      gr.seekg(here);
      if (size != std::istream::pos_type(-1) && size >= here) {
        const auto bytes = static_cast<std::size_t>(size - here);
        if (bytes > limits.max_bytes)
          throw Input_error(name + ": more than " + std::to_string(limits.max_bytes) + " bytes");
        text.reserve(bytes);
      }
    }
    gr.clear(gr.rdstate() & ~std::ios::failbit);
    std::vector<char> chunk(std::size_t(1) << 20);
    while (gr.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || gr.gcount() > 0) {
      text.append(chunk.data(), static_cast<std::size_t>(gr.gcount()));
      if (text.size() > limits.max_bytes)
        throw Input_error(name + ": more than " + std::to_string(limits.max_bytes) + " bytes");
    }
    if (gr.bad()) throw Input_error("cannot read " + name);
  }
  std::size_t row = 0, n = 0, m = 0;
  bool header = false;
  const auto fail = [&](const std::string& why) -> void {
    throw Input_error(name + " line " + std::to_string(row) + ": " + why);
  };
  const auto shown = [](std::string_view t) { return internal::escape_invalid_utf8(std::string(t.substr(0, 40))); };
  // A positive decimal integer of at most 18 digits.
  const auto count = [&](std::string_view t, const char* what) {
    std::size_t v = 0;
    if (t.empty() || t.size() > 18 || t.find_first_not_of("0123456789") != std::string_view::npos ||
        std::from_chars(t.data(), t.data() + t.size(), v).ec != std::errc())
      fail(std::string("expected ") + what + ", got '" + shown(t) + "'");
    return v;
  };
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r'; };
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + at, end - at);
    at = end + 1;
    ++row;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line[0] == 'c') continue;
    std::string_view tok[5];
    std::size_t count_tokens = 0;
    for (std::size_t i = 0; i < line.size() && count_tokens < 5;) {
      while (i < line.size() && space(line[i])) ++i;
      std::size_t j = i;
      while (j < line.size() && !space(line[j])) ++j;
      if (j > i) tok[count_tokens++] = line.substr(i, j - i);
      i = j;
    }
    const std::string_view kind = tok[0], a = tok[1], b = tok[2], c = tok[3];
    if (count_tokens == 5) fail("unexpected '" + shown(tok[4]) + "' at the end");
    if (kind == "p") {
      if (header) fail("a second problem line");
      if (a != "sp") fail("expected the problem line 'p sp NODES ARCS'");
      n = count(b, "a node count");
      m = count(c, "an arc count");
      if (n < 1 || n > limits.max_nodes) fail("nodes: expected 1 to " + std::to_string(limits.max_nodes));
      if (m > limits.max_edges) fail("arcs: more than " + std::to_string(limits.max_edges));
      header = true;
      g.edges.reserve(m);
    } else if (kind == "a") {
      if (!header) fail("an arc before the problem line 'p sp NODES ARCS'");
      const std::size_t u = count(a, "a node number"), v = count(b, "a node number");
      if (u < 1 || u > n) fail("node " + shown(a) + " out of range 1.." + std::to_string(n));
      if (v < 1 || v > n) fail("node " + shown(b) + " out of range 1.." + std::to_string(n));
      // The common case, a decimal integer, builds no rational.
      std::int64_t whole = 0;
      const bool integer = !c.empty() && c.size() <= 18 && c.find_first_not_of("0123456789") == std::string_view::npos &&
                           std::from_chars(c.data(), c.data() + c.size(), whole).ec == std::errc();
      Rational w;
      std::string why;
      if (!integer && !parse_rational(std::string(c), w, why, limits.numbers)) fail("arc length: " + why);
      if (integer ? whole <= 0 : w <= 0) fail("arc length must be positive, got " + shown(c));
      if (g.edges.size() == m) fail("more arcs than the " + std::to_string(m) + " of the problem line");
      if (integer)
        g.edges.push_back(u - 1, v - 1, whole);
      else
        g.edges.push_back({u - 1, v - 1, std::move(w)});
    } else {
      fail("expected a line 'c ...', 'p sp N M' or 'a U V W', got '" + shown(line) + "'");
    }
  }
  if (!header) throw Input_error(name + ": no problem line 'p sp NODES ARCS'");
  if (g.edges.size() != m)
    throw Input_error(name + ": " + std::to_string(g.edges.size()) + " arcs, the problem line says " +
                      std::to_string(m));
  std::string().swap(text);
  g.node_ids.reserve(n);
  for (std::size_t i = 0; i < n; ++i) g.node_ids.push_back(std::to_string(i + 1));
  const Node_index nodes = read_agents_and_ends(g, agents_json, limits);
  if (coordinates) {
    g.coordinates.assign(n, std::nullopt);
    row = 0;
    const std::string co = name + " coordinates";
    for (std::string line; std::getline(*coordinates, line);) {
      ++row;
      if (line.empty() || line[0] == 'c' || line[0] == 'p') continue;
      std::istringstream in(line);
      std::string kind, id;
      double x = 0, y = 0;
      if (!(in >> kind >> id >> x >> y) || kind != "v")
        throw Input_error(co + " line " + std::to_string(row) + ": expected 'v ID X Y'");
      const std::optional<std::size_t> i = nodes.find(id);
      if (!i)
        throw Input_error(co + " line " + std::to_string(row) + ": unknown node '" +
                          internal::escape_invalid_utf8(id.substr(0, 40)) + "'");
      g.coordinates[*i] = std::make_pair(x, y);
    }
  }
  return g;
}

namespace {

json agents_json(const Graph_instance& g) {
  json as = json::array();
  for (const Graph_agent& a : g.agents)
    as.push_back({{"id", a.id}, {"start", g.node_ids[a.start]}, {"speed", to_exact_string(a.speed)},
                  {"release", to_exact_string(a.release)}});
  return as;
}

json exact_time(const Rational& q) { return internal::certified_json(Certified_number::from_rational(q)); }

}  // namespace

std::string to_json(const Graph_instance& g, int indent) {
  json j;
  json ns = json::array();
  for (std::size_t i = 0; i < g.node_ids.size(); ++i) {
    json n = {{"id", g.node_ids[i]}};
    if (i < g.coordinates.size() && g.coordinates[i]) {
      n["x"] = to_exact_string(exact_rational(g.coordinates[i]->first));
      n["y"] = to_exact_string(exact_rational(g.coordinates[i]->second));
    }
    ns.push_back(std::move(n));
  }
  j["nodes"] = std::move(ns);
  json es = json::array();
  for (const Graph_edge& e : g.edges) es.push_back({g.node_ids[e.u], g.node_ids[e.v], to_exact_string(e.length)});
  j["edges"] = std::move(es);
  j["agents"] = agents_json(g);
  j["source"] = g.node_ids[g.source];
  j["target"] = g.node_ids[g.target];
  return j.dump(indent);
}

std::string to_dimacs(const Graph_instance& g) {
  std::string o = "c ponyx graph\np sp " + std::to_string(g.node_ids.size()) + " " + std::to_string(g.edges.size()) + "\n";
  for (const Graph_edge& e : g.edges) {
    if (e.length.get_den() != 1) throw Input_error("DIMACS: edge lengths must be integers, got " + to_exact_string(e.length));
    o += "a " + std::to_string(e.u + 1) + " " + std::to_string(e.v + 1) + " " + e.length.get_num().get_str() + "\n";
  }
  return o;
}

std::string to_json(const Graph_instance& g, const Graph_delivery& d, int indent) {
  json j;
  j["method"] = "graph";
  j["certified"] = true;
  j["reachable"] = d.reachable;
  j["schema_version"] = 1;
  j["statistics"] = {{"nodes_settled", d.settled},
                     {"agent_labels", d.agent_labels},
                     {"package_states", d.package_states},
                     {"exact_comparisons", d.exact_comparisons}};
  const auto agent = [&](std::size_t i) { return g.agents[i].id; };
  if (!d.reachable) return j.dump(indent);
  j["delivery_time"] = exact_time(d.time);
  json chain = json::array();
  for (std::size_t a : d.chain) chain.push_back(agent(a));
  j["chain"] = std::move(chain);
  json hs = json::array();
  for (const Graph_handover& h : d.handovers) {
    json e = {{"from", agent(h.from)}, {"to", agent(h.to)}, {"time", exact_time(h.time)}};
    if (h.offset == 0)
      e["node"] = g.node_ids[h.u];
    else
      e["edge"] = {{"u", g.node_ids[h.u]}, {"v", g.node_ids[h.v]}, {"offset", to_exact_string(h.offset)}};
    hs.push_back(std::move(e));
  }
  j["handovers"] = std::move(hs);
  json route = json::array();
  for (const Graph_leg& l : d.legs)
    route.push_back({{"agent", agent(l.agent)},
                     {"u", g.node_ids[l.u]},
                     {"v", g.node_ids[l.v]},
                     {"length", to_exact_string(l.length)},
                     {"enter_offset", to_exact_string(l.enter_offset)},
                     {"exit_offset", to_exact_string(l.exit_offset)},
                     {"depart", exact_time(l.depart)},
                     {"arrive", exact_time(l.arrive)}});
  j["route"] = std::move(route);
  return j.dump(indent);
}

std::string render_graph_svg(const Graph_instance& g, const Graph_delivery& d) {
  const std::size_t n = g.node_ids.size();
  if (g.coordinates.size() != n) throw Input_error("--svg: the nodes have no coordinates to draw");
  double minx = 1e300, miny = 1e300, maxx = -1e300, maxy = -1e300;
  for (const auto& c : g.coordinates)
    if (c) {
      minx = std::min(minx, c->first), maxx = std::max(maxx, c->first);
      miny = std::min(miny, c->second), maxy = std::max(maxy, c->second);
    }
  if (minx > maxx) throw Input_error("--svg: the nodes have no coordinates to draw");
  for (std::size_t u = 0; u < n; ++u)
    if (!g.coordinates[u])
      throw Input_error("--svg: node '" + internal::escape_invalid_utf8(g.node_ids[u]) + "' has no coordinates");
  if (!std::isfinite(maxx - minx) || !std::isfinite(maxy - miny))
    throw Input_error("--svg: coordinates too far apart to draw (beyond the range of doubles)");
  const double W = 720, H = 560, margin = 40, legend = 140;
  double span = std::max(maxx - minx, maxy - miny);
  if (span < 1e-290) {  // all at one point (or closer than doubles can scale): drawn around it
    span = 1;
    minx -= 0.5, maxx += 0.5, miny -= 0.5, maxy += 0.5;
  }
  const double scale = std::min((W - 2 * margin - legend) / std::max(maxx - minx, span * 1e-9),
                                (H - 2 * margin - 30) / std::max(maxy - miny, span * 1e-9));
  // centred in the drawing area (left of the legend, above the caption)
  const double ox = margin + ((W - 2 * margin - legend) - (maxx - minx) * scale) / 2;
  const double oy = margin + ((H - 2 * margin - 30) - (maxy - miny) * scale) / 2;
  const auto X = [&](double x) { return ox + (x - minx) * scale; };
  const auto Y = [&](double y) { return H - oy - 30 - (y - miny) * scale; };
  static const char* const palette[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00",
                                        "#56b4e9", "#f0e442", "#000000"};
  static const char* const dashes[] = {"", "6 3", "2 2", "8 3 2 3"};
  const auto colour = [&](std::size_t a) { return palette[a % 8]; };
  const auto dash = [&](std::size_t a) { return dashes[(a / 8) % 4]; };
  std::ostringstream o;
  o.precision(6);
  // names as the file has them, made well-formed UTF-8 and XML
  const auto esc = [](const std::string& s) { return internal::xml_escape(internal::escape_invalid_utf8(s)); };

  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W
    << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H << "\" font-family=\"sans-serif\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const auto at = [&](std::size_t u) { return *g.coordinates[u]; };
  if (g.edges.size() <= 200000) {
    o << "<g class=\"edges\" stroke=\"#c8c8c8\" stroke-width=\"1\">\n";
    for (const Graph_edge& e : g.edges)
      if (g.coordinates[e.u] && g.coordinates[e.v])
        o << "<line x1=\"" << X(at(e.u).first) << "\" y1=\"" << Y(at(e.u).second) << "\" x2=\"" << X(at(e.v).first)
          << "\" y2=\"" << Y(at(e.v).second) << "\"/>\n";
    o << "</g>\n";
  }
  if (n <= 20000) {
    o << "<g class=\"nodes\" fill=\"#909090\">\n";
    for (std::size_t u = 0; u < n; ++u)
      if (g.coordinates[u]) o << "<circle cx=\"" << X(at(u).first) << "\" cy=\"" << Y(at(u).second) << "\" r=\"2.5\"/>\n";
    o << "</g>\n";
  }
  // The route: each leg a segment of its edge, by offset / length.
  const auto point = [&](std::size_t u, std::size_t v, const Rational& off, const Rational& len) {
    const double t = to_nearest_double(off / len);
    return std::make_pair(X(at(u).first + t * (at(v).first - at(u).first)),
                          Y(at(u).second + t * (at(v).second - at(u).second)));
  };
  o << "<g class=\"route\" stroke-width=\"3\" stroke-linecap=\"round\" fill=\"none\">\n";
  for (const Graph_leg& l : d.legs) {
    if (!g.coordinates[l.u] || !g.coordinates[l.v]) continue;
    const auto a = point(l.u, l.v, l.enter_offset, l.length), b = point(l.u, l.v, l.exit_offset, l.length);
    o << "<line class=\"trajectory\" data-agent=\"" << esc(g.agents[l.agent].id)
      << "\" stroke=\"" << colour(l.agent) << "\"" << (*dash(l.agent) ? std::string(" stroke-dasharray=\"") + dash(l.agent) + "\"" : "")
      << " x1=\"" << a.first << "\" y1=\"" << a.second << "\" x2=\"" << b.first << "\" y2=\"" << b.second << "\"/>\n";
  }
  o << "</g>\n";
  for (const Graph_handover& h : d.handovers) {
    const std::size_t v = h.offset == 0 ? h.u : h.v;
    if (!g.coordinates[h.u] || !g.coordinates[v]) continue;
    Rational len = 1;
    for (const Graph_leg& l : d.legs)
      if (l.u == h.u && l.v == h.v && l.enter_offset == h.offset) len = l.length;
    const auto p = h.offset == 0 ? std::make_pair(X(at(h.u).first), Y(at(h.u).second)) : point(h.u, h.v, h.offset, len);
    o << "<circle class=\"handover\" cx=\"" << p.first << "\" cy=\"" << p.second
      << "\" r=\"5\" fill=\"white\" stroke=\"black\" stroke-width=\"2\"/>\n"
      << "<text x=\"" << p.first + 7 << "\" y=\"" << p.second - 7 << "\" font-size=\"12\">t=" << to_nearest_double(h.time)
      << "</text>\n";
  }
  // where the agents start: a ring in the agent's colour, its id beside it
  if (g.agents.size() <= 1000)
    for (std::size_t a = 0; a < g.agents.size(); ++a) {
      const std::size_t u = g.agents[a].start;
      if (!g.coordinates[u]) continue;
      o << "<circle class=\"agent\" cx=\"" << X(at(u).first) << "\" cy=\"" << Y(at(u).second)
        << "\" r=\"7\" fill=\"none\" stroke=\"" << colour(a) << "\" stroke-width=\"2\"/>\n<text x=\""
        << X(at(u).first) + 8 << "\" y=\"" << Y(at(u).second) - 10 << "\" font-size=\"11\" fill=\"" << colour(a)
        << "\">" << esc(g.agents[a].id) << " (v=" << to_nearest_double(g.agents[a].speed)
        << ")</text>\n";
    }
  for (auto [u, label] : {std::make_pair(g.source, "S"), std::make_pair(g.target, "D")})
    if (g.coordinates[u])
      o << "<rect class=\"" << (*label == 'S' ? "source" : "destination") << "\" x=\"" << X(at(u).first) - 5
        << "\" y=\"" << Y(at(u).second) - 5 << "\" width=\"10\" height=\"10\" fill=\"black\"/>\n<text x=\""
        << X(at(u).first) + 8 << "\" y=\"" << Y(at(u).second) + 16 << "\" font-size=\"14\" font-weight=\"bold\">"
        << label << "</text>\n";
  // legend: the carriers, in chain order
  double ly = margin;
  for (std::size_t a : d.chain) {
    o << "<line x1=\"" << W - legend << "\" y1=\"" << ly << "\" x2=\"" << W - legend + 24 << "\" y2=\"" << ly
      << "\" stroke=\"" << colour(a) << "\" stroke-width=\"3\""
      << (*dash(a) ? std::string(" stroke-dasharray=\"") + dash(a) + "\"" : "") << "/>\n<text x=\""
      << W - legend + 30 << "\" y=\"" << ly + 4 << "\" font-size=\"12\">" << esc(g.agents[a].id) << "</text>\n";
    ly += 18;
  }
  o << "<text x=\"" << W / 2 << "\" y=\"" << H - 12 << "\" font-size=\"14\" text-anchor=\"middle\">"
    << (d.reachable ? "T = " + std::to_string(to_nearest_double(d.time)) + " (exact in the JSON result)"
                    : std::string("D cannot be reached"))
    << "</text>\n</svg>\n";
  return o.str();
}

}  // namespace ponyx
