// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/version.hpp>

#include "core/polygon.hpp"
#include "io/json_dom.hpp"
#include "io/parse.hpp"
#include "io/text.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <set>

namespace ponyx {

namespace {

using nlohmann::json;

// A JSON value that keeps number literals as text (their exact value).
struct Node {
  enum Kind { null, boolean, number, string, array, object } kind = null;
  std::string text;  // number literal or string
  std::vector<std::unique_ptr<Node>> items;
  std::vector<std::pair<std::string, std::unique_ptr<Node>>> members;
};

const char* kind_name(Node::Kind k) {
  switch (k) {
    case Node::null: return "null";
    case Node::boolean: return "a boolean";
    case Node::number: return "a number";
    case Node::string: return "a string";
    case Node::array: return "an array";
    case Node::object: return "an object";
  }
  return "?";
}

[[noreturn]] void bad(const std::string& field, const std::string& what) {
  throw Input_error(field + ": " + what);
}

const Node* member(const Node& obj, const std::string& name) {
  for (const auto& m : obj.members)
    if (m.first == name) return m.second.get();
  return nullptr;
}

// Members in order of the first offence: an unknown name, or a repeated one
// (a few members: pairwise, no allocation).
void check_keys(const Node& obj, const std::string& field,
                std::initializer_list<std::string_view> allowed) {
  for (std::size_t i = 0; i < obj.members.size(); ++i) {
    const std::string& name = obj.members[i].first;
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      bad(field.empty() ? name : field + "." + name, "unknown field");
    for (std::size_t j = 0; j < i; ++j)
      if (obj.members[j].first == name) bad(field.empty() ? name : field + "." + name, "duplicate field");
  }
}

// A value's name in messages, field + a + b, built on errors only.
struct Name {
  const std::string& field;
  const char* a = "";
  const char* b = "";
  std::string str() const { return field + a + b; }
};

Rational number(const Node* n, const Name& name, const Number_limits& limits) {
  if (!n) bad(name.str(), "missing");
  if (n->kind != Node::number && n->kind != Node::string)
    bad(name.str(), "expected a number or a numeric string, got " + std::string(kind_name(n->kind)));
  Rational q;
  std::string why;
  if (!parse_rational(n->text, q, why, limits)) bad(name.str(), why);
  return q;
}

Point_2 point(const Node* n, const std::string& field, const char* suffix,
              const Number_limits& limits) {
  if (!n) bad(field + suffix, "missing");
  if (n->kind != Node::array)
    bad(field + suffix, "expected [x, y], got " + std::string(kind_name(n->kind)));
  if (n->items.size() != 2)
    bad(field + suffix, "expected [x, y] (2 coordinates), got " + std::to_string(n->items.size()));
  return {number(n->items[0].get(), Name{field, suffix, "[0]"}, limits),
          number(n->items[1].get(), Name{field, suffix, "[1]"}, limits)};
}

// "source" and "destination": a point [x, y], {"points": [[x, y], ...]} (any
// one of them; at most max_endpoint_points, no point twice) or {"polygon":
// [[x, y], ...]} (anywhere in the closed simple polygon: docs/math.md §4.4).
constexpr std::size_t max_endpoint_points = 10000;
void endpoint(const Node* n, const std::string& field, const Number_limits& limits, Point_2& single,
              std::vector<Point_2>& points, std::vector<Point_2>& region) {
  if (n && n->kind == Node::object) {
    check_keys(*n, field, {"points", "polygon"});
    const Node* ps = member(*n, "points");
    const Node* pg = member(*n, "polygon");
    if (ps && pg) bad(field, "both \"points\" and \"polygon\" (one of them)");
    if (!ps && !pg) bad(field, "expected {\"points\": [...]} or {\"polygon\": [...]}");
    const std::string name = field + (pg ? ".polygon" : ".points");
    const Node* list = pg ? pg : ps;
    const std::size_t most = pg ? internal::max_region_vertices : max_endpoint_points;
    if (list->kind != Node::array) bad(name, "expected an array of [x, y], got " + std::string(kind_name(list->kind)));
    if (list->items.empty()) bad(name, pg ? "a polygon needs at least 3 vertices, got 0" : "at least one point is required");
    if (list->items.size() > most) bad(name, "more than " + std::to_string(most) + (pg ? " vertices" : " points"));
    std::vector<Point_2>& out = pg ? region : points;
    for (std::size_t i = 0; i < list->items.size(); ++i) {
      const std::string suffix = "[" + std::to_string(i) + "]";
      out.push_back(point(list->items[i].get(), name, suffix.c_str(), limits));
      if (!pg)
        for (std::size_t j = 0; j < i; ++j)
          if (points[j] == points[i]) bad(name + suffix, "the same point as " + name + "[" + std::to_string(j) + "]");
    }
    single = out.front();
    if (pg) internal::check_region(region, name);  // Input_error naming the field
    else if (points.size() == 1) points.clear();  // one point: the plain form
    return;
  }
  if (n && n->kind != Node::array)
    bad(field, "expected [x, y], {\"points\": [...]} or {\"polygon\": [...]}, got " + std::string(kind_name(n->kind)));
  single = point(n, field, "", limits);
}

// A robot's "passes": distinct non-empty strings, the kinds of obstacles it
// may cross.
constexpr std::size_t max_obstacles = 1000;
std::vector<std::string> kinds(const Node* n, const std::string& field) {
  if (n->kind != Node::array) bad(field, "expected an array of strings, got " + std::string(kind_name(n->kind)));
  if (n->items.size() > max_obstacles) bad(field, "more than " + std::to_string(max_obstacles) + " kinds");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n->items.size(); ++i) {
    const std::string f = field + "[" + std::to_string(i) + "]";
    const Node& k = *n->items[i];
    if (k.kind != Node::string) bad(f, "expected a string, got " + std::string(kind_name(k.kind)));
    if (k.text.empty()) bad(f, "must not be empty");
    if (std::find(out.begin(), out.end(), k.text) != out.end()) bad(f, "'" + k.text + "' named twice");
    out.push_back(k.text);
  }
  return out;
}

// "obstacles": [{"id", "kind", "polygon"}, ...] (docs/cli.md "The instance").
std::vector<Obstacle> obstacles(const Node* n, const Number_limits& limits) {
  if (n->kind != Node::array) bad("obstacles", "expected an array, got " + std::string(kind_name(n->kind)));
  if (n->items.size() > max_obstacles) bad("obstacles", "more than " + std::to_string(max_obstacles) + " obstacles");
  std::vector<Obstacle> out;
  for (std::size_t i = 0; i < n->items.size(); ++i) {
    const std::string field = "obstacles[" + std::to_string(i) + "]";
    const Node& o = *n->items[i];
    if (o.kind != Node::object) bad(field, "expected an object, got " + std::string(kind_name(o.kind)));
    check_keys(o, field, {"id", "kind", "polygon", "name", "comment"});
    Obstacle ob;
    ob.id = "o" + std::to_string(i);
    for (const auto& [key, dst] : {std::pair{"id", &ob.id}, std::pair{"kind", &ob.kind}})
      if (const Node* v = member(o, key)) {
        if (v->kind != Node::string) bad(field + "." + key, "expected a string, got " + std::string(kind_name(v->kind)));
        if (v->text.empty()) bad(field + "." + key, "must not be empty");
        *dst = v->text;
      }
    for (std::size_t j = 0; j < out.size(); ++j)
      if (out[j].id == ob.id) bad(field + ".id", "duplicate id '" + ob.id + "'");
    const Node* pg = member(o, "polygon");
    if (!pg) bad(field + ".polygon", "missing");
    const std::string name = field + ".polygon";
    if (pg->kind != Node::array) bad(name, "expected an array of [x, y], got " + std::string(kind_name(pg->kind)));
    if (pg->items.size() > internal::max_region_vertices)
      bad(name, "more than " + std::to_string(internal::max_region_vertices) + " vertices");
    for (std::size_t j = 0; j < pg->items.size(); ++j) {
      const std::string suffix = "[" + std::to_string(j) + "]";
      ob.polygon.push_back(point(pg->items[j].get(), name, suffix.c_str(), limits));
    }
    internal::check_region(ob.polygon, name);
    out.push_back(std::move(ob));
  }
  return out;
}

// nlohmann's SAX parser is iterative; we build the tree with an explicit
// stack and a depth limit, so deep nesting is an error, never a stack overflow.
// The elements of the root's "robots" array are read into Robots as each one
// closes and their nodes freed: memory stays about the instance's own, and the
// robot limit is enforced the moment the array passes it. A robot's error is
// kept (the first one, in array order) and raised after the checks that come
// before the robots' (root fields, source, destination), as on a whole tree.
class Tree_builder : public json::json_sax_t {
 public:
  explicit Tree_builder(const Parse_limits& limits) : limits_(limits) {}
  std::unique_ptr<Node> root;
  std::string error;       // the parse failed: "input: " + error
  std::string field_error; // the parse stopped on a field: thrown as it is

