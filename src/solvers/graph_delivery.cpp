// SPDX-License-Identifier: LGPL-3.0-or-later
// Fast delivery on a graph (include/ponyx/graph_delivery.hpp; docs/math.md
// §4.3, "The engine"). Lengths are scaled to 64-bit integers over their
// common denominator D, so a time is P + L·w_c: an exact anchor P, an
// integer length L and the carrier's exact weight w_c = 1/(v_c D).
//   0. Dijkstras from s and to y (integers): a first upper bound T_ub (a
//      lone agent: to s, then to y), and the distance to y, by which what
//      cannot deliver by T_ub is dropped;
//   1. the agents' Pareto fronts: one integer Dijkstra per agent, fastest
//      first, keeping (u, j) only when j reaches u before every agent kept
//      there so far;
//   2. the package search over states (node, carrier) among the fronts.
// Comparisons of times are filtered: doubles with a proved relative error
// bound decide unless two times are within it, then rationals decide.
// Inputs whose lengths do not scale (or beyond 2^32 nodes) go to the
// reference engine.
#include "core/big_allocator.hpp"
#include "solvers/graph_delivery_internal.hpp"

#include <ponyx/error.hpp>
#include <ponyx/graph_delivery.hpp>

#include <gmp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <queue>
#include <string>
#include <unordered_map>

namespace ponyx {
namespace {

constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
__extension__ typedef __int128 Int128;  // GCC and Clang
#if defined(__GNUC__)
#define PONYX_INLINE __attribute__((always_inline)) inline
#define PONYX_NOINLINE __attribute__((noinline))
#else
#define PONYX_INLINE inline
#define PONYX_NOINLINE
#endif

constexpr double unit = 0x1p-53;         // unit roundoff of double
constexpr double tiny = 0x1p-800;        // below it, comparisons go exact
constexpr double filter_range = 0x1p900;  // weights and releases inside [1/range, range]

// An error bound stored in a float, rounded up.
float bound_up(double e) {
  const float f = static_cast<float>(e);
  return static_cast<double>(f) >= e ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
}

// Compressed adjacency: the arcs of u are [first[u], first[u + 1]).
struct Arc {
  std::int64_t length;  // scaled: an integer
  std::uint32_t to, edge;
};
using internal::Big_vector;

struct Adjacency {
  Big_vector<std::size_t> first;
  Big_vector<Arc> arcs;
};

// A monotone priority queue of (key, node) with integer keys (a radix
// heap): every key pushed is at least the last key popped, as in Dijkstra.
// Bucket b > 0 holds keys whose highest bit differing from the last popped
// key is b - 1; bucket 0 holds keys equal to it.
class Radix_heap {
 public:
  bool empty() const { return size_ == 0; }
  void clear() {
    for (auto& b : buckets_) b.clear();
    size_ = 0;
    last_ = 0;
  }
  void push(std::int64_t key, std::uint32_t node) {
    buckets_[bucket(key)].push_back({key, node});
    ++size_;
  }
  std::pair<std::int64_t, std::uint32_t> pop() {
    if (buckets_[0].empty()) {
      std::size_t b = 1;
      while (buckets_[b].empty()) ++b;
      last_ = std::min_element(buckets_[b].begin(), buckets_[b].end())->first;
      for (const auto& item : buckets_[b]) buckets_[bucket(item.first)].push_back(item);
      buckets_[b].clear();
    }
    const auto item = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return item;
  }

