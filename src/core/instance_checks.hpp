// SPDX-License-Identifier: LGPL-3.0-or-later
// Checks on instances shared by the parsers (io) and validate_instance.
#ifndef PONYX_CORE_INSTANCE_CHECKS_HPP
#define PONYX_CORE_INSTANCE_CHECKS_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>

#include <cstddef>
#include <optional>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// The least i such that robots[i].id is the id of one of robots[0, i), or
/// nullopt when the ids are distinct: pairwise for a few robots, beyond by
/// sorting the ids' hashes (O(n log n), a few allocations however many).
std::optional<std::size_t> first_repeated_id(const std::vector<Robot>& robots);

/// robots.emplace_back() whose reallocations move the robots: std::vector's
/// own copy them (mpq_class's move constructor is not noexcept), three
/// allocations per robot at each reallocation.
Robot& append_robot(std::vector<Robot>& robots);

}  // namespace ponyx::internal

PONYX_END_EXPORTS
#endif