  // The root's first "robots" member, when it was an array: its robots, or
  // the first error among them.
  const Node* robot_array() const { return robots_; }
  std::vector<Robot> robots;
  std::string robot_error;  // robots[robot_error_index]'s (the last of robots, if its id was read)
  std::size_t robot_error_index = 0;

  bool null() override { return leaf(Node::null, ""); }
  bool boolean(bool b) override { return leaf(Node::boolean, b ? "true" : "false"); }
  bool number_integer(number_integer_t v) override { return leaf(Node::number, std::to_string(v)); }
  bool number_unsigned(number_unsigned_t v) override { return leaf(Node::number, std::to_string(v)); }
  bool number_float(number_float_t, const string_t& s) override { return leaf(Node::number, s); }
  bool string(string_t& s) override { return leaf(Node::string, s); }
  bool binary(binary_t&) override { return fail("binary values are not JSON text"); }
  bool start_object(std::size_t) override { return open(Node::object); }
  bool key(string_t& k) override {
    stack_.back()->members.emplace_back(k, nullptr);
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(Node::array); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& e) override {
    error = "malformed JSON at byte " + std::to_string(pos) + ": " + internal::json_error_message(e.what());
    return false;
  }

 private:
  bool fail(const std::string& m) { error = m; return false; }
  bool in_robot_array() const { return robots_ && !stack_.empty() && stack_.back() == robots_; }
  Node* attach(std::unique_ptr<Node> n) {
    Node* raw = n.get();
    if (stack_.empty()) {
      root = std::move(n);
    } else if (stack_.back()->kind == Node::array) {
      stack_.back()->items.push_back(std::move(n));
    } else {
      stack_.back()->members.back().second = std::move(n);
    }
    return raw;
  }
  // An element starts in the robot array: the limit applies now.
  bool count_robot() {
    if (++robot_count_ <= limits_.max_robots) return true;
    field_error = "robots: more than " + std::to_string(limits_.max_robots) + " robots";
    return false;
  }
  bool leaf(Node::Kind k, std::string text) {
    if (in_robot_array() && !count_robot()) return false;
    auto n = std::make_unique<Node>();
    n->kind = k;
    n->text = std::move(text);
    attach(std::move(n));
    if (in_robot_array()) take_robot();
    return true;
  }
  bool open(Node::Kind k) {
    if (stack_.size() >= limits_.max_depth)
      return fail("JSON nested deeper than " + std::to_string(limits_.max_depth) + " levels");
    if (in_robot_array() && !count_robot()) return false;
    const bool robot_array = k == Node::array && stack_.size() == 1 && !robots_ &&
                             stack_[0]->kind == Node::object &&
                             stack_[0]->members.back().first == "robots";
    auto n = std::make_unique<Node>();
    n->kind = k;
    stack_.push_back(attach(std::move(n)));
    if (robot_array) robots_ = stack_.back();
    return true;
  }
  bool close() {
    stack_.pop_back();
    if (in_robot_array()) take_robot();
    return true;
  }
  // The robot array's one element has closed: read it (unless an earlier one
  // failed) and free its node.
  void take_robot();