 private:
  std::size_t bucket(std::int64_t key) const {
    return key == last_ ? 0 : 64 - static_cast<std::size_t>(__builtin_clzll(static_cast<std::uint64_t>(key ^ last_)));
  }
  std::array<std::vector<std::pair<std::int64_t, std::uint32_t>>, 65> buckets_;
  std::int64_t last_ = 0;
  std::size_t size_ = 0;
};

// A time P + L·w_carrier with P = anchors[anchor]; `approx` is within
// relative `err` of it.
struct Time {
  double approx;
  float err;
  std::uint32_t anchor, carrier;
  std::int64_t L;
};

// An anchor is an exact value (value < exact.size()) or, lazily, the time
// of a package state (anchor `from`, carrier, L) where an agent already
// waiting took the package over.
struct Anchor {
  double approx;
  float err;
  std::uint32_t value = none;  // index into `exact`, or none: lazy
  std::uint32_t from = none, carrier = none;
  std::int64_t L = 0;
};

using internal::Graph_takeover;

class Engine {
 public:
  Engine(std::size_t n, const Graph_edges& edges, const std::vector<Graph_agent>& agents,
         const Graph_delivery_options& options)
      : n_(n), edges_(edges), agents_(agents), options_(options) {
    const Integer& scale = edges.denominator();
    build_adjacency();
    const std::size_t k = agents.size();
    weight_.resize(k);
    weight_approx_.resize(k);
    release_anchor_.resize(k);
    small_weight_.resize(k);
    std::unordered_map<std::string, std::uint32_t> releases;  // one anchor per release value
    const Integer small = Integer(1) << 31;
    small_weights_ = true;
    for (std::size_t j = 0; j < k; ++j) {
      weight_[j] = 1 / (agents[j].speed * Rational(scale));
      weight_approx_[j] = weight_[j].get_d();
      filtered_ = filtered_ && in_range(weight_approx_[j]) &&
                  (agents[j].release == 0 || in_range(agents[j].release.get_d()));
      const Integer &num = weight_[j].get_num(), &den = weight_[j].get_den();
      small_weights_ = small_weights_ && num < small && den < small;
      if (small_weights_) small_weight_[j] = {num.get_si(), den.get_si()};
      auto [it, fresh] = releases.emplace(agents[j].release.get_str(), 0);
      if (fresh) it->second = value_anchor(agents[j].release);
      release_anchor_[j] = it->second;
    }
    // Speed ranks (equal speeds, equal ranks): integer comparisons below.
    rank_.resize(k);
    std::vector<std::uint32_t> order(k);
    for (std::size_t j = 0; j < k; ++j) order[j] = static_cast<std::uint32_t>(j);
    std::sort(order.begin(), order.end(), [&](std::uint32_t p, std::uint32_t q) { return agents[p].speed < agents[q].speed; });
    for (std::size_t i = 0; i < k; ++i)
      rank_[order[i]] = i > 0 && agents[order[i]].speed == agents[order[i - 1]].speed ? rank_[order[i - 1]]
                                                                                      : static_cast<std::int32_t>(i);
  }

  Graph_delivery run(std::size_t s, std::size_t y);

  static constexpr std::int64_t far = std::numeric_limits<std::int64_t>::max();

  // Dijkstra in integers from `from` (far: unreachable); with `wanted`, it
  // stops once every node marked there is settled.
  Big_vector<std::int64_t> distances(std::size_t from, const std::vector<char>* wanted) const {
    Big_vector<std::int64_t> d(n_, far);
    std::size_t left = 0;
    if (wanted)
      for (char w : *wanted) left += w != 0;
    Radix_heap open;
    open.push(0, static_cast<std::uint32_t>(from));
    d[from] = 0;
    while (!open.empty() && (!wanted || left > 0)) {
      const auto [du, u] = open.pop();
      if (du > d[u]) continue;
      if (wanted) left -= (*wanted)[u] != 0;
      for (std::size_t i = adj_.first[u]; i < adj_.first[u + 1]; ++i) {
        const Arc& a = adj_.arcs[i];
        if (du + a.length < d[a.to]) {
          d[a.to] = du + a.length;
          open.push(d[a.to], a.to);
        }
      }
    }
    return d;
  }

 private:
  static bool in_range(double x) { return std::isfinite(x) && x <= filter_range && x >= 1 / filter_range; }

