// SPDX-License-Identifier: LGPL-3.0-or-later
// JSON instances in, JSON results out (docs/cli.md).
#ifndef PONYX_IO_HPP
#define PONYX_IO_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>
#include <ponyx/result.hpp>

#include <string>
#include <string_view>

PONYX_BEGIN_EXPORTS
namespace ponyx {

struct Parse_limits {
  std::size_t max_bytes = std::size_t(1) << 30;  ///< 1 GiB of JSON text
  std::size_t max_depth = 32;
  std::size_t max_robots = 10000000;  ///< checked as each robot is read
  Number_limits numbers;
};

/// Parses an instance. A number's value is the exact rational of its literal
/// text; strings may hold a decimal or a fraction "p/q". Throws Input_error
/// with a message naming the field (e.g. "robots[1].speed: ..."); the
/// first offence in the order docs/cli.md gives. Memory is about the
/// instance's own (robots are read as they come, not kept as a JSON tree).
Instance parse_instance(std::string_view json, const Parse_limits& limits = {});

/// The docs/cli.md result object, as compact (indent < 0) or indented JSON.
std::string to_json(const Result& result, int indent = 2);

/// An instance as docs/cli.md JSON, numbers as exact strings (parse_instance
/// reads it back to the same rationals).
std::string to_json(const Instance& instance, int indent = 2);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