  const Parse_limits& limits_;
  std::vector<Node*> stack_;
  Node* robots_ = nullptr;
  std::size_t robot_count_ = 0;
};

// The robot array's element i: checked in the order of the fields' list (the
// id, the position, the speed); repeated ids are found once all are read.
void Tree_builder::take_robot() {
  std::unique_ptr<Node> n = std::move(robots_->items.back());
  robots_->items.pop_back();
  if (!robot_error.empty()) return;  // robots past the first error are not read
  const std::size_t i = robots.size();
  const Node& r = *n;
  const std::string field = "robots[" + std::to_string(i) + "]";
  bool id_read = false;
  try {
    if (r.kind != Node::object) bad(field, "expected an object, got " + std::string(kind_name(r.kind)));
    check_keys(r, field, {"id", "position", "speed", "passes", "name", "comment"});
    Robot& robot = internal::append_robot(robots);
    if (const Node* id = member(r, "id")) {
      if (id->kind != Node::string) bad(field + ".id", "expected a string");
      if (id->text.empty()) bad(field + ".id", "must not be empty");
      robot.id = id->text;
    } else {
      robot.id = "r" + std::to_string(i);
    }
    id_read = true;
    robot.position = point(member(r, "position"), field, ".position", limits_.numbers);
    robot.speed = number(member(r, "speed"), Name{field, ".speed"}, limits_.numbers);
    if (robot.speed <= 0)
      bad(field + ".speed", "must be positive, got " + to_exact_string(robot.speed));
    if (const Node* ps = member(r, "passes")) robot.passes = kinds(ps, field + ".passes");
  } catch (const Input_error& e) {
    // A robot whose id was read stays, for the check of repeated ids (named
    // before its position's and speed's errors).
    if (!id_read && robots.size() > i) robots.pop_back();
    robot_error = e.what();
    robot_error_index = i;
  }
}

// ---- the common case in one pass ------------------------------------------
// An instance of the plain shape (the keys source, destination, robots; robots
// with id, position, speed; numbers without exponent, strings without escapes
// or non-ASCII bytes; no other keys) is read straight into an Instance. On
// anything else, valid or not, it answers nullopt and the tree parser below
// decides, with its messages: this path never rejects and never accepts what
// the tree parser would reject (tests/test_io.cpp and the fuzzer compare them).
class Plain_reader {
 public:
  Plain_reader(std::string_view t, const Parse_limits& l) : t_(t), limits_(l) {}

