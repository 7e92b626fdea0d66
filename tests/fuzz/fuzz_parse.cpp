// SPDX-License-Identifier: LGPL-3.0-or-later
// libFuzzer: the instance parser on arbitrary bytes. It must either return an
// instance or throw Input_error; anything else (crash, other exception,
// sanitizer report, hang) is a bug. Differential: whenever the one-pass
// reader of the plain shape returns an instance, the tree parser must return
// the same one.
#include <ponyx/error.hpp>
#include <ponyx/io.hpp>

#include "io/parse.hpp"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (const auto plain = ponyx::internal::parse_plain_instance(text, {})) {
    ponyx::Instance tree;
    try {
      tree = ponyx::internal::parse_instance_tree(text, {});
    } catch (const ponyx::Input_error&) {
      __builtin_trap();  // the plain reader accepted what the tree parser rejects
    }
    if (tree != *plain) __builtin_trap();
  }
  try {
    ponyx::Instance in = ponyx::parse_instance(text);
    if (in.robots.empty()) __builtin_trap();  // the parser promises at least one robot
    for (const ponyx::Robot& r : in.robots)
      if (r.speed <= 0) __builtin_trap();  // ... and positive speeds
  } catch (const ponyx::Input_error&) {
  }
  return 0;
}
