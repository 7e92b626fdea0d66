// SPDX-License-Identifier: LGPL-3.0-or-later
// The bundled instances of data/instances/ as test fixtures, read through the
// library's parser (one copy of each instance: the file).
#ifndef PONYX_TESTS_FIXTURES_HPP
#define PONYX_TESTS_FIXTURES_HPP

#include <ponyx/error.hpp>
#include <ponyx/io.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ponyx::test {

/// The text of data/RELATIVE.
inline std::string data_file(const std::string& relative) {
  const std::string path = std::string(PONYX_DATA_DIR) + "/" + relative;
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot open " + path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// data/instances/NAME.json, e.g. "example-4-2" (paper Example 4.2, √2 to 30
/// digits) or "math-6-oval" (docs/math.md §6).
inline Instance bundled_instance(const std::string& name) {
  return parse_instance(data_file("instances/" + name + ".json"));
}

/// The parser's message for the instance `text`, or "accepted".
inline std::string parse_message(const std::string& text) {
  try {
    parse_instance(text);
  } catch (const Input_error& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace ponyx::test

#endif