  std::optional<Instance> read() {
    if (limits_.max_depth < 4) return std::nullopt;  // the tree parser's depth limit applies
    Instance in;
    bool source = false, destination = false, robots = false;
    if (!expect('{')) return std::nullopt;
    do {
      std::string_view key;
      if (!string(key) || !expect(':')) return std::nullopt;
      if (key == "source" && !source) {
        if (!point(in.source)) return std::nullopt;
        source = true;
      } else if (key == "destination" && !destination) {
        if (!point(in.destination)) return std::nullopt;
        destination = true;
      } else if (key == "robots" && !robots) {
        if (!robot_list(in.robots)) return std::nullopt;
        robots = true;
      } else {
        return std::nullopt;
      }
    } while (expect(','));
    if (!expect('}') || !source || !destination || !robots) return std::nullopt;
    skip_space();
    if (i_ != t_.size() || internal::first_repeated_id(in.robots)) return std::nullopt;
    return in;
  }

 private:
  void skip_space() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\n' || t_[i_] == '\r')) ++i_;
  }
  bool expect(char c) {
    skip_space();
    if (i_ < t_.size() && t_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  // A string without escapes, control characters or non-ASCII bytes.
  bool string(std::string_view& out) {
    if (!expect('"')) return false;
    const std::size_t start = i_;
    for (; i_ < t_.size(); ++i_) {
      const auto c = static_cast<unsigned char>(t_[i_]);
      if (c == '"') {
        out = t_.substr(start, i_ - start);
        ++i_;
        return true;
      }
      if (c == '\\' || c < 0x20 || c >= 0x80) return false;
    }
    return false;
  }
  // A JSON number without exponent (so within the double range, as the tree
  // parser's lexer requires), or a string; its exact value.
  bool number(Rational& out) {
    skip_space();
    std::string_view text;
    if (i_ < t_.size() && t_[i_] == '"') {
      if (!string(text)) return false;
    } else {
      const std::size_t start = i_;
      if (i_ < t_.size() && t_[i_] == '-') ++i_;
      if (i_ >= t_.size() || !std::isdigit(static_cast<unsigned char>(t_[i_]))) return false;
      if (t_[i_] == '0') {
        ++i_;
      } else {
        while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
      }
      if (i_ < t_.size() && t_[i_] == '.') {
        ++i_;
        const std::size_t frac = i_;
        while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
        if (i_ == frac) return false;
      }
      if (i_ < t_.size() && (t_[i_] == 'e' || t_[i_] == 'E')) return false;
      text = t_.substr(start, i_ - start);
      if (text.size() > 300) return false;
    }
    std::string why;
    return parse_rational(text, out, why, limits_.numbers);
  }
  bool point(Point_2& p) {
    return expect('[') && number(p.x) && expect(',') && number(p.y) && expect(']');
  }
  bool robot_list(std::vector<Robot>& robots) {
    if (!expect('[')) return false;
    do {
      if (robots.size() >= limits_.max_robots) return false;
      const std::size_t index = robots.size();
      Robot& r = internal::append_robot(robots);
      bool id = false, position = false, speed = false;
      if (!expect('{')) return false;
      do {
        std::string_view key;
        if (!string(key) || !expect(':')) return false;
        if (key == "id" && !id) {
          std::string_view v;
          if (!string(v) || v.empty()) return false;
          r.id = v;
          id = true;
        } else if (key == "position" && !position) {
          if (!point(r.position)) return false;
          position = true;
        } else if (key == "speed" && !speed) {
          if (!number(r.speed) || r.speed <= 0) return false;
          speed = true;
        } else {
          return false;
        }
      } while (expect(','));
      if (!expect('}') || !position || !speed) return false;
      if (!id) r.id = "r" + std::to_string(index);
    } while (expect(','));
    return expect(']');
  }

  std::string_view t_;
  const Parse_limits& limits_;
  std::size_t i_ = 0;
};

}  // namespace

std::optional<Instance> internal::parse_plain_instance(std::string_view text,
                                                      const Parse_limits& limits) {
  if (text.size() > limits.max_bytes) return std::nullopt;
  return Plain_reader(text, limits).read();
}

Instance parse_instance(std::string_view text, const Parse_limits& limits) {
  if (std::optional<Instance> plain = internal::parse_plain_instance(text, limits))
    return std::move(*plain);
  return internal::parse_instance_tree(text, limits);
}

Instance internal::parse_instance_tree(std::string_view text, const Parse_limits& limits) {
  if (text.size() > limits.max_bytes)
    throw Input_error("input: larger than " + std::to_string(limits.max_bytes) + " bytes");
  // nlohmann's lexer ends the input at a NUL byte: whatever follows would be
  // ignored. No JSON text holds one (not even inside a string).
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos)
    throw Input_error("input: a NUL byte at byte " + std::to_string(nul + 1) + " (not JSON text)");
  Tree_builder tb(limits);
  bool ok = json::sax_parse(text.begin(), text.end(), &tb, json::input_format_t::json, true);
  if (!tb.field_error.empty()) throw Input_error(tb.field_error);
  if (!ok || !tb.root)
    throw Input_error("input: " + (tb.error.empty() ? std::string("malformed JSON") : tb.error));
  const Node& root = *tb.root;
  if (root.kind != Node::object)
    throw Input_error("input: expected a JSON object, got " + std::string(kind_name(root.kind)));
  check_keys(root, "", {"source", "destination", "robots", "obstacles", "name", "comment", "meta"});

