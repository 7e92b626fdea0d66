// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/instance.hpp>

#include "core/instance_checks.hpp"
#include "core/polygon.hpp"

#include <algorithm>
#include <functional>
#include <string>
#include <tuple>
#include <utility>

namespace ponyx {

std::optional<std::size_t> internal::first_repeated_id(const std::vector<Robot>& robots) {
  const std::size_t n = robots.size();
  if (n <= 16) {
    for (std::size_t i = 1; i < n; ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (robots[j].id == robots[i].id) return i;
    return std::nullopt;
  }
  // Equal ids have equal hashes: only robots in one run of equal hashes (in
  // index order after the sort) can repeat each other.
  std::vector<std::pair<std::size_t, std::size_t>> keys(n);
  for (std::size_t i = 0; i < n; ++i) keys[i] = {std::hash<std::string>{}(robots[i].id), i};
  std::sort(keys.begin(), keys.end());
  std::optional<std::size_t> first;
  for (std::size_t a = 0; a < n;) {
    std::size_t b = a + 1;
    while (b < n && keys[b].first == keys[a].first) ++b;
    for (std::size_t k = a + 1; k < b; ++k)
      for (std::size_t l = a; l < k; ++l)
        if (robots[keys[l].second].id == robots[keys[k].second].id) {
          if (!first || keys[k].second < *first) first = keys[k].second;
          break;
        }
    a = b;
  }
  return first;
}

Robot& internal::append_robot(std::vector<Robot>& robots) {
  if (robots.size() == robots.capacity()) {
    std::vector<Robot> grown;
    grown.reserve(2 * robots.size() + 8);
    for (Robot& r : robots) grown.push_back(std::move(r));
    robots.swap(grown);
  }
  return robots.emplace_back();
}

void validate_instance(const Instance& in) {
  if (in.robots.empty()) throw Input_error("robots: at least one robot is required");
  // Robot by robot, the speed before the id (the first offence is named).
  const std::size_t repeat = internal::first_repeated_id(in.robots).value_or(in.robots.size());
  for (std::size_t i = 0; i < in.robots.size(); ++i) {
    const Robot& r = in.robots[i];
    if (r.speed <= 0)
      throw Input_error("robots[" + std::to_string(i) + "].speed: must be positive, got " +
                        to_exact_string(r.speed));
    if (i == repeat)
      throw Input_error("robots[" + std::to_string(i) + "].id: duplicate id '" + r.id + "'");
  }
  for (const auto& [points, single, name] : {std::tuple{&in.source_points, &in.source, "source"},
                                             std::tuple{&in.destination_points, &in.destination, "destination"}}) {
    if (points->empty()) continue;
    if (points->front() != *single)
      throw Input_error(std::string(name) + ": the single point must be the first of the point set");
  }
  for (const auto& [region, points, single, name] :
       {std::tuple{&in.source_region, &in.source_points, &in.source, "source"},
        std::tuple{&in.destination_region, &in.destination_points, &in.destination, "destination"}}) {
    if (region->empty()) continue;
    if (!points->empty())
      throw Input_error(std::string(name) + ": a point set and a region at once (one of them)");
    internal::check_region(*region, std::string(name) + ".polygon");
    if (region->front() != *single)
      throw Input_error(std::string(name) + ": the single point must be the first vertex of the region");
  }
  for (std::size_t i = 0; i < in.obstacles.size(); ++i) {
    const Obstacle& o = in.obstacles[i];
    const std::string field = "obstacles[" + std::to_string(i) + "]";
    if (o.id.empty()) throw Input_error(field + ".id: must not be empty");
    for (std::size_t j = 0; j < i; ++j)
      if (in.obstacles[j].id == o.id) throw Input_error(field + ".id: duplicate id '" + o.id + "'");
    internal::check_region(o.polygon, field + ".polygon");
  }
  for (std::size_t i = 0; i < in.robots.size(); ++i)
    for (const std::string& k : in.robots[i].passes)
      if (k.empty()) throw Input_error("robots[" + std::to_string(i) + "].passes: a kind must not be empty");
}

void require_single_endpoints(const Instance& in, const char* method) {
  if (in.has_point_sets())
    throw Unsupported_error(std::string(method) +
                            ": takes a single source and destination (solve() takes point sets)");
  if (in.has_regions())
    throw Unsupported_error(std::string(method) +
                            ": takes no regions (the exact method does: --method auto or exact)");
  if (!in.obstacles.empty())
    throw Unsupported_error(std::string(method) + ": takes no obstacles (--method auto or exact does)");
}

Instance with_endpoints(const Instance& in, std::size_t i, std::size_t j) {
  Instance one;
  one.source = in.source_points.empty() ? in.source : in.source_points.at(i);
  one.destination = in.destination_points.empty() ? in.destination : in.destination_points.at(j);
  one.robots = in.robots;
  one.source_region = in.source_region;
  one.destination_region = in.destination_region;
  one.obstacles = in.obstacles;
  return one;
}

}  // namespace ponyx
