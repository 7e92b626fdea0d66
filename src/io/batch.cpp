// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/batch.hpp>
#include <ponyx/error.hpp>

#include "core/workers.hpp"
#include "io/text.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cerrno>
#include <cstdio>
#include <istream>
#include <queue>
#include <ostream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace ponyx {

// "line" first as in result lines; the message may quote input bytes that
// are no UTF-8 (JSON strings hold only UTF-8): those are written as \xHH.
std::string batch_error_line(std::size_t line, const std::string& message) {
  return "{\"line\":" + std::to_string(line) +
         ",\"error\":" + nlohmann::json(internal::escape_invalid_utf8(message)).dump() + "}";
}

namespace {

// Starts all threads - 1 workers or says why not.
void start_all(internal::Workers& workers, unsigned threads) {
  try {
    workers.start(/*require_all=*/true);
  } catch (const std::system_error& e) {
    throw Input_error("--threads: cannot start " + std::to_string(threads) + " threads (" + e.what() + ")");
  }
}

struct Line_result {
  std::string json;
  bool ok = false;
  bool exact_fallback = false;
  bool finished = true;  // false: the deadline passed before or during its solve
};

bool stop_requested(const Solve_options& o) {
  return (o.cancel && o.cancel->load(std::memory_order_relaxed)) || std::chrono::steady_clock::now() > o.deadline;
}

}  // namespace

Batch_outcome solve_text(const std::string& text, const Batch_options& o) {
  Batch_outcome r;
  try {
    if (text.find_first_not_of(" \t\r") == std::string::npos) {
      r.status = Batch_outcome::Status::failed;
      r.error = "empty line";
      r.error_kind = Batch_outcome::Error_kind::input;
      return r;
    }
    r.instance = parse_instance(text, o.limits);
    r.result = solve(r.instance, o.method, o.solve);
    r.status = Batch_outcome::Status::solved;
    return r;
  } catch (const Deadline_error&) {
    r.status = Batch_outcome::Status::unfinished;
    return r;
  } catch (const Budget_error& e) {
    r.error = e.what();
    r.error_kind = Batch_outcome::Error_kind::budget;
  } catch (const Unsupported_error& e) {
    r.error = e.what();
    r.error_kind = Batch_outcome::Error_kind::unsupported;
  } catch (const Input_error& e) {
    r.error = e.what();
    r.error_kind = Batch_outcome::Error_kind::input;
  } catch (const std::bad_alloc&) {
    r.error = "internal error: out of memory";
    r.error_kind = Batch_outcome::Error_kind::internal;
  } catch (const std::exception& e) {
    r.error = std::string("internal error: ") + e.what();
    r.error_kind = Batch_outcome::Error_kind::internal;
  }
  r.status = Batch_outcome::Status::failed;
  r.instance = Instance{};
  r.result = Result{};
  return r;
}

namespace {

Line_result solve_line(const std::string& text, std::size_t line, const Batch_options& o) {
  Batch_outcome r = solve_text(text, o);
  if (r.status == Batch_outcome::Status::unfinished) return {"", false, false, false};
  if (r.status == Batch_outcome::Status::failed) return {batch_error_line(line, r.error)};
  std::string json = to_json(r.result, -1);
  bool fallback = false;
  for (const auto& [name, count] : r.result.statistics) fallback |= name == "exact_fallbacks" && count > 0;
  // {"line":N, ...}: the prefix replaces the opening brace in place
  json.replace(0, 1, "{\"line\":" + std::to_string(line) + ",");
  return {std::move(json), true, fallback};
}

}  // namespace