  void build_adjacency() {
    adj_.first.assign(n_ + 1, 0);
    for (std::size_t i = 0; i < edges_.size(); ++i) ++adj_.first[edges_.u(i) + 1], ++adj_.first[edges_.v(i) + 1];
    for (std::size_t u = 0; u < n_; ++u) adj_.first[u + 1] += adj_.first[u];
    adj_.arcs.resize(adj_.first[n_]);
    Big_vector<std::size_t> at(adj_.first.begin(), adj_.first.end() - 1);
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      const std::int64_t l = edges_.scaled(i);
      const std::size_t u = edges_.u(i), v = edges_.v(i);
      adj_.arcs[at[u]++] = {l, static_cast<std::uint32_t>(v), static_cast<std::uint32_t>(i)};
      adj_.arcs[at[v]++] = {l, static_cast<std::uint32_t>(u), static_cast<std::uint32_t>(i)};
    }
  }

  std::uint32_t value_anchor(const Rational& q) {
    exact_.push_back(q);
    Anchor a;
    a.approx = q.get_d();
    a.err = bound_up(2 * unit);
    a.value = static_cast<std::uint32_t>(exact_.size() - 1);
    anchors_.push_back(a);
    return static_cast<std::uint32_t>(anchors_.size() - 1);
  }

  // The time P + L w_c, with its approximation and error bound: the weight,
  // L and the product each round once, the sum once (all terms >= 0).
  Time time(std::uint32_t anchor, std::uint32_t carrier, std::int64_t L) const {
    const Anchor& a = anchors_[anchor];
    return {a.approx + static_cast<double>(L) * weight_approx_[carrier], bound_up(a.err + 6 * unit), anchor,
            carrier, L};
  }

  const Rational& exact_anchor(std::uint32_t anchor) {
    if (anchors_[anchor].value != none) return exact_[anchors_[anchor].value];
    // Walk up to an anchor with a value, then fill the lazy ones down.
    std::vector<std::uint32_t> path;
    for (std::uint32_t a = anchor; anchors_[a].value == none; a = anchors_[a].from) path.push_back(a);
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      Anchor& a = anchors_[*it];
      Rational v = exact_[anchors_[a.from].value] + Rational(a.L) * weight_[a.carrier];
      exact_.push_back(std::move(v));
      a.value = static_cast<std::uint32_t>(exact_.size() - 1);
    }
    return exact_[anchors_[anchor].value];
  }

  // a_j(u) = r_j + L w_j for the label (u, j, L).
  Time arrival(std::uint32_t j, std::int64_t L) const { return time(release_anchor_[j], j, L); }

  Rational exact(const Time& t) { return exact_anchor(t.anchor) + Rational(t.L) * weight_[t.carrier]; }

  // -1, 0, 1 as x <, =, > y: the filter decides when the approximations
  // are further apart than their error bounds, else rationals.
  PONYX_INLINE int compare(const Time& x, const Time& y) {
    if (x.anchor == y.anchor) {
      if (x.carrier == y.carrier) return (x.L > y.L) - (x.L < y.L);
      if (small_weights_) {  // L_x w_x against L_y w_y in 128-bit integers (< 2^124)
        const auto [nx, dx] = small_weight_[x.carrier];
        const auto [ny, dy] = small_weight_[y.carrier];
        const Int128 a = static_cast<Int128>(x.L) * nx * dy, b = static_cast<Int128>(y.L) * ny * dx;
        return (a > b) - (a < b);
      }
    }
    const int order = filter(x.approx, x.err, y.approx, y.err);
    return order != 0 ? order : compare_exactly(x, y);
  }

  // -1 or 1 when the approximations (relative errors ex, ey) prove the
  // order, 0 when they cannot.
  PONYX_INLINE int filter(double x, float ex, double y, float ey) const {
    const double big = std::max(x, y);
    if (!filtered_ || !(big > tiny)) return 0;
    const double tol = (static_cast<double>(ex) + static_cast<double>(ey)) * big * (1 + 8 * unit);
    return y - x > tol ? -1 : x - y > tol ? 1 : 0;
  }

