// The two instance parsers behind parse_instance (io.cpp), apart for tests.
#ifndef PONYX_INTERNAL_PARSE_HPP
#define PONYX_INTERNAL_PARSE_HPP

#include <ponyx/io.hpp>

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace ponyx::internal {

/// The plain shape in one pass: the instance, or nullopt for anything else
/// (then parse_instance_tree decides). Never an instance where
/// parse_instance_tree throws, and the same instance where it returns one.
std::optional<Instance> parse_plain_instance(std::string_view text, const Parse_limits& limits);

/// The general parser: a JSON tree (nlohmann's SAX parser), then the fields,
/// with a message naming the field for every rejection.
Instance parse_instance_tree(std::string_view text, const Parse_limits& limits);

/// Whether robots[i].id repeats the id of one of robots[0, i). Compared
/// pairwise while there are at most 16 robots in all (`count`); beyond, through
/// `seen`, which the callers offer robots 0, 1, ... in turn.
bool repeats_earlier_id(const std::vector<Robot>& robots, std::size_t i, std::size_t count,
                        std::set<std::string>& seen);

}  // namespace ponyx::internal

#endif
