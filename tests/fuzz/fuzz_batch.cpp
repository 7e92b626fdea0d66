// SPDX-License-Identifier: LGPL-3.0-or-later
// libFuzzer: run_batch on arbitrary bytes (invalid UTF-8, NUL bytes, blank
// and unterminated lines). It must write exactly one line per input line,
// each valid JSON (so valid UTF-8) with "line" = its input line number and
// either "error" or "delivery_time", and the same bytes on 1 thread as on 2
// threads with small chunks. Numbers and fleets are kept small (the parser
// and solve fuzzers cover large ones) so that each run is quick.
#include <ponyx/batch.hpp>
#include <ponyx/error.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <sstream>
#include <string>

namespace {
std::string run(const std::string& input, unsigned threads, std::size_t chunk) {
  ponyx::Batch_options o;
  o.threads = threads;
  o.chunk_lines = chunk;
  o.limits.max_bytes = 4096;
  o.limits.max_robots = 4;
  o.limits.numbers.max_chars = 40;
  o.limits.numbers.max_exponent = 20;
  o.solve.bits = 32;
  o.solve.exact.max_nodes = 2000;
  std::istringstream in(input);
  std::ostringstream out;
  ponyx::run_batch(in, out, o);
  return out.str();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string one = run(input, 1, 0);
  if (run(input, 2, 3) != one) __builtin_trap();  // threads change nothing
  // std::getline's lines: one per '\n', plus an unterminated last one.
  std::size_t lines = 0;
  for (char c : input) lines += c == '\n';
  if (!input.empty() && input.back() != '\n') ++lines;
  std::istringstream res(one);
  std::size_t k = 0;
  for (std::string l; std::getline(res, l);) {
    ++k;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(l);  // throws on invalid UTF-8 too
    } catch (const nlohmann::json::exception&) {
      __builtin_trap();
    }
    if (!j.is_object() || j.value("line", std::size_t(0)) != k) __builtin_trap();
    if (j.contains("error") == j.contains("delivery_time")) __builtin_trap();
  }
  if (k != lines) __builtin_trap();
  return 0;
}