  PONYX_NOINLINE int compare_exactly(const Time& x, const Time& y) {
    ++exact_comparisons_;
    const int c = cmp(exact(x), exact(y));
    return (c > 0) - (c < 0);
  }

  std::size_t n_;
  const Graph_edges& edges_;
  const std::vector<Graph_agent>& agents_;
  Graph_delivery_options options_;
  Adjacency adj_;
  std::vector<Rational> weight_;  // 1 / (v_j D)
  std::vector<double> weight_approx_;
  std::vector<std::int32_t> rank_;
  std::vector<std::pair<std::int64_t, std::int64_t>> small_weight_;  // w_j = first / second, both < 2^31
  bool small_weights_ = true;
  std::vector<std::uint32_t> release_anchor_;
  std::vector<Anchor> anchors_;
  std::vector<Rational> exact_;
  bool filtered_ = true;
  std::size_t exact_comparisons_ = 0;
};

Graph_delivery Engine::run(std::size_t s, std::size_t y) {
  Graph_delivery r;
  if (s == y) {  // the package is there at time 0
    r.reachable = true;
    r.time = 0;
    r.settled = 1;
    return r;
  }
  const std::size_t k = agents_.size();

  // 0. Distances from s, until y and every agent's start are settled.
  std::vector<char> wanted(n_, 0);
  for (const Graph_agent& a : agents_) wanted[a.start] = 1;
  wanted[y] = 1;
  Big_vector<std::int64_t> from_s = distances(s, &wanted);
  std::vector<char>().swap(wanted);
  std::optional<Time> bound;  // T_ub: the best lone agent
  for (std::uint32_t j = 0; j < k; ++j) {
    if (from_s[agents_[j].start] == far || from_s[y] == far) continue;
    const Time t = time(release_anchor_[j], j, from_s[agents_[j].start] + from_s[y]);
    if (!bound || compare(t, *bound) < 0) bound = t;
  }
  if (!bound) return r;
  const Rational T_ub = exact(*bound);
  Big_vector<std::int64_t>().swap(from_s);
  // A state at u after time t, or an agent there then, is of no use when
  // t + dist(u, y) / v_max > T_ub: the package cannot be at y before. Only
  // what the doubles prove beyond (errors bounded as in compare) is cut.
  Big_vector<std::int64_t> to_y = distances(y, nullptr);
  const double bound_approx = T_ub.get_d(), fastest_weight = *std::min_element(weight_approx_.begin(), weight_approx_.end());
  const auto useless = [&](const Time& t, std::int64_t to_y) {
    if (to_y == far) return true;
    const double lower = t.approx + static_cast<double>(to_y) * fastest_weight;
    return filtered_ && lower * (1 - static_cast<double>(t.err) - 8 * unit) > bound_approx * (1 + 4 * unit);
  };

  // 1. The agents' fronts: labels (u, j, L) with a_j(u) = r_j + L w_j <= T_ub
  // that no agent at least as fast reached no later (docs/math.md §4.3). The
  // agents go fastest first, each by its own Dijkstra in integers, which
  // keeps (u, j) only when a_j(u) is before every label at u so far, and
  // goes no further from a node where it is dominated (so is every node
  // beyond it on its shortest paths). What remains at u is, latest first,
  // in decreasing time and non-increasing speed.
  struct Label {
    std::uint32_t node, agent;
    std::int64_t L;
  };
  internal::Chunked<Label> labels;
  {
    std::vector<std::int64_t> reach(k, -1);  // the largest L with r_j + L w_j <= T_ub
    for (std::size_t j = 0; j < k; ++j) {
      const Rational slack = (T_ub - agents_[j].release) / weight_[j];
      if (slack >= 0) {
        const Integer whole = slack.get_num() / slack.get_den();
        reach[j] = whole < (Integer(1) << 62) ? whole.get_si() : std::int64_t{1} << 62;  // every L < 2^62
      }
    }
    std::vector<std::uint32_t> order(k);
    for (std::uint32_t j = 0; j < k; ++j) order[j] = j;
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t p, std::uint32_t q) { return rank_[p] > rank_[q]; });
    struct Node {  // kept together: one cache line touched per node
      std::int64_t first_L, tentative, to_y;
      std::uint32_t first = none;  // the agent of the earliest label at u so far
      std::uint32_t stamp = none;  // `tentative` is the current agent's when stamp is it
    };
    Big_vector<Node> at(n_);
    for (std::size_t u = 0; u < n_; ++u) at[u].to_y = to_y[u];
    Radix_heap heap;
    const auto beaten = [&](std::uint32_t j, std::int64_t L, const Node& x) {
      return x.first != none && compare(arrival(j, L), arrival(x.first, x.first_L)) >= 0;
    };
    for (std::uint32_t j : order) {
      if (reach[j] < 0) continue;
      const std::uint32_t p = static_cast<std::uint32_t>(agents_[j].start);
      if (beaten(j, 0, at[p]) || useless(arrival(j, 0), at[p].to_y)) continue;
      heap.clear();
      heap.push(0, p);
      at[p].stamp = j;
      at[p].tentative = 0;
      while (!heap.empty()) {
        const auto [L, u] = heap.pop();
        Node& x = at[u];
        if (x.tentative < L || beaten(j, L, x)) continue;  // stale, or dominated
        x.first = j;
        x.first_L = L;
        labels.push_back({u, j, L});
        for (std::size_t i = adj_.first[u]; i < adj_.first[u + 1]; ++i) {
          const std::uint32_t w = adj_.arcs[i].to;
          const std::int64_t Lw = L + adj_.arcs[i].length;
          Node& y = at[w];
          if (Lw > reach[j] || (y.stamp == j && y.tentative <= Lw) || beaten(j, Lw, y) || useless(arrival(j, Lw), y.to_y))
            continue;
          y.stamp = j;
          y.tentative = Lw;
          heap.push(Lw, w);
        }
      }
    }
    if (labels.size() >= none) throw Budget_error("graph: more than 2^32 agent labels");
  }
  r.agent_labels = labels.size();
  // Grouped by node, each group in increasing time (and non-decreasing speed).
  Big_vector<std::size_t> front(n_ + 1, 0);
  for (std::size_t i = 0; i < labels.size(); ++i) ++front[labels[i].node + 1];
  for (std::size_t u = 0; u < n_; ++u) front[u + 1] += front[u];
  Big_vector<Label> fronts(labels.size());
  {
    Big_vector<std::size_t> at(front.begin() + 1, front.end());  // each group filled from its end
    labels.drain([&](const Label& l) { fronts[--at[l.node]] = l; });
  }

  // The first label of u's front of an agent faster than c (speeds do not
  // decrease along a front: a short scan, then a binary search).
  const auto faster_than = [this](std::uint32_t c, std::uint32_t u, const Big_vector<std::size_t>& front,
                                  const Big_vector<Label>& fronts) {
    std::size_t i = front[u];
    const std::size_t end = front[u + 1];
    for (int step = 0; step < 4; ++step, ++i)
      if (i == end || rank_[fronts[i].agent] > rank_[c]) return i;
    return static_cast<std::size_t>(
        std::partition_point(fronts.begin() + static_cast<std::ptrdiff_t>(i), fronts.begin() + static_cast<std::ptrdiff_t>(end),
                             [&](const Label& l) { return rank_[l.agent] <= rank_[c]; }) -
        fronts.begin());
  };

  // 2. The package search over states (u, c) in time order. By the
  // relay-chain lemma (docs/math.md §1) some optimal delivery hands over to
  // strictly faster agents only, so each carrier holds one stretch and picks
  // up at max(E, a_c(u)). A state (u, c') settled earlier with v_c' >= v_c
  // makes (u, c) useless (math.md §4.3, dominance).
  struct State {
    Time t;
    std::uint32_t node, prev, edge, takeover;
  };
  internal::Chunked<State> settled;
  std::vector<std::vector<Graph_takeover>> takeovers;  // offsets unscaled
  const Rational scale_back = weight_[0] * agents_[0].speed;  // 1 / D
  struct Node {
    std::int64_t to_y;
    std::int64_t last_L = 0;  // the state last offered at u, (anchor, carrier, L)
    std::uint32_t last_anchor = none, last_carrier = none;
    std::int32_t best = -1;  // rank of the fastest carrier settled at u
    bool seen = false;
  };
  Big_vector<Node> at(n_);
  for (std::size_t u = 0; u < n_; ++u) at[u].to_y = to_y[u];
  Big_vector<std::int64_t>().swap(to_y);
  // The queue holds keys (approximation, error, slot); the states wait in
  // `pool`, whose slots are reused once popped.
  struct Key {
    double approx;
    float err;
    std::uint32_t slot;
  };
  std::vector<State> pool;
  std::vector<std::uint32_t> free_slots;
  auto later = [&](const Key& p, const Key& q) {
    const int order = filter(p.approx, p.err, q.approx, q.err);
    return order != 0 ? order > 0 : compare(pool[p.slot].t, pool[q.slot].t) > 0;
  };
  std::vector<Key> open;
  // Offers a state unless it is dominated: by a carrier at least as fast
  // settled at its node, or by the state last offered there (same anchor
  // and carrier, no later), which will settle first.
  const auto offer = [&](const State& st) {
    Node& x = at[st.node];
    if (rank_[st.t.carrier] <= x.best || useless(st.t, x.to_y)) return;
    if (x.last_anchor == st.t.anchor && x.last_carrier == st.t.carrier && x.last_L <= st.t.L) return;
    x.last_anchor = st.t.anchor, x.last_carrier = st.t.carrier, x.last_L = st.t.L;
    std::uint32_t slot;
    if (free_slots.empty()) {
      slot = static_cast<std::uint32_t>(pool.size());
      pool.push_back(st);
    } else {
      slot = free_slots.back();
      free_slots.pop_back();
      pool[slot] = st;
    }
    open.push_back({st.t.approx, st.t.err, slot});
    std::push_heap(open.begin(), open.end(), later);
  };
  for (std::size_t i = front[s]; i < front[s + 1]; ++i)  // the package lies at s from time 0
    offer({arrival(fronts[i].agent, fronts[i].L), static_cast<std::uint32_t>(s), none, none, none});
  std::optional<std::uint32_t> goal;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), later);
    const State st = pool[open.back().slot];
    free_slots.push_back(open.back().slot);
    open.pop_back();
    const std::uint32_t u = st.node, c = st.t.carrier;
    Node& x = at[u];
    if (rank_[c] <= x.best) continue;  // dominated
    x.best = rank_[c];
    r.settled += !x.seen;
    x.seen = true;
    const std::uint32_t id = static_cast<std::uint32_t>(settled.size());
    if (settled.size() >= none - 1) throw Budget_error("graph: more than 2^32 package states");
    settled.push_back(st);
    if (u == y) {
      goal = id;
      break;
    }
    // Hand over at u. The agents faster than c are a suffix of u's front
    // (speeds do not decrease along it), in increasing time. The fastest of
    // them already there (a_j(u) <= E) takes the package at E and makes c's
    // own moves useless. Otherwise the first of them takes it when it
    // comes; that state offers the next ones in turn (or one settled before
    // it at u, faster, offers its own).
    std::size_t i = faster_than(c, u, front, fronts);
    if (i < front[u + 1] && compare(arrival(fronts[i].agent, fronts[i].L), st.t) <= 0) {
      while (i + 1 < front[u + 1] && compare(arrival(fronts[i + 1].agent, fronts[i + 1].L), st.t) <= 0) ++i;
      Anchor a;
      a.approx = st.t.approx;
      a.err = st.t.err;
      a.from = st.t.anchor;
      a.carrier = c;
      a.L = st.t.L;
      anchors_.push_back(a);
      offer({time(static_cast<std::uint32_t>(anchors_.size() - 1), fronts[i].agent, 0), u, id, none, none});
      continue;
    }
    if (i < front[u + 1]) offer({arrival(fronts[i].agent, fronts[i].L), u, id, none, none});
    // Carry along each edge (u, w); faster agents arriving at w before the
    // package may walk towards it, meet it head-on and carry it back, each
    // taking over from the slower one. The first of w's front faster than c
    // is the earliest of them.
    for (std::size_t arc = adj_.first[u]; arc < adj_.first[u + 1]; ++arc) {
      const std::uint32_t w = adj_.arcs[arc].to;
      if (rank_[c] <= at[w].best) continue;
      const std::int64_t l = adj_.arcs[arc].length;
      const Time reach = time(st.t.anchor, c, st.t.L + l);
      bool inside = false;
      if (options_.inside_edges) {
        const std::size_t q = faster_than(c, w, front, fronts);
        inside = q < front[w + 1] && compare(arrival(fronts[q].agent, fronts[q].L), reach) < 0;
      }
      if (!inside) {
        offer({reach, w, id, adj_.arcs[arc].edge, none});
        continue;
      }
      // The package moves from u (offset 0) towards w (offset l): at `pos`
      // at time `now`, carried at speed 1/w_carrier (scaled lengths).
      std::vector<Graph_takeover> via;
      Rational pos = 0, now = exact(st.t), len(l);
      std::uint32_t carrier = c;
      for (;;) {
        const Rational speed = 1 / weight_[carrier];
        const Rational reach_w = now + (len - pos) * weight_[carrier];
        std::optional<std::size_t> pick;
        Rational pick_time;
        for (std::size_t q = front[w]; q < front[w + 1]; ++q) {
          const Label& f = fronts[q];
          if (rank_[f.agent] <= rank_[carrier]) continue;
          const Rational aw = exact(arrival(f.agent, f.L));
          if (!(aw < reach_w)) continue;
          // f walks from w towards the package and meets it head-on.
          const Rational vj = 1 / weight_[f.agent];
          Rational meet = (len - pos + now * speed + aw * vj) / (speed + vj);
          if (meet < now) meet = now;
          if (!pick || meet < pick_time || (meet == pick_time && rank_[f.agent] > rank_[fronts[*pick].agent]))
            pick = q, pick_time = meet;
        }
        if (!pick) break;
        pos += (pick_time - now) * speed;
        now = pick_time;
        carrier = fronts[*pick].agent;
        via.push_back({carrier, now, pos * scale_back});
      }
      if (rank_[carrier] <= at[w].best) continue;
      const std::uint32_t at_w = value_anchor(now + (len - pos) * weight_[carrier]);
      takeovers.push_back(std::move(via));
      offer({time(at_w, carrier, 0), w, id, adj_.arcs[arc].edge, static_cast<std::uint32_t>(takeovers.size() - 1)});
    }
  }
  r.package_states = settled.size();
  r.exact_comparisons = exact_comparisons_;
  if (!goal) return r;
  r.reachable = true;
  r.time = exact(settled[*goal].t);
  // The route, from y back to s: one leg per carrier and edge piece.
  std::vector<std::vector<Graph_leg>> per_edge;
  for (std::uint32_t id = *goal; id != none; id = settled[id].prev) {
    const State& st = settled[id];
    if (st.edge == none) continue;  // a handover at a node
    const State& from = settled[st.prev];
    std::vector<Graph_leg> legs;
    internal::append_edge_legs(legs, agents_, from.t.carrier, from.node, st.node, edges_.length(st.edge), exact(from.t),
                               st.takeover == none ? std::vector<Graph_takeover>() : takeovers[st.takeover]);
    per_edge.push_back(std::move(legs));
  }
  for (auto it = per_edge.rbegin(); it != per_edge.rend(); ++it) r.legs.insert(r.legs.end(), it->begin(), it->end());
  internal::chain_from_legs(r);
  return r;
}

}  // namespace