  Instance in;
  endpoint(member(root, "source"), "source", limits.numbers, in.source, in.source_points, in.source_region);
  endpoint(member(root, "destination"), "destination", limits.numbers, in.destination, in.destination_points,
           in.destination_region);
  const Node* robots = member(root, "robots");
  if (!robots) bad("robots", "missing");
  if (robots->kind != Node::array)
    bad("robots", "expected an array, got " + std::string(kind_name(robots->kind)));
  if (robots != tb.robot_array()) throw std::logic_error("parse_instance_tree: robots not read");
  // The first offence in array order; a repeated id is named before the
  // position and speed of its robot.
  const std::optional<std::size_t> repeat = internal::first_repeated_id(tb.robots);
  if (repeat && (tb.robot_error.empty() || *repeat <= tb.robot_error_index))
    bad("robots[" + std::to_string(*repeat) + "].id",
        "duplicate id '" + tb.robots[*repeat].id + "'");
  if (!tb.robot_error.empty()) throw Input_error(tb.robot_error);
  if (tb.robots.empty()) bad("robots", "at least one robot is required");
  in.robots = std::move(tb.robots);
  if (const Node* obs = member(root, "obstacles")) in.obstacles = obstacles(obs, limits.numbers);
  return in;
}

json internal::certified_json(const Certified_number& c) {
  json j;
  j["value"] = c.value;
  j["lower"] = to_exact_string(c.lower);
  j["upper"] = to_exact_string(c.upper);
  if (c.algebraic) {
    json coeffs = json::array();
    for (const Integer& z : c.algebraic->coefficients) coeffs.push_back(z.get_str());
    j["algebraic"] = {{"polynomial", coeffs},
                      {"isolating_interval",
                       {to_exact_string(c.algebraic->lower), to_exact_string(c.algebraic->upper)}}};
  }
  return j;
}