Batch_stats run_batch(std::istream& in, std::ostream& out, const Batch_options& o) {
  if (o.shard_count == 0 || o.shard_index >= o.shard_count)
    throw Input_error("--shard: expected I/N with 0 <= I < N");
  if (o.threads > 1024) throw Input_error("--threads: at most 1024, got " + std::to_string(o.threads));
  const unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t chunk = o.chunk_lines ? o.chunk_lines : 1024 * static_cast<std::size_t>(threads);
  Batch_stats stats;
  const auto start = std::chrono::steady_clock::now();

  // Three chunks in flight at most: the main thread writes the previous
  // chunk's results and reads the next chunk while the workers solve the
  // current one, then joins them in solving it (bounded memory, input order).
  struct Chunk {
    std::vector<std::string> texts;
    std::vector<std::size_t> numbers;
    std::vector<Line_result> results;
  };
  bool more = true;
  std::size_t last_written = 0;  // input line number of the last result written
  auto read = [&](Chunk& c) {
    c.texts.clear();
    c.numbers.clear();
    std::string text;
    while (more && c.texts.size() < chunk && (more = static_cast<bool>(std::getline(in, text)))) {
      ++stats.lines;
      if ((stats.lines - 1) % o.shard_count != o.shard_index) continue;
      c.texts.push_back(std::move(text));
      c.numbers.push_back(stats.lines);
    }
  };
  // Writes the chunk's results up to its first unfinished line; whether all.
  auto write = [&](const Chunk& c) {
    bool all = true;
    for (const Line_result& r : c.results) {
      if (!r.finished) {
        all = false;
        break;
      }
      out << r.json << '\n';
      ++(r.ok ? stats.solved : stats.errors);
      last_written = c.numbers[&r - c.results.data()];
      stats.exact_fallbacks += r.exact_fallback;
    }
    out.flush();
    if (!out) throw Output_error(errno);  // a full disk, a closed stream: stop rather than solve for nobody
    if (o.progress) {
      double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "\rponyx batch: %zu lines, %zu results, %zu errors, %.0f lines/s   ",
                   stats.lines, stats.solved, stats.errors, s > 0 ? stats.lines / s : 0.0);
    }
    return all;
  };
  // threads − 1 persistent workers (their allocator caches and scratch stay
  // warm) and the main thread, which reads and writes first, then solves.
  Chunk previous, current, next;
  internal::Workers workers(threads);  // after the chunks: joined before they go
  start_all(workers, threads);
  auto solve = [&](std::size_t i) {
    if (stop_requested(o.solve))
      current.results[i].finished = false;
    else
      current.results[i] = solve_line(current.texts[i], current.numbers[i], o);
  };

  read(current);
  while (!current.texts.empty()) {
    current.results.assign(current.texts.size(), Line_result{});
    workers.begin(current.texts.size(), solve);
    write(previous);  // overlapped with the workers
    read(next);
    workers.finish();  // the main thread joins them (alone when threads == 1)
    previous = std::move(current);
    current = std::move(next);
    next = Chunk{};
    if (stop_requested(o.solve)) break;
  }
  const bool complete = write(previous) && current.texts.empty();
  if (o.progress) std::fprintf(stderr, "\n");
  if (!complete) {  // the deadline: the results so far are written, in order
    if (o.solve.cancel && o.solve.cancel->load()) throw Cancelled_error();
    const std::size_t written = stats.solved + stats.errors;
    throw Deadline_error("time limit exceeded (--timeout) after " + std::to_string(written) +
                         " result lines" +
                         (written ? " (the last for input line " + std::to_string(last_written) + ")" : ""));
  }
  return stats;
}

std::vector<Batch_outcome> solve_many(const std::vector<std::string>& texts, const Batch_options& o) {
  if (o.threads > 1024) throw Input_error("--threads: at most 1024, got " + std::to_string(o.threads));
  const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(
      o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency()), std::max<std::size_t>(texts.size(), 1)));
  std::vector<Batch_outcome> out(texts.size());
  internal::Workers workers(threads);
  start_all(workers, threads);
  workers.run(texts.size(), [&](std::size_t i) {
    if (!stop_requested(o.solve)) out[i] = solve_text(texts[i], o);
  });
  return out;
}

std::size_t merge_batch_outputs(const std::vector<std::istream*>& inputs, const std::vector<std::string>& names,
                                std::ostream& out, std::size_t expected_lines) {
  struct Head {
    std::size_t number = 0, file = 0, row = 0;  // row: line of the file (1-based)
    std::string text;
  };
  std::vector<Head> heads(inputs.size());
  const auto where = [&](const Head& h) { return names[h.file] + " line " + std::to_string(h.row); };
  // Reads the next line of file k into heads[k]; false at its end.
  const auto next = [&](std::size_t k) {
    Head& h = heads[k];
    const std::size_t previous = h.number;
    h.file = k;
    if (!std::getline(*inputs[k], h.text)) {
      if (inputs[k]->bad()) throw Input_error("cannot read " + names[k]);
      return false;
    }
    ++h.row;
    static const std::string prefix = "{\"line\":";
    std::size_t i = prefix.size(), n = 0;
    if (h.text.compare(0, prefix.size(), prefix) != 0)
      throw Input_error(where(h) + ": not a batch result line (it must start with {\"line\":N,)");
    for (; i < h.text.size() && h.text[i] >= '0' && h.text[i] <= '9' && i < prefix.size() + 19; ++i)
      n = 10 * n + static_cast<std::size_t>(h.text[i] - '0');
    if (n == 0 || i >= h.text.size() || h.text[i] != ',')
      throw Input_error(where(h) + ": not a batch result line (it must start with {\"line\":N,)");
    if (n <= previous)
      throw Input_error(where(h) + ": line " + std::to_string(n) + " after line " + std::to_string(previous) +
                        " (each input must be one batch output, in its order)");
    h.number = n;
    return true;
  };
  if (names.size() != inputs.size()) throw Input_error("merge: one name per input");
  auto later = [&](std::size_t a, std::size_t b) { return heads[a].number > heads[b].number; };
  std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(later)> queue(later);
  for (std::size_t k = 0; k < inputs.size(); ++k)
    if (next(k)) queue.push(k);
  std::size_t written = 0;
  while (!queue.empty()) {
    const std::size_t k = queue.top();
    queue.pop();
    const Head& h = heads[k];
    if (h.number <= written)
      throw Input_error(where(h) + ": line " + std::to_string(h.number) + " is in two inputs");
    if (h.number != written + 1)
      throw Input_error("line " + std::to_string(written + 1) + " is missing (the next is " +
                        std::to_string(h.number) + ", in " + where(h) + ")");
    out << h.text << '\n';
    if (!out) throw Output_error(errno);
    ++written;
    if (next(k)) queue.push(k);
  }
  out.flush();
  if (!out) throw Output_error(errno);
  if (expected_lines && written != expected_lines)
    throw Input_error("the inputs hold lines 1 to " + std::to_string(written) + ", not " +
                      std::to_string(expected_lines) + " (--lines)");
  return written;
}

}  // namespace ponyx