Graph_edges::Graph_edges(const std::vector<Graph_edge>& edges) {
  reserve(edges.size());
  for (const Graph_edge& e : edges) push_back(e);
}

void Graph_edges::reserve(std::size_t n) {
  u_.reserve(n);
  v_.reserve(n);
  if (compact_) scaled_.reserve(n);
}

namespace {
const Integer& compact_limit() {
  static const Integer limit = Integer(1) << 62;
  return limit;
}
}  // namespace

void Graph_edges::push_back(std::size_t u, std::size_t v, std::int64_t length) {
  if (compact_ && den_ == 1 && length < (std::int64_t{1} << 62) && length > -(std::int64_t{1} << 62)) {
    u_.push_back(u);
    v_.push_back(v);
    scaled_.push_back(length);
    return;
  }
  push_back({u, v, Rational(static_cast<long>(length))});
}

void Graph_edges::push_back(const Graph_edge& e) {
  if (compact_) {
    const Integer& den = e.length.get_den();
    if (!mpz_divisible_p(den_.get_mpz_t(), den.get_mpz_t())) {
      // A new denominator: scale every length to the lcm, if all still fit.
      Integer lcm;
      mpz_lcm(lcm.get_mpz_t(), den_.get_mpz_t(), den.get_mpz_t());
      const Integer factor = lcm / den_;
      bool fits = lcm < compact_limit() && factor < compact_limit();
      if (fits) {
        const std::int64_t f = factor.get_si(), bound = (std::int64_t{1} << 62) / f;
        for (std::int64_t x : scaled_) fits = fits && x < bound && x > -bound;
        if (fits) {
          for (std::int64_t& x : scaled_) x *= f;
          den_ = lcm;
        }
      }
      if (!fits) widen();
    }
  }
  if (compact_) {
    const Integer x = e.length.get_num() * (den_ / e.length.get_den());
    if (abs(x) < compact_limit()) {
      u_.push_back(e.u);
      v_.push_back(e.v);
      scaled_.push_back(x.get_si());
      return;
    }
    widen();
  }
  u_.push_back(e.u);
  v_.push_back(e.v);
  rational_.push_back(e.length);
}