namespace {
// ---- the compact form written directly (batch: one line per instance) ----
// Byte for byte what result_json(r).dump(-1) prints (tests/test_io.cpp checks
// it on every case): nlohmann::json objects are std::maps, so keys are written
// in sorted order; numbers through nlohmann's own shortest round-trip
// formatting; strings that would need escaping (or UTF-8 checks) through
// nlohmann itself.
class Compact_writer {
 public:
  explicit Compact_writer(std::string& out) : out_(out) {}

  // Containers: a value inside one is preceded by a comma unless it is the
  // first (key() and item() write it).
  void open(char c) {
    out_ += c;
    first_[++depth_] = true;
  }
  void close(char c) {
    out_ += c;
    --depth_;
  }
  void item() {
    if (!first_[depth_]) out_ += ',';
    first_[depth_] = false;
  }
  void key(const char* k) {  // keys here are plain ASCII
    item();
    out_ += '"';
    out_ += k;
    out_ += "\":";
  }

  void string(const std::string& s) {
    for (const char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 || u >= 0x80 || c == '"' || c == '\\') {
        out_ += json(s).dump();
        return;
      }
    }
    out_ += '"';
    out_ += s;
    out_ += '"';
  }
  void number(double x) {
    if (!std::isfinite(x)) {
      out_ += "null";
      return;
    }
    char buffer[64];
    const char* end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, x);
    out_.append(buffer, static_cast<std::size_t>(end - buffer));
  }
  void strings(const std::vector<std::string>& v) {
    open('[');
    for (const std::string& x : v) {
      item();
      string(x);
    }
    close(']');
  }
  void certified(const Certified_number& c) {  // keys: algebraic, lower, upper, value
    open('{');
    if (c.algebraic) {
      key("algebraic");
      open('{');
      key("isolating_interval");
      strings({to_exact_string(c.algebraic->lower), to_exact_string(c.algebraic->upper)});
      key("polynomial");
      open('[');
      for (const Integer& z : c.algebraic->coefficients) {
        item();
        string(z.get_str());
      }
      close(']');
      close('}');
    }
    key("lower");
    string(to_exact_string(c.lower));
    key("upper");
    string(to_exact_string(c.upper));
    key("value");
    number(c.value);
    close('}');
  }
  // Result keys in sorted order: case, certified, chain, delivery_time,
  // destination_choice, destination_point, guarantee, handovers, method,
  // notes, parameter, point_sets, relative_gap, schema_version,
  // source_choice, source_point, statistics, status
  // (trajectories: the DOM path).
  void result(const Result& r) {
    open('{');
    key("case");
    string(r.case_label);
    key("certified");
    out_ += r.certified ? "true" : "false";
    key("chain");
    strings(r.chain);
    key("delivery_time");
    certified(r.delivery_time);
    if (r.destination_choice) {
      key("destination_choice");
      out_ += std::to_string(*r.destination_choice);
    }
    if (r.destination_point) point_of("destination_point", *r.destination_point);
    if (!r.guarantee_bound.empty()) {
      key("guarantee");
      string(r.guarantee_bound);
    }
    key("handovers");
    open('[');
    for (const Handover& h : r.handovers) {  // keys: from, point, time, to
      item();
      open('{');
      key("from");
      string(h.from);
      key("point");
      xy(h.x, h.y);
      key("time");
      certified(h.time);
      key("to");
      string(h.to);
      close('}');
    }
    close(']');
    key("method");
    string(r.method);
    if (!r.notes.empty()) {
      key("notes");
      strings(r.notes);
    }
    if (r.parameter) {  // keys: name, value
      key("parameter");
      open('{');
      key("name");
      string(r.parameter_name);
      key("value");
      certified(*r.parameter);
      close('}');
    }
    if (r.point_set_choices) {  // keys: choices, solved
      key("point_sets");
      open('{');
      key("choices");
      out_ += std::to_string(r.point_set_choices);
      key("solved");
      out_ += std::to_string(r.point_set_choices_solved);
      close('}');
    }
    if (r.relative_gap) {
      key("relative_gap");
      number(*r.relative_gap);
    }
    key("schema_version");
    out_ += std::to_string(result_schema_version);
    if (r.source_choice) {
      key("source_choice");
      out_ += std::to_string(*r.source_choice);
    }
    if (r.source_point) point_of("source_point", *r.source_point);
    if (!r.statistics.empty()) {  // a map: sorted, a repeated name keeps its last count
      std::map<std::string, std::size_t> st;
      for (const auto& [name, count] : r.statistics) st[name] = count;
      key("statistics");
      open('{');
      for (const auto& [name, count] : st) {
        item();
        string(name);
        out_ += ':';
        out_ += std::to_string(count);
      }
      close('}');
    }
    if (!r.status.empty()) {
      key("status");
      string(r.status);
    }
    close('}');
  }

 private:
  void xy(const Certified_number& x, const Certified_number& y) {  // keys: x, y
    open('{');
    key("x");
    certified(x);
    key("y");
    certified(y);
    close('}');
  }
  void point_of(const char* name, const Point_2& p) {
    key(name);
    xy(Certified_number::from_rational(p.x), Certified_number::from_rational(p.y));
  }
  std::string& out_;
  bool first_[8] = {};  // per open container (the result nests 5 deep)
  int depth_ = 0;
};
}  // namespace

