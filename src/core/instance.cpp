// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/instance.hpp>

#include "core/instance_checks.hpp"

namespace ponyx {

bool internal::repeats_earlier_id(const std::vector<Robot>& robots, std::size_t i,
                                  std::size_t count, std::set<std::string>& seen) {
  if (count > 16) return !seen.insert(robots[i].id).second;
  for (std::size_t j = 0; j < i; ++j)
    if (robots[j].id == robots[i].id) return true;
  return false;
}

void validate_instance(const Instance& in) {
  if (in.robots.empty()) throw Input_error("robots: at least one robot is required");
  std::set<std::string> ids;  // see repeats_earlier_id
  for (std::size_t i = 0; i < in.robots.size(); ++i) {
    const Robot& r = in.robots[i];
    if (r.speed <= 0)
      throw Input_error("robots[" + std::to_string(i) + "].speed: must be positive, got " +
                        to_exact_string(r.speed));
    if (internal::repeats_earlier_id(in.robots, i, in.robots.size(), ids))
      throw Input_error("robots[" + std::to_string(i) + "].id: duplicate id '" + r.id + "'");
  }
}

}  // namespace ponyx
