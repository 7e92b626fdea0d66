// SPDX-License-Identifier: LGPL-3.0-or-later
// Batch mode (docs/cli.md `ponyx batch`): JSON Lines in, one result line per
// input line out, in input order, on every core, in bounded memory.
//
// run_batch uses options.threads worker threads itself; it may be called
// from several threads on different streams.
#ifndef PONYX_BATCH_HPP
#define PONYX_BATCH_HPP

#include <ponyx/export.hpp>

#include <ponyx/io.hpp>
#include <ponyx/solve.hpp>

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

struct Batch_options {
  Method method = Method::automatic;
  Solve_options solve;  ///< polynomials on request only (the default)
  unsigned threads = 0;         ///< 0: all cores
  std::size_t shard_index = 0;  ///< process lines with (line - 1) % shard_count == shard_index
  std::size_t shard_count = 1;
  std::size_t chunk_lines = 0;  ///< lines read ahead (0: 1024 per thread); bounds memory
  bool progress = false;        ///< a progress line on stderr
  Parse_limits limits;
};

struct Batch_stats {
  std::size_t lines = 0;   ///< lines read (all shards)
  std::size_t solved = 0;  ///< result lines written
  std::size_t errors = 0;  ///< error lines written
  /// Results whose statistics report exact_fallbacks > 0 (only counted when
  /// Solve_options::statistics is set).
  std::size_t exact_fallbacks = 0;
};

/// The error line batch writes for input line `line`: {"line":N,"error":...}
/// (bytes of the message that are no UTF-8 written as the text \xHH).
std::string batch_error_line(std::size_t line, const std::string& message);

/// What became of one instance text in solve_text and solve_many.
struct Batch_outcome {
  enum class Status {
    solved,     ///< `instance` and `result` are set
    failed,     ///< `error` is the message of the batch error line
    unfinished  ///< the deadline passed or the solve was cancelled first
  };
  /// The kind of a failure, for callers that raise it again.
  enum class Error_kind {
    none,
    input,        ///< Input_error
    unsupported,  ///< Unsupported_error
    budget,       ///< Budget_error
    internal      ///< anything else ("internal error: ..." messages)
  };
  Status status = Status::unfinished;
  Instance instance;
  Result result;
  std::string error;
  Error_kind error_kind = Error_kind::none;
};
/// Parses and solves one JSON instance text with options.method,
/// options.solve and options.limits, catching what a batch line catches.
Batch_outcome solve_text(const std::string& text, const Batch_options& options);
/// solve_text on every text, on options.threads threads (0: all cores; the
/// shard, chunk and progress options are not read), outcomes in input
/// order. Once options.solve.deadline passes or *options.solve.cancel is
/// set, the texts not yet finished stay `unfinished`.
std::vector<Batch_outcome> solve_many(const std::vector<std::string>& texts, const Batch_options& options);
/// Reads instances, one JSON object a line, from `in`; writes to `out` one
/// compact result object a line with an added "line" field (1-based input
/// line number), or {"line": N, "error": "..."} for a line that fails
/// (malformed, unsupported, internal failure); the run goes on.
Batch_stats run_batch(std::istream& in, std::ostream& out, const Batch_options& options);

/// Merges the outputs of run_batch on the shards of one input (each in
/// increasing `line` order, as batch writes them) into the output of one
/// unsharded run: every line, in input order, byte for byte. Throws
/// Input_error naming the input and its line when a line does not start
/// with {"line":N, (N a positive decimal), when the numbers of one input do
/// not increase, when two inputs hold the same number, or when a number
/// between 1 and the largest is missing (missing last lines go unnoticed
/// unless `expected_lines`, 0 for not checked, says how many there are).
/// Returns the lines written; Output_error when `out` fails.
std::size_t merge_batch_outputs(const std::vector<std::istream*>& inputs, const std::vector<std::string>& names,
                                std::ostream& out, std::size_t expected_lines = 0);
}  // namespace ponyx

PONYX_END_EXPORTS
#endif