std::string to_json(const Result& r, int indent) {
  if (indent >= 0 || !r.trajectories.empty()) return internal::result_json(r).dump(indent);
  std::string out;
  out.reserve(768);  // a tangent line is ~650 bytes (reserving 1000 measured 15-40 % slower)
  Compact_writer(out).result(r);
  return out;
}

json internal::instance_json(const Instance& in) {
  auto pt = [](const Point_2& p) { return json::array({to_exact_string(p.x), to_exact_string(p.y)}); };
  json robots = json::array();
  for (const Robot& r : in.robots) {
    robots.push_back({{"id", r.id}, {"position", pt(r.position)}, {"speed", to_exact_string(r.speed)}});
    if (!r.passes.empty()) robots.back()["passes"] = r.passes;
  }
  auto end = [&](const Point_2& single, const std::vector<Point_2>& points, const std::vector<Point_2>& region) {
    if (points.empty() && region.empty()) return pt(single);
    json ps = json::array();
    for (const Point_2& p : region.empty() ? points : region) ps.push_back(pt(p));
    return json{{region.empty() ? "points" : "polygon", ps}};
  };
  json out = {{"source", end(in.source, in.source_points, in.source_region)},
              {"destination", end(in.destination, in.destination_points, in.destination_region)},
              {"robots", robots}};
  if (!in.obstacles.empty()) {
    json obs = json::array();
    for (const Obstacle& o : in.obstacles) {
      json poly = json::array();
      for (const Point_2& p : o.polygon) poly.push_back(pt(p));
      json one = {{"id", o.id}, {"polygon", poly}};
      if (!o.kind.empty()) one["kind"] = o.kind;
      obs.push_back(one);
    }
    out["obstacles"] = obs;
  }
  return out;
}