void Graph_edges::widen() {
  rational_.reserve(u_.capacity());
  for (std::size_t i = 0; i < scaled_.size(); ++i) {
    Rational q(Integer(static_cast<long>(scaled_[i])), den_);
    q.canonicalize();
    rational_.push_back(std::move(q));
  }
  std::vector<std::int64_t>().swap(scaled_);
  den_ = 1;
  compact_ = false;
}

Rational Graph_edges::length(std::size_t i) const {
  if (!compact_) return rational_[i];
  Rational q(Integer(static_cast<long>(scaled_[i])), den_);
  q.canonicalize();
  return q;
}

Graph_delivery fast_delivery(std::size_t n, const Graph_edges& edges, const std::vector<Graph_agent>& agents,
                             std::size_t s, std::size_t y, const Graph_delivery_options& options) {
  internal::check_graph_input(n, edges, agents, s, y);
  // The engine needs lengths scaled to integers, their sum below 2^62, and
  // indices below 2^32; otherwise the reference engine answers.
  bool fits = edges.compact() && n < none && edges.size() < none / 2 && agents.size() < none;
  std::int64_t total = 0;
  for (std::size_t i = 0; fits && i < edges.size(); ++i) {
    fits = edges.scaled(i) < (std::int64_t{1} << 62) - total;
    total += edges.scaled(i);
  }
  if (!fits) {
    const std::vector<Graph_edge> list(edges.begin(), edges.end());
    return internal::fast_delivery_reference(n, list, agents, s, y, options);
  }
  Engine engine(n, edges, agents, options);
  return engine.run(s, y);
}

Graph_delivery fast_delivery(std::size_t n, const std::vector<Graph_edge>& edges,
                             const std::vector<Graph_agent>& agents, std::size_t s, std::size_t y,
                             const Graph_delivery_options& options) {
  return fast_delivery(n, Graph_edges(edges), agents, s, y, options);
}

}  // namespace ponyx
