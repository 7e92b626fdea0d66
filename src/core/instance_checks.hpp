// SPDX-License-Identifier: LGPL-3.0-or-later
// Checks on instances shared by the parsers (io) and validate_instance.
#ifndef PONYX_CORE_INSTANCE_CHECKS_HPP
#define PONYX_CORE_INSTANCE_CHECKS_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>

#include <cstddef>
#include <set>
#include <string>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// Whether robots[i].id repeats the id of one of robots[0, i). Compared
/// pairwise while there are at most 16 robots in all (`count`); beyond, through
/// `seen`, which the callers offer robots 0, 1, ... in turn.
bool repeats_earlier_id(const std::vector<Robot>& robots, std::size_t i, std::size_t count,
                        std::set<std::string>& seen);

}  // namespace ponyx::internal

PONYX_END_EXPORTS
#endif