std::string to_json(const Instance& in, int indent) { return internal::instance_json(in).dump(indent); }
json internal::result_json(const Result& r) {
  json j;
  j["method"] = r.method;
  j["certified"] = r.certified;
  j["case"] = r.case_label;
  j["delivery_time"] = certified_json(r.delivery_time);
  j["chain"] = r.chain;
  json hs = json::array();
  for (const Handover& h : r.handovers)
    hs.push_back({{"from", h.from}, {"to", h.to}, {"time", certified_json(h.time)},
                  {"point", {{"x", certified_json(h.x)}, {"y", certified_json(h.y)}}}});
  j["handovers"] = hs;
  if (r.parameter)
    j["parameter"] = {{"name", r.parameter_name}, {"value", certified_json(*r.parameter)}};
  if (r.relative_gap) j["relative_gap"] = *r.relative_gap;
  if (r.source_choice) j["source_choice"] = *r.source_choice;
  if (r.point_set_choices)
    j["point_sets"] = {{"choices", r.point_set_choices}, {"solved", r.point_set_choices_solved}};
  if (r.destination_choice) j["destination_choice"] = *r.destination_choice;
  auto xy = [](const Point_2& p) {
    return json{{"x", certified_json(Certified_number::from_rational(p.x))},
                {"y", certified_json(Certified_number::from_rational(p.y))}};
  };
  if (r.source_point) j["source_point"] = xy(*r.source_point);
  if (r.destination_point) j["destination_point"] = xy(*r.destination_point);
  j["schema_version"] = result_schema_version;
  if (!r.guarantee_bound.empty()) j["guarantee"] = r.guarantee_bound;
  if (!r.trajectories.empty()) {
    json ts = json::array();
    for (const Trajectory& t : r.trajectories) {
      json w = json::array();
      for (const Waypoint& p : t.waypoints)
        w.push_back({{"x", to_exact_string(p.point.x)}, {"y", to_exact_string(p.point.y)},
                     {"time", certified_json(p.time)}});
      ts.push_back({{"robot", t.robot}, {"waypoints", w}});
    }
    j["trajectories"] = ts;
  }
  if (!r.statistics.empty()) {
    json st = json::object();
    for (const auto& [name, count] : r.statistics) st[name] = count;
    j["statistics"] = st;
  }
  if (!r.notes.empty()) j["notes"] = r.notes;
  if (!r.status.empty()) j["status"] = r.status;
  return j;
}

}  // namespace ponyx
