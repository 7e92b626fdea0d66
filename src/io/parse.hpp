// SPDX-License-Identifier: LGPL-3.0-or-later
// The two instance parsers behind parse_instance (io.cpp), apart for tests.
#ifndef PONYX_INTERNAL_PARSE_HPP
#define PONYX_INTERNAL_PARSE_HPP

#include <ponyx/export.hpp>

#include <ponyx/io.hpp>

#include "core/instance_checks.hpp"

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// The plain shape in one pass: the instance, or nullopt for anything else
/// (then parse_instance_tree decides). Never an instance where
/// parse_instance_tree throws, and the same instance where it returns one.
std::optional<Instance> parse_plain_instance(std::string_view text, const Parse_limits& limits);

/// The general parser: a JSON tree (nlohmann's SAX parser), then the fields,
/// with a message naming the field for every rejection.
Instance parse_instance_tree(std::string_view text, const Parse_limits& limits);

}  // namespace ponyx::internal

PONYX_END_EXPORTS
#endif
