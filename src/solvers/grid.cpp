// SPDX-License-Identifier: LGPL-3.0-or-later
// Algorithm 3 on an implicit exact grid (include/ponyx/grid.hpp).
//
// Units. Grid coordinates: S = (0, 0), D = (N, 0), one unit = ε = |SD|/N;
// the grid point (i, j) is S + (i (D - S) + j (D - S)^perp)/N, a rational
// point, and a robot's grid coordinates N <p - S, D - S>/|SD|^2, ... are
// rational too. Time: a tick is ε/M with M = lcm of the speeds' numerators,
// so one unit at speed v_j = p_j/q_j takes c_j = M q_j/p_j ticks, an
// integer; a diagonal (8-neighbour grid) takes c_j √2. Every time in the
// search is A + B √2 ticks with integers A, B (B = 0 on the 4-neighbour
// grid), compared exactly: sign(x + y √2) from the signs of x, y and of
// x^2 - 2 y^2. 64-bit integers (squares in 128) when the largest possible
// time fits, GMP integers otherwise.
#include <ponyx/error.hpp>
#include <ponyx/grid.hpp>

#include "core/interval.hpp"
#include "core/stop.hpp"
#include "solvers/geodesic.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <array>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <unordered_map>

namespace ponyx {
namespace {

using internal::Interval;

__extension__ typedef __int128 int128;  // GCC/Clang; squares of 62-bit values
__extension__ typedef unsigned __int128 uint128;

int sign_sqrt2(std::int64_t x, std::int64_t y) {
  if (x >= 0 && y >= 0) return (x > 0 || y > 0) ? 1 : 0;
  if (x <= 0 && y <= 0) return -1;
  int128 xx = static_cast<int128>(x) * x, yy = 2 * static_cast<int128>(y) * y;
  int s = xx > yy ? 1 : xx < yy ? -1 : 0;
  return x > 0 ? s : -s;
}
Integer to_integer(int128 x);
// 128-bit times: exact signs of same-sign pairs, a long-double filter for
// the rest (|error| <= (|x| + |y| √2) 2^-60 covers the conversions, the
// product and the sum), GMP integers when the filter cannot decide.
int sign_sqrt2(const Integer& x, const Integer& y);
int sign_sqrt2(int128 x, int128 y) {
  if (x >= 0 && y >= 0) return (x > 0 || y > 0) ? 1 : 0;
  if (x <= 0 && y <= 0) return -1;
  const long double r2 = 1.41421356237309504880L;
  long double fx = static_cast<long double>(x), fy = static_cast<long double>(y);
  long double v = fx + fy * r2, bound = (std::fabs(fx) + std::fabs(fy) * r2) * 0x1p-60L;
  if (v > bound) return 1;
  if (v < -bound) return -1;
  return sign_sqrt2(to_integer(x), to_integer(y));
}
int sign_sqrt2(const Integer& x, const Integer& y) {
  int sx = sgn(x), sy = sgn(y);
  if (sx >= 0 && sy >= 0) return (sx > 0 || sy > 0) ? 1 : 0;
  if (sx <= 0 && sy <= 0) return -1;
  Integer xx = x * x, yy = 2 * y * y;
  int s = cmp(xx, yy) > 0 ? 1 : cmp(xx, yy) < 0 ? -1 : 0;
  return sx > 0 ? s : -s;
}

template <class Int>
struct Time {
  Int a = 0, b = 0;  // a + b √2 ticks
  friend Time operator+(const Time& p, const Time& q) { return {Int(p.a + q.a), Int(p.b + q.b)}; }
  friend bool operator<(const Time& p, const Time& q) {
    return p.b == q.b ? p.a < q.a : sign_sqrt2(Int(p.a - q.a), Int(p.b - q.b)) < 0;
  }
  friend bool operator<=(const Time& p, const Time& q) {
    return p.b == q.b ? p.a <= q.a : sign_sqrt2(Int(p.a - q.a), Int(p.b - q.b)) <= 0;
  }
};

static_assert(sizeof(long) == sizeof(std::int64_t), "LP64: GMP's signed long is 64 bits");
Integer to_integer(std::int64_t x) { return Integer(static_cast<long>(x)); }
Integer to_integer(int128 x) {
  bool neg = x < 0;
  uint128 u = neg ? -static_cast<uint128>(x) : static_cast<uint128>(x);
  Integer hi(std::to_string(static_cast<std::uint64_t>(u >> 64))), lo(std::to_string(static_cast<std::uint64_t>(u)));
  Integer r = (hi << 64) + lo;
  return neg ? Integer(-r) : r;
}
Integer to_integer(const Integer& x) { return x; }
template <class Int>
Int from_integer(const Integer& x);
template <>
std::int64_t from_integer<std::int64_t>(const Integer& x) {
  return static_cast<std::int64_t>(x.get_si());  // callers checked the range
}
template <>
Integer from_integer<Integer>(const Integer& x) {
  return x;
}
template <>
int128 from_integer<int128>(const Integer& x) {
  Integer a = abs(x);
  Integer hi = a >> 64, lo = a - (hi << 64);
  int128 r = (static_cast<int128>(std::stoull(hi.get_str())) << 64) + static_cast<int128>(std::stoull(lo.get_str()));
  return sgn(x) < 0 ? -r : r;
}

Integer floor_of(const Rational& q) {
  Integer r;
  mpz_fdiv_q(r.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return r;
}
Integer ceil_of(const Rational& q) {
  Integer r;
  mpz_cdiv_q(r.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return r;
}
// The grid frame of S and D with N units on SD.
struct Frame {
  Point_2 S;
  Rational dx, dy, d2;  // D - S and |SD|^2
  Integer N;
  Point_2 point(const Rational& i, const Rational& j) const {
    return {S.x + (i * dx - j * dy) / N, S.y + (i * dy + j * dx) / N};
  }
  Rational gx(const Point_2& p) const { return N * ((p.x - S.x) * dx + (p.y - S.y) * dy) / d2; }
  Rational gy(const Point_2& p) const { return N * (-(p.x - S.x) * dy + (p.y - S.y) * dx) / d2; }
};

struct Node {
  std::int64_t i, j;
};

// The (integer) grid distance in units: L1 (4-neighbour) or octile (8):
// (straight units, diagonal units).
std::pair<std::int64_t, std::int64_t> grid_distance(Node p, Node q, int neighbours) {
  std::int64_t di = p.i > q.i ? p.i - q.i : q.i - p.i, dj = p.j > q.j ? p.j - q.j : q.j - p.j;
  if (neighbours == 4) return {di + dj, 0};
  std::int64_t lo = std::min(di, dj), hi = std::max(di, dj);
  return {hi - lo, lo};
}

struct Robot_data {
  std::size_t index;  // into instance.robots
  Node vertex;        // after the snap
  Rational gx, gy;    // grid coordinates of the start
  Rational sigma;     // snap length (units, axis-parallel)
  bool y_first = false;  // the snap moves along y first (among obstacles), else along x
  Integer c, R;       // ticks per unit; release tick
  int rank;           // speed rank (equal speeds, equal rank)
};

// Vertex -> first label: open addressing with linear probing (keys are
// vertex numbers + 1, 0 is empty); memory proportional to the vertices the
// search touches.
class Vertex_map {
 public:
  Vertex_map() : keys_(1 << 12, 0), values_(1 << 12, 0) {}
  // The slot of `key`, inserted with `fill` when new; `fresh` tells which.
  std::uint32_t& find(std::uint64_t key, std::uint32_t fill, bool& fresh) {
    if (2 * (size_ + 1) > keys_.size()) grow();
    std::size_t mask = keys_.size() - 1, h = hash(key) & mask;
    while (keys_[h] != 0 && keys_[h] != key + 1) h = (h + 1) & mask;
    fresh = keys_[h] == 0;
    if (fresh) {
      keys_[h] = key + 1;
      values_[h] = fill;
      ++size_;
    }
    return values_[h];
  }

 private:
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  void grow() {
    std::vector<std::uint64_t> keys(keys_.size() * 2, 0);
    std::vector<std::uint32_t> values(keys.size(), 0);
    std::size_t mask = keys.size() - 1;
    for (std::size_t i = 0; i < keys_.size(); ++i)
      if (keys_[i] != 0) {
        std::size_t h = hash(keys_[i] - 1) & mask;
        while (keys[h] != 0) h = (h + 1) & mask;
        keys[h] = keys_[i];
        values[h] = values_[i];
      }
    keys_.swap(keys);
    values_.swap(values);
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> values_;
  std::size_t size_ = 0;
};

// ---- obstacles on the grid (docs/math.md §4.2, "Obstacles") ---------------

// Units on the grid: straight and diagonal steps, compared exactly.
struct Units {
  std::int64_t straight = 0, diagonal = 0;
  friend bool operator<(const Units& p, const Units& q) {
    return p.diagonal == q.diagonal ? p.straight < q.straight
                                    : sign_sqrt2(p.straight - q.straight, p.diagonal - q.diagonal) < 0;
  }
};

// The obstacles in grid coordinates (a similarity of the plane: the exact
// predicates decide the same), grouped into worlds: the obstacles a robot
// cannot pass. A grid edge is usable by a robot when the closed segment
// avoids the interior of the union of its world's obstacles (exact, cached);
// each robot's walks are shortest paths on the usable edges (a Dijkstra from
// its vertex, grown as far as the search asks).
class Grid_obstacles {
 public:
  Grid_obstacles(const Instance& in, const Frame& f, int neighbours) : neighbours_(neighbours) {
    std::vector<std::vector<Point_2>> mapped;
    for (const Obstacle& o : in.obstacles) {
      std::vector<Point_2> poly;
      for (const Point_2& p : o.polygon) poly.push_back({f.gx(p), f.gy(p)});
      Rational x0 = poly[0].x, x1 = x0, y0 = poly[0].y, y1 = y0;
      for (const Point_2& p : poly)
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
      const Integer lim("1000000000000");
      const Integer b[4] = {floor_of(x0), ceil_of(x1), floor_of(y0), ceil_of(y1)};
      for (const Integer& v : b)
        if (abs(v) > lim) throw Input_error("grid: obstacle '" + o.id + "' lies too far from S and D for this spacing");
      boxes_.push_back({from_integer<std::int64_t>(b[0]), from_integer<std::int64_t>(b[1]),
                        from_integer<std::int64_t>(b[2]), from_integer<std::int64_t>(b[3])});
      mapped.push_back(std::move(poly));
    }
    for (const Robot& r : in.robots) {
      std::vector<char> forbidden;
      for (const Obstacle& o : in.obstacles)
        forbidden.push_back(!internal::passes(r, o.kind));
      std::size_t w = 0;
      while (w < worlds_.size() && worlds_[w].forbidden != forbidden) ++w;
      if (w == worlds_.size()) {
        World world;
        world.forbidden = forbidden;
        for (std::size_t o = 0; o < mapped.size(); ++o)
          if (forbidden[o]) world.obstacles.push_back(o);
        worlds_.push_back(std::move(world));
      }
      robot_world_.push_back(static_cast<std::uint32_t>(w));
    }
    polygons_ = std::move(mapped);
  }
  std::uint32_t world_of(std::size_t robot) const { return robot_world_[robot]; }
  /// Whether world a's obstacles are among world b's (a passes all b passes).
  bool within(std::uint32_t a, std::uint32_t b) const {
    for (std::size_t o = 0; o < polygons_.size(); ++o)
      if (worlds_[a].forbidden[o] && !worlds_[b].forbidden[o]) return false;
    return true;
  }
  /// The integer box of every obstacle, to widen the search's box.
  const std::vector<std::array<std::int64_t, 4>>& boxes() const { return boxes_; }

  /// Whether the closed segment ab (grid coordinates) avoids world w's
  /// forbidden set.
  bool segment_free(std::uint32_t w, const Point_2& a, const Point_2& b) const {
    std::vector<std::vector<Point_2>> near;
    for (std::size_t o : worlds_[w].obstacles) {
      const auto& bx = boxes_[o];
      // strictly apart from the obstacle's integer box: no contact at all
      if (std::max(a.x, b.x) < bx[0] || std::min(a.x, b.x) > bx[1] || std::max(a.y, b.y) < bx[2] ||
          std::min(a.y, b.y) > bx[3])
        continue;
      near.push_back(polygons_[o]);
    }
    return near.empty() || internal::visible_among(near, a, b);
  }
  /// Whether the grid edge from u to its neighbour v is usable in world w.
  bool edge_free(std::uint32_t w, Node u, Node v) {
    if (worlds_[w].obstacles.empty()) return true;
    const std::int64_t x0 = std::min(u.i, v.i), x1 = std::max(u.i, v.i), y0 = std::min(u.j, v.j), y1 = std::max(u.j, v.j);
    bool near = false;
    for (std::size_t o : worlds_[w].obstacles) {
      const auto& bx = boxes_[o];
      near = near || !(x1 < bx[0] || x0 > bx[1] || y1 < bx[2] || y0 > bx[3]);
    }
    if (!near) return true;
    const bool ordered = Less{}(u, v);
    const Edge_key k{w, ordered ? u : v, ordered ? v : u};
    const auto it = cache_.find(k);
    if (it != cache_.end()) return it->second;
    const bool free = segment_free(w, {Rational(u.i), Rational(u.j)}, {Rational(v.i), Rational(v.j)});
    cache_.emplace(k, free);
    return free;
  }

  /// Robot walks: the grid distance from `source` to `at` in world w
  /// (nullopt: unreachable within the box), and the vertex before `at` on a
  /// shortest path. Each (world, source) keeps its Dijkstra, grown on demand;
  /// `settled_total` counts the vertices settled in all (the budget).
  std::optional<Units> distance(std::uint32_t w, Node source, Node at) {
    Field& f = field(w, source);
    const std::uint64_t k = key(at);
    for (;;) {
      const auto it = f.done.find(k);
      if (it != f.done.end()) return it->second.first;
      if (f.open.empty()) return std::nullopt;
      settle(f, w);
    }
  }
  Node before(std::uint32_t w, Node source, Node at) { return field(w, source).done.at(key(at)).second; }
  void set_box(Node lo, Node hi, std::size_t budget) { lo_ = lo, hi_ = hi, budget_ = budget; }
  std::size_t settled_total = 0;

 private:
  struct Less {
    bool operator()(Node a, Node b) const { return a.i != b.i ? a.i < b.i : a.j < b.j; }
  };
  struct Edge_key {
    std::uint32_t w;
    Node a, b;
    bool operator<(const Edge_key& o) const {
      if (w != o.w) return w < o.w;
      if (a.i != o.a.i || a.j != o.a.j) return Less{}(a, o.a);
      return Less{}(b, o.b);
    }
  };
  std::uint64_t key(Node n) const {
    return static_cast<std::uint64_t>(n.i - lo_.i) * static_cast<std::uint64_t>(hi_.j - lo_.j + 1) +
           static_cast<std::uint64_t>(n.j - lo_.j);
  }
  struct Entry {  // a tentative distance in the queue (stale ones are skipped)
    Units d;
    Node at;
  };
  struct Later {
    bool operator()(const Entry& p, const Entry& q) const { return q.d < p.d; }
  };
  struct Field {
    std::unordered_map<std::uint64_t, std::pair<Units, Node>> done, reached;  // distance, predecessor
    std::priority_queue<Entry, std::vector<Entry>, Later> open;
  };
  Field& field(std::uint32_t w, Node source) {
    auto [it, fresh] = fields_.try_emplace({w, key(source)});
    if (fresh) {
      it->second.reached[key(source)] = {Units{}, source};
      it->second.open.push({Units{}, source});
    }
    return it->second;
  }
  void settle(Field& f, std::uint32_t w) {
    const Entry e = f.open.top();
    f.open.pop();
    const std::uint64_t ku = key(e.at);
    if (f.done.count(ku)) return;
    const auto& best = f.reached.at(ku);
    if (best.first < e.d) return;  // stale
    f.done.emplace(ku, best);
    if (++settled_total > budget_)
      throw Budget_error("grid: the robots' walks around the obstacles need more than --max-nodes=" +
                         std::to_string(budget_) + " grid vertices; raise --max-nodes or --epsilon");
    const Node u = e.at;
    const Units d = e.d;
    static const int di[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    for (int s = 0; s < neighbours_; ++s) {
      const Node v{u.i + di[s], u.j + dj[s]};
      if (v.i < lo_.i || v.i > hi_.i || v.j < lo_.j || v.j > hi_.j) continue;
      const std::uint64_t kv = key(v);
      if (f.done.count(kv) || !edge_free(w, u, v)) continue;
      const Units dv{d.straight + (s < 4), d.diagonal + (s >= 4)};
      const auto r = f.reached.find(kv);
      if (r != f.reached.end() && !(dv < r->second.first)) continue;
      f.reached[kv] = {dv, u};
      f.open.push({dv, v});
    }
  }
  struct World {
    std::vector<char> forbidden;       // per obstacle
    std::vector<std::size_t> obstacles;  // the forbidden ones
  };
  int neighbours_;
  std::vector<std::vector<Point_2>> polygons_;
  std::vector<std::array<std::int64_t, 4>> boxes_;  // x0, x1, y0, y1 (integers around each obstacle)
  std::vector<World> worlds_;
  std::vector<std::uint32_t> robot_world_;
  std::map<Edge_key, bool> cache_;
  std::map<std::pair<std::uint32_t, std::uint64_t>, Field> fields_;  // by world and source vertex
  Node lo_{0, 0}, hi_{0, 0};
  std::size_t budget_ = 0;
};

template <class Int>
class Search {
 public:
  struct Label {
    Time<Int> t;
    Node at;
    std::uint32_t carrier;  // index into robots
    std::uint32_t pred;     // label index, or kNone
    std::uint32_t next;     // next label at the same vertex
    bool dead = false, settled = false;
  };
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  // words: the size of the times' integers in 64-bit words (1 for the
  // 64-bit path), the weight of one operation in the work budget.
  Search(const std::vector<Robot_data>& robots, Node box_lo, Node box_hi, std::int64_t N,
         const Grid_options& o, Grid_stats& stats, std::size_t words,
         std::chrono::steady_clock::time_point deadline, const std::atomic<bool>* cancel,
         Grid_obstacles* obstacles)
      : robots_(robots), lo_(box_lo), hi_(box_hi), N_(N), o_(o), stats_(stats), words_(words),
        deadline_(deadline), cancel_(cancel), obs_(obstacles) {
    for (const Robot_data& r : robots) {
      c_.push_back(from_integer<Int>(r.c));
      R_.push_back(from_integer<Int>(r.R));
      world_.push_back(obs_ ? obs_->world_of(r.index) : 0);
    }
    if (obs_) {  // covers_[w][q]: world w's obstacles are among those of every robot of rank q
      int ranks = 0;
      for (const Robot_data& r : robots) ranks = std::max(ranks, r.rank + 1);
      std::uint32_t worlds = 0;
      for (std::uint32_t w : world_) worlds = std::max(worlds, w + 1);
      covers_.assign(worlds, std::vector<char>(ranks, 1));
      for (std::uint32_t w = 0; w < worlds; ++w)
        for (std::size_t r = 0; r < robots.size(); ++r)
          if (!obs_->within(w, world_[r])) covers_[w][robots[r].rank] = 0;
    }
    c_min_ = *std::min_element(c_.begin(), c_.end());
    // A robot r carries only labels at times t >= a_r(u) (u its vertex), and
    // the package then needs >= c_min d(u, D) ticks: every delivery through r
    // takes >= R_r + c_min d(v_r, D) (triangle inequality of the grid
    // metric). One robot alone from S to D is a grid delivery: r is left out
    // when that bound exceeds the best lone delivery (it cannot be on an
    // optimal path, nor can any label it would dominate).
    const Node D{N_, 0};
    Time<Int> lone;
    for (std::uint32_t r = 0; r < robots_.size(); ++r) {
      auto [straight, diagonal] = grid_distance({0, 0}, D, o_.neighbours);
      const Time<Int> t = arrival(r, {0, 0}) + Time<Int>{Int(c_[r] * Int(straight)), Int(c_[r] * Int(diagonal))};
      if (r == 0 || t < lone) lone = t;
    }
    useful_.assign(robots_.size(), true);
    for (std::uint32_t r = 0; r < robots_.size(); ++r) {
      auto [straight, diagonal] = grid_distance(robots_[r].vertex, D, o_.neighbours);
      const Time<Int> bound{Int(R_[r] + c_min_ * Int(straight)), Int(c_min_ * Int(diagonal))};
      if (o_.leave_out_robots && !obs_ && lone < bound) {  // among obstacles the lone delivery is no grid path
        useful_[r] = false;
        ++stats_.robots_left_out;
      }
    }
    std::vector<std::uint32_t> order;
    for (std::uint32_t r = 0; r < robots_.size(); ++r)
      if (useful_[r]) order.push_back(r);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return robots_[a].rank > robots_[b].rank; });
    fastest_first_.reserve(order.size());
    for (std::uint32_t r : order) fastest_first_.push_back({robots_[r].vertex, c_[r], R_[r], robots_[r].rank, r});
  }

  // Returns the goal label (at D) or kNone.
  std::uint32_t run() {
    using Entry = std::pair<Time<Int>, std::uint32_t>;  // priority, label
    auto later = [](const Entry& p, const Entry& q) { return q.first < p.first; };
    std::priority_queue<Entry, std::vector<Entry>, decltype(later)> open(later);
    for (std::uint32_t r = 0; r < robots_.size(); ++r)
      if (useful_[r])
        if (const std::optional<Time<Int>> a = reach(r, {0, 0})) offer({0, 0}, r, *a, kNone, open);
    const int steps = o_.neighbours;
    static const int di[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    while (!open.empty()) {
      std::uint32_t l = open.top().second;
      open.pop();
      if (pool_[l].dead || pool_[l].settled) continue;
      pool_[l].settled = true;
      if (++stats_.labels_settled % 256 == 0) internal::check_stop(deadline_, cancel_);
      const Label cur = pool_[l];
      if (cur.at.i == N_ && cur.at.j == 0) return l;
      // Hand over to a faster robot r. Waiting at u for r (a_r(u) > t) is
      // needed only when the carrier, one step towards r along r's shortest
      // path into u (a vertex m with a_r(m) = a_r(u) - l c_r), would get
      // there after r: a_r(u) < t + l (c + c_r), l <= √2. Otherwise the
      // handover at m, then r's step to u, reaches the same label (u, r,
      // a_r(u)) or a dominating one, so this label is left out.
      // Robots are tried fastest first, down to the first one already at u
      // (a_r(u) <= t): its label (u, r, t) dominates every slower robot's
      // (they are at u no earlier than t), which offer() would refuse.
      // The offers are made in robot order, as a scan of every robot would.
      handover_.clear();
      const std::size_t checks_before = stats_.handover_checks;
      const int carrier_rank = robots_[cur.carrier].rank;
      // Among obstacles every faster robot that can reach u is offered (the
      // two rules above rest on straight grid distances and on faster robots
      // passing what slower ones pass); offer() keeps the Pareto front.
      if (obs_) {
        for (const Candidate& x : fastest_first_) {
          if (x.rank <= carrier_rank) break;
          ++stats_.handover_checks;
          const std::optional<Time<Int>> a = reach(x.robot, cur.at);
          if (a) handover_.push_back({x.robot, cur.t < *a ? *a : cur.t});
        }
      } else {
        for (const Candidate& x : fastest_first_) {
          if (x.rank <= carrier_rank) break;
          ++stats_.handover_checks;
          auto [straight, diagonal] = grid_distance(x.vertex, cur.at, o_.neighbours);
          Time<Int> a{Int(x.R + x.c * Int(straight)), Int(x.c * Int(diagonal))};  // arrival(r, u)
          if (cur.t < a) {
            if (!(cur.at.i == x.vertex.i && cur.at.j == x.vertex.j)) {
              Int both = Int(c_[cur.carrier] + x.c);
              Time<Int> reach = steps == 4 ? Time<Int>{both, 0} : Time<Int>{0, both};
              if (!(a < cur.t + reach)) continue;
            }
            handover_.push_back({x.robot, a});
          } else {
            handover_.push_back({x.robot, cur.t});
            break;
          }
        }
      }
      std::sort(handover_.begin(), handover_.end(),
                [](const auto& p, const auto& q) { return p.first < q.first; });
      for (const auto& [r, t] : handover_) offer(cur.at, r, t, l, open);
      charge(checks_before);
      for (int s = 0; s < steps; ++s) {
        Node w{cur.at.i + di[s], cur.at.j + dj[s]};
        if (obs_ && (w.i < lo_.i || w.i > hi_.i || w.j < lo_.j || w.j > hi_.j ||
                     !obs_->edge_free(world_[cur.carrier], cur.at, w)))
          continue;
        Time<Int> step = s < 4 ? Time<Int>{c_[cur.carrier], 0} : Time<Int>{0, c_[cur.carrier]};
        offer(w, cur.carrier, cur.t + step, l, open);
      }
    }
    return kNone;
  }

  const Label& label(std::uint32_t l) const { return pool_[l]; }

  // The budgets --max-nodes K sets, whatever the fleet's size and the
  // speeds' common tick: K vertices; 40 K operations on times (a label's
  // handover checks, offers and steps), each weighted 1 + words/8 (GMP's
  // cost grows slower than the length); 200 K bytes of labels.
  static constexpr std::size_t work_per_node = 40, bytes_per_node = 200;
  Time<Int> arrival(std::uint32_t r, Node at) const {
    auto [straight, diagonal] = grid_distance(robots_[r].vertex, at, o_.neighbours);
    return {Int(R_[r] + c_[r] * Int(straight)), Int(c_[r] * Int(diagonal))};
  }
  /// Robot r's earliest arrival at `at`: its release plus its walk (among
  /// obstacles the walk's shortest path on its usable edges; nullopt where
  /// there is none).
  std::optional<Time<Int>> reach(std::uint32_t r, Node at) const {
    if (!obs_) return arrival(r, at);
    const std::optional<Units> d = obs_->distance(world_[r], robots_[r].vertex, at);
    if (!d) return std::nullopt;
    return Time<Int>{Int(R_[r] + c_[r] * Int(d->straight)), Int(c_[r] * Int(d->diagonal))};
  }
  /// The vertex before `at` on robot r's walk (obstacles only).
  Node before(std::uint32_t r, Node at) const { return obs_->before(world_[r], robots_[r].vertex, at); }
  bool obstacles() const { return obs_ != nullptr; }

 private:
  Time<Int> priority(std::uint32_t l) const {
    const Label& x = pool_[l];
    if (!o_.goal_directed) return x.t;
    auto [straight, diagonal] = grid_distance(x.at, {N_, 0}, o_.neighbours);
    return x.t + Time<Int>{Int(c_min_ * Int(straight)), Int(c_min_ * Int(diagonal))};
  }
  std::uint64_t key(Node n) const {
    return static_cast<std::uint64_t>(n.i - lo_.i) * static_cast<std::uint64_t>(hi_.j - lo_.j + 1) +
           static_cast<std::uint64_t>(n.j - lo_.j);
  }
  void charge(std::size_t checks_before) {
    const std::size_t ops = 1 + o_.neighbours + handover_.size() + (stats_.handover_checks - checks_before);
    stats_.work += ops * (8 + words_);  // in eighths
    if (stats_.work / (8 * work_per_node) > o_.max_nodes)
      throw Budget_error("grid: the search needs more work than --max-nodes=" + std::to_string(o_.max_nodes) +
                         " allows (" + std::to_string(work_per_node) + " operations per vertex; " +
                         std::to_string(robots_.size()) + " robots, times of " + std::to_string(words_) +
                         " 64-bit words); raise --max-nodes or --epsilon");
  }
  template <class Queue>
  void offer(Node at, std::uint32_t carrier, const Time<Int>& t, std::uint32_t pred, Queue& open) {
    if (at.i < lo_.i || at.i > hi_.i || at.j < lo_.j || at.j > hi_.j) return;
    bool fresh = false;
    std::uint32_t& head = head_.find(key(at), kNone, fresh);
    if (fresh && ++stats_.nodes_labelled > o_.max_nodes)
      throw Budget_error("grid: the search needs more than --max-nodes=" + std::to_string(o_.max_nodes) +
                        " grid vertices (N = " + std::to_string(N_) +
                        "); raise --max-nodes or --epsilon");
    const int rank = robots_[carrier].rank;
    // Pareto front per vertex: a label is dominated by one at least as
    // fast that is there no later.
    for (std::uint32_t x = head; x != kNone; x = pool_[x].next) {
      Label& other = pool_[x];
      if (other.dead) continue;
      if (robots_[other.carrier].rank >= rank && other.t <= t && follows(other.carrier, carrier)) return;
      if (!other.settled && robots_[other.carrier].rank <= rank && t <= other.t && follows(carrier, other.carrier))
        other.dead = true;
    }
    if (pool_.size() >= kNone - 1) throw Input_error("grid: too many labels");
    // A label's bytes: its own, and its times' digits on the heap (GMP).
    const std::size_t bytes = sizeof(Label) + (words_ > 2 ? 16 * words_ : 0);
    if ((pool_.size() + 1) * bytes / bytes_per_node > o_.max_nodes)
      throw Budget_error("grid: the search needs more memory than --max-nodes=" + std::to_string(o_.max_nodes) +
                         " allows (" + std::to_string(bytes_per_node) + " bytes per vertex; labels of " +
                         std::to_string(bytes) + " bytes); raise --max-nodes or --epsilon");
    pool_.push_back({t, at, carrier, pred, head});
    head = static_cast<std::uint32_t>(pool_.size() - 1);
    open.push({priority(head), head});
  }

  // Whether carrier a (no slower than b) can do whatever b's label can:
  // carry along any route b's continuation takes, whose carriers are b and
  // robots faster than b, so a passes what b passes and what every robot of
  // rank rank_b + 1 .. rank_a passes (always without obstacles).
  bool follows(std::uint32_t a, std::uint32_t b) const {
    if (!obs_) return true;
    if (a != b && !obs_->within(world_[a], world_[b])) return false;
    for (int q = robots_[b].rank + 1; q <= robots_[a].rank; ++q)
      if (!covers_[world_[a]][q]) return false;
    return true;
  }

  const std::vector<Robot_data>& robots_;
  Node lo_, hi_;
  std::int64_t N_;
  const Grid_options& o_;
  Grid_stats& stats_;
  std::vector<Int> c_, R_;
  Int c_min_;
  std::size_t words_;
  std::chrono::steady_clock::time_point deadline_;
  const std::atomic<bool>* cancel_;
  Grid_obstacles* obs_;                      // null: no obstacles
  std::vector<std::uint32_t> world_;         // per robot (obstacles)
  std::vector<std::vector<char>> covers_;    // per world, per rank (obstacles)
  struct Candidate {  // a robot's data for the handover scan, contiguous
    Node vertex;
    Int c, R;
    int rank;
    std::uint32_t robot;
  };
  std::vector<Candidate> fastest_first_;                        // by rank, descending
  std::vector<bool> useful_;                                    // not left out
  std::vector<std::pair<std::uint32_t, Time<Int>>> handover_;  // one label's offers
  // Labels in blocks of 2^16: growing never moves (or copies) them.
  struct Pool {
    std::vector<std::unique_ptr<Label[]>> blocks;
    std::size_t n = 0;
    Label& operator[](std::uint32_t i) { return blocks[i >> 16][i & 0xffff]; }
    const Label& operator[](std::uint32_t i) const { return blocks[i >> 16][i & 0xffff]; }
    std::size_t size() const { return n; }
    void push_back(const Label& l) {
      if ((n & 0xffff) == 0) blocks.emplace_back(new Label[1 << 16]);
      (*this)[static_cast<std::uint32_t>(n++)] = l;
    }
  } pool_;
  Vertex_map head_;
};

// Real time of A + B√2 ticks (plus a rational number of ticks q):
// (A + B √2 + q) ε / M with ε = |SD| / N.
Certified_number real_time(const Integer& A, const Integer& B, const Rational& q, const Frame& f,
                           const Integer& M, int bits) {
  const mpfr_prec_t p = bits + 64;
  Interval sqrt2 = sqrt_nonneg(Interval(Rational(2), p));
  Interval ticks = Interval(Rational(A) + q, p) + Interval(Rational(B), p) * sqrt2;
  Interval t = ticks * sqrt_nonneg(Interval(f.d2, p)) / Interval(Rational(M * f.N), p);
  if (B == 0 && q == 0 && A == 0) return Certified_number::from_rational(0);
  return Certified_number::from_bounds(t.lower(), t.upper(), bits);
}

template <class Int>
Result run_grid(const Instance& in, const Solve_options& so, const Grid_options& o, Grid_stats& stats,
                const Frame& f, std::vector<Robot_data>& robots, Node lo, Node hi, const Integer& M,
                std::size_t words, Grid_obstacles* obstacles) {
  const std::int64_t N = from_integer<std::int64_t>(f.N);
  Search<Int> search(robots, lo, hi, N, o, stats, words, so.deadline, so.cancel, obstacles);
  std::uint32_t goal = search.run();
  if (goal == Search<Int>::kNone) {
    if (!obstacles) throw Internal_error("grid: D not reached");
    throw Input_error("grid: no grid delivery reaches D around the obstacles (a passage narrower than the "
                      "spacing |SD|/" + f.N.get_str() + "? lower --epsilon, or use --method exact)");
  }
  // The labels from S to D.
  std::vector<std::uint32_t> path;
  for (std::uint32_t l = goal; l != Search<Int>::kNone; l = search.label(l).pred) path.push_back(l);
  std::reverse(path.begin(), path.end());

  Result r;
  r.method = "grid";
  r.certified = false;
  r.case_label = "grid-" + std::to_string(o.neighbours);
  auto time_of = [&](const Time<Int>& t, const Rational& extra = 0) {
    return real_time(to_integer(t.a), to_integer(t.b), extra, f, M, so.bits);
  };
  auto vertex_point = [&](Node n) { return f.point(Rational(to_integer(n.i)), Rational(to_integer(n.j))); };
  // Each carrier's trajectory: start -> corner -> vertex (snap), walk the
  // grid to the pick-up vertex, then carry along the package's route.
  struct Stretch {
    std::uint32_t carrier;
    std::vector<std::uint32_t> labels;  // consecutive labels carried by it
  };
  std::vector<Stretch> stretches;
  for (std::uint32_t l : path) {
    const auto& x = search.label(l);
    if (stretches.empty() || stretches.back().carrier != x.carrier) stretches.push_back({x.carrier, {}});
    stretches.back().labels.push_back(l);
  }
  for (std::size_t s = 0; s < stretches.size(); ++s) {
    const Stretch& st = stretches[s];
    const Robot_data& rd = robots[st.carrier];
    const Robot& robot = in.robots[rd.index];
    r.chain.push_back(robot.id);
    if (s > 0) {
      const auto& first = search.label(st.labels.front());
      Handover h;
      h.from = in.robots[robots[stretches[s - 1].carrier].index].id;
      h.to = robot.id;
      h.time = time_of(first.t);
      Point_2 p = vertex_point(first.at);
      h.x = Certified_number::from_rational(p.x);
      h.y = Certified_number::from_rational(p.y);
      r.handovers.push_back(h);
    }
    Trajectory tr;
    tr.robot = robot.id;
    tr.waypoints.push_back({robot.position, Certified_number::from_rational(0)});
    Rational cx = Rational(to_integer(rd.vertex.i)), cy = Rational(to_integer(rd.vertex.j));
    Rational ticks_corner = Rational(rd.y_first ? abs(rd.gy - cy) : abs(rd.gx - cx)) * Rational(rd.c);
    tr.waypoints.push_back(
        {rd.y_first ? f.point(rd.gx, cy) : f.point(cx, rd.gy), real_time(0, 0, ticks_corner, f, M, so.bits)});
    tr.waypoints.push_back({vertex_point(rd.vertex), real_time(0, 0, rd.sigma * Rational(rd.c), f, M, so.bits)});
    // Walk to the pick-up vertex: diagonal steps first (8-neighbour), then
    // straight; the robot leaves its vertex at its release tick R.
    Node from = rd.vertex, to = search.label(st.labels.front()).at;
    tr.waypoints.push_back({vertex_point(from), real_time(rd.R, 0, 0, f, M, so.bits)});
    if (search.obstacles() && (from.i != to.i || from.j != to.j)) {
      // its shortest walk around the obstacles, at its turns
      std::vector<Node> walk{to};
      while (walk.back().i != from.i || walk.back().j != from.j) walk.push_back(search.before(st.carrier, walk.back()));
      std::reverse(walk.begin(), walk.end());
      for (std::size_t k = 1; k < walk.size(); ++k) {
        if (k + 1 < walk.size() && walk[k].i - walk[k - 1].i == walk[k + 1].i - walk[k].i &&
            walk[k].j - walk[k - 1].j == walk[k + 1].j - walk[k].j)
          continue;
        tr.waypoints.push_back({vertex_point(walk[k]), time_of(*search.reach(st.carrier, walk[k]))});
      }
    } else if (from.i != to.i || from.j != to.j) {
      std::int64_t di = to.i - from.i, dj = to.j - from.j;
      Node corner = from;
      if (o.neighbours == 8) {
        std::int64_t d = std::min(di < 0 ? -di : di, dj < 0 ? -dj : dj);
        corner = {from.i + (di < 0 ? -d : d), from.j + (dj < 0 ? -d : d)};
      } else {
        corner = {to.i, from.j};
      }
      if ((corner.i != from.i || corner.j != from.j) && (corner.i != to.i || corner.j != to.j))
        tr.waypoints.push_back({vertex_point(corner), time_of(search.arrival(st.carrier, corner))});
      tr.waypoints.push_back({vertex_point(to), time_of(search.arrival(st.carrier, to))});
    }
    // Carry: consecutive labels of a stretch are unit steps without waiting
    // (uniform motion), so only the turns are kept.
    for (std::size_t k = 0; k < st.labels.size(); ++k) {
      const auto& x = search.label(st.labels[k]);
      if (k > 0 && k + 1 < st.labels.size()) {
        const auto& p = search.label(st.labels[k - 1]).at;
        const auto& q = search.label(st.labels[k + 1]).at;
        if (x.at.i - p.i == q.i - x.at.i && x.at.j - p.j == q.j - x.at.j) continue;
      }
      tr.waypoints.push_back({vertex_point(x.at), time_of(x.t)});
    }
    if (s + 1 < stretches.size()) {  // it hands over at the next stretch's first vertex
      const auto& nx = search.label(stretches[s + 1].labels.front());
      tr.waypoints.push_back({vertex_point(nx.at), time_of(nx.t)});
    }
    // Drop exact repetitions (a zero-length snap or walk).
    std::vector<Waypoint> kept;
    for (const Waypoint& w : tr.waypoints)
      if (kept.empty() || !(kept.back().point == w.point && kept.back().time.lower == w.time.lower &&
                            kept.back().time.upper == w.time.upper))
        kept.push_back(w);
    tr.waypoints = std::move(kept);
    r.trajectories.push_back(std::move(tr));
  }
  const auto& g = search.label(goal);
  r.delivery_time = time_of(g.t);
  const Integer A = to_integer(g.t.a), B = to_integer(g.t.b);
  r.notes.push_back("achieved time exactly (" + A.get_str() + " + " + B.get_str() + " sqrt 2) |SD| / " +
                    Integer(M * f.N).get_str() + ", |SD|^2 = " + to_exact_string(f.d2));
  r.notes.push_back("grid N = " + f.N.get_str() + " units on SD, spacing |SD|/N");
  return r;
}

}  // namespace

Result solve_grid(const Instance& in, const Solve_options& so, Grid_stats* stats_out) {
  if (in.has_point_sets() || in.has_regions()) require_single_endpoints(in, "grid");
  const Grid_options& o = so.grid;
  if (in.robots.empty()) throw Input_error("robots: at least one robot is required");
  if (o.neighbours != 4 && o.neighbours != 8) throw Input_error("--neighbours: must be 4 or 8");
  if (!(o.epsilon_prime > 0)) throw Input_error("--epsilon: must be positive");
  if (o.max_nodes == 0) throw Input_error("--max-nodes: must be positive");
  Grid_stats stats;
  if (in.source == in.destination) {
    Result r;
    r.method = "grid";
    r.certified = false;
    r.guarantee = Guarantee::approximation;
    r.case_label = "source-is-destination";
    r.delivery_time = Certified_number::from_rational(0);
    if (stats_out) *stats_out = stats;
    return r;
  }
  Frame f;
  f.S = in.source;
  f.dx = in.destination.x - in.source.x;
  f.dy = in.destination.y - in.source.y;
  f.d2 = f.dx * f.dx + f.dy * f.dy;
  Rational vmin = in.robots[0].speed;
  for (const Robot& r : in.robots) vmin = std::min(vmin, r.speed);
  // N = ceil(n |SD| / (ε' v_min)) = the least integer whose square is >= x^2.
  const Rational x2 = Rational(in.robots.size() * in.robots.size()) * f.d2 / (o.epsilon_prime * o.epsilon_prime * vmin * vmin);
  Integer N;
  mpz_sqrt(N.get_mpz_t(), floor_of(x2).get_mpz_t());
  while (Rational(N * N) < x2) ++N;
  if (N == 0) N = 1;
  if (N > Integer("1000000000000")) {
    const std::string digits = N.get_str();  // a short line: N may have thousands of digits
    const std::string shown = digits.size() <= 20 ? digits
                                                  : digits.substr(0, 1) + "." + digits.substr(1, 3) + "e" +
                                                        std::to_string(digits.size() - 1);
    throw Input_error("grid: N = " + shown + " units on SD is too fine (at most 10^12); raise --epsilon");
  }
  f.N = N;
  stats.N = N;

  // Speeds p/q: M = lcm of the p, c_j = M q_j / p_j ticks per unit.
  Integer M = 1;
  // Every time of the search is an integer of ticks 1/M: a fleet of many
  // distinct speeds makes them long, each operation costs their length, so M
  // is capped (before it is computed in full) as well as the work.
  constexpr std::size_t max_tick_bits = 1 << 16;
  for (const Robot& r : in.robots) {
    mpz_lcm(M.get_mpz_t(), M.get_mpz_t(), r.speed.get_num_mpz_t());
    if (mpz_sizeinbase(M.get_mpz_t(), 2) > max_tick_bits)
      throw Budget_error("grid: the speeds' common tick (the lcm of their numerators) needs more than " +
                         std::to_string(max_tick_bits) +
                         " bits; use fewer distinct speeds, or --method online or exact");
  }
  // Each robot keeps its ticks per unit and its release as such integers.
  const std::size_t tick_words = mpz_size(M.get_mpz_t()) + 1;
  if (in.robots.size() * tick_words > o.max_nodes * 8)
    throw Budget_error("grid: " + std::to_string(in.robots.size()) + " robots with times of about " +
                       std::to_string(tick_words) + " 64-bit words need more memory than --max-nodes=" +
                       std::to_string(o.max_nodes) + " allows; use fewer distinct speeds, or --method online or exact");
  std::vector<Rational> speeds;
  for (const Robot& r : in.robots) speeds.push_back(r.speed);
  std::sort(speeds.begin(), speeds.end());
  speeds.erase(std::unique(speeds.begin(), speeds.end()), speeds.end());
  std::vector<Robot_data> robots;
  robots.reserve(in.robots.size());
  Integer ilo = 0, ihi = N, jlo = 0, jhi = 0;
  std::optional<Grid_obstacles> obstacles;
  if (!in.obstacles.empty()) {
    validate_instance(in);
    obstacles.emplace(in, f, o.neighbours);
    internal::check_robots_outside_obstacles(in);
    internal::check_endpoints_outside_obstacles(in);
    // paths around the obstacles may leave the box of S, D and the robots
    for (const auto& b : obstacles->boxes())
      ilo = std::min(ilo, Integer(b[0] - 1)), ihi = std::max(ihi, Integer(b[1] + 1)),
      jlo = std::min(jlo, Integer(b[2] - 1)), jhi = std::max(jhi, Integer(b[3] + 1));
  }
  for (std::size_t i = 0; i < in.robots.size(); ++i) {
    const Robot& rb = in.robots[i];
    Robot_data d;
    d.index = i;
    d.gx = f.gx(rb.position);
    d.gy = f.gy(rb.position);
    Integer vi = floor_of(d.gx + Rational(1, 2)), vj = floor_of(d.gy + Rational(1, 2));  // nearest vertex
    if (obstacles) {
      // Among obstacles: the nearest corner of the robot's cell that an
      // axis-parallel L reaches without entering what it cannot pass (x
      // first, then y first); none: an error.
      const std::uint32_t w = obstacles->world_of(i);
      const Integer x0 = floor_of(d.gx), y0 = floor_of(d.gy);
      std::vector<std::pair<Rational, std::pair<Integer, Integer>>> corners;
      for (const Integer& cx : {x0, Integer(x0 + 1)})
        for (const Integer& cy : {y0, Integer(y0 + 1)})
          corners.push_back({abs(d.gx - Rational(cx)) + abs(d.gy - Rational(cy)), {cx, cy}});
      std::stable_sort(corners.begin(), corners.end(), [&](const auto& a, const auto& b) {
        if (a.first != b.first) return a.first < b.first;
        return a.second == std::pair{vi, vj} && b.second != std::pair{vi, vj};  // the usual choice first
      });
      bool found = false;
      const Point_2 start{d.gx, d.gy};
      for (const auto& [len, c] : corners) {
        const Point_2 v{Rational(c.first), Rational(c.second)};
        for (bool y_first : {false, true}) {
          const Point_2 turn = y_first ? Point_2{d.gx, v.y} : Point_2{v.x, d.gy};
          if (obstacles->segment_free(w, start, turn) && obstacles->segment_free(w, turn, v)) {
            vi = c.first, vj = c.second, d.y_first = y_first, found = true;
            break;
          }
        }
        if (found) break;
      }
      if (!found)
        throw Input_error("grid: robots[" + std::to_string(i) + "] ('" + rb.id +
                          "') reaches no corner of its grid cell around the obstacles (walled in by obstacles "
                          "it cannot pass, or a gap narrower than the spacing: then lower --epsilon)");
    }
    d.sigma = abs(d.gx - Rational(vi)) + abs(d.gy - Rational(vj));
    d.c = M * Integer(rb.speed.get_den()) / Integer(rb.speed.get_num());
    d.R = ceil_of(d.sigma * Rational(d.c));
    d.rank = static_cast<int>(std::lower_bound(speeds.begin(), speeds.end(), rb.speed) - speeds.begin());
    ilo = std::min(ilo, vi), ihi = std::max(ihi, vi), jlo = std::min(jlo, vj), jhi = std::max(jhi, vj);
    const Integer lim("1000000000000");
    if (abs(vi) > lim || abs(vj) > lim) throw Input_error("grid: a robot lies too far from S and D for this spacing");
    d.vertex = {from_integer<std::int64_t>(vi), from_integer<std::int64_t>(vj)};
    robots.push_back(std::move(d));
  }
  stats.box_nodes = (ihi - ilo + 1) * (jhi - jlo + 1);
  Node lo{from_integer<std::int64_t>(ilo), from_integer<std::int64_t>(jlo)};
  Node hi{from_integer<std::int64_t>(ihi), from_integer<std::int64_t>(jhi)};
  if (obstacles) obstacles->set_box(lo, hi, o.max_nodes);
  // The largest time any label can hold: a release plus a walk across the box
  // and back (ticks); 64-bit arithmetic when 4x that fits in 62 bits.
  Integer span = 2 * ((ihi - ilo) + (jhi - jlo) + 4), worst = 0;
  for (const Robot_data& d : robots) worst = std::max(worst, Integer(d.R + d.c * span));
  const bool fits64 = 4 * worst < (Integer(1) << 62), fits128 = 4 * worst < (Integer(1) << 124);
  stats.big_integers = !fits128;
  const std::size_t words = fits64 ? 1 : fits128 ? 2 : mpz_size(worst.get_mpz_t()) + 1;
  Grid_obstacles* obs = obstacles ? &*obstacles : nullptr;
  Result r = fits64    ? run_grid<std::int64_t>(in, so, o, stats, f, robots, lo, hi, M, words, obs)
             : fits128 ? run_grid<int128>(in, so, o, stats, f, robots, lo, hi, M, words, obs)
                       : run_grid<Integer>(in, so, o, stats, f, robots, lo, hi, M, words, obs);
  const std::string eps = to_exact_string(o.epsilon_prime);
  r.guarantee = Guarantee::approximation;
  if (obstacles) stats.walk_vertices = obstacles->settled_total;
  r.guarantee_bound = obstacles
                    ? "none among obstacles: the exact time of a feasible grid schedule (Theorem 3.2's bound "
                      "needs the obstacles clear of the optimal legs' grid boxes: docs/math.md 4.2)"
                    : o.neighbours == 4
                    ? "T <= sqrt(2) T_opt + " + eps + " (paper Theorem 3.2, epsilon' = " + eps + ")"
                    : "T <= sqrt(4 - 2 sqrt 2) T_opt + " + eps +
                          " (Theorem 3.2's argument with the octile metric, stretch 1.0824; epsilon' = " + eps + ")";
  r.statistics = {{"grid_units_on_SD", static_cast<std::size_t>(from_integer<std::int64_t>(N))},
                  {"nodes_labelled", stats.nodes_labelled},
                  {"labels_settled", stats.labels_settled},
                  {"handover_checks", stats.handover_checks},
                  {"robots_left_out", stats.robots_left_out},
                  {"big_integers", stats.big_integers ? 1u : 0u}};
  if (obstacles) r.statistics.push_back({"walk_vertices", stats.walk_vertices});
  if (stats_out) *stats_out = stats;
  return r;
}

}  // namespace ponyx
