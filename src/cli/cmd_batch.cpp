// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx batch: JSON Lines in, one result line per input line out, in order
// (docs/cli.md "batch").
#include "cli/cli.hpp"

#include <ponyx/batch.hpp>
#include <ponyx/error.hpp>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace ponyx::cli {

namespace {
// "I/N": two decimal integers, 0 <= I < N, nothing else.
void parse_shard(const std::string& text, std::size_t& index, std::size_t& count) {
  const auto bad = [&] { return Input_error("--shard: expected I/N with 0 <= I < N, got '" + text + "'"); };
  const auto slash = text.find('/');
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 18 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (slash == std::string::npos || !digits(text.substr(0, slash)) || !digits(text.substr(slash + 1)))
    throw bad();
  index = std::stoull(text.substr(0, slash));
  count = std::stoull(text.substr(slash + 1));
  if (count == 0 || index >= count) throw bad();
}
}  // namespace

Command add_batch(CLI::App& app) {
  struct Flags {
    Solver_flags solver;
    std::string algebraic = "none", shard = "0/1", file = "-", out = "-";
    unsigned threads = 0;
    bool progress = false, stats = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand(
      "batch", "Solve JSON Lines from standard input; one result line per input line, in order");
  sub->add_option("FILE", f->file, "JSON Lines of instances, or - for standard input")->capture_default_str();
  sub->add_option("-o,--output", f->out, "Results file, or - for standard output")->capture_default_str();
  add_solver_options(*sub, f->solver);
  sub->add_option("--algebraic", f->algebraic, "all | parameter | none")
      ->check(CLI::IsMember({"all", "parameter", "none"}))
      ->capture_default_str();
  sub->add_option("--threads", f->threads, "Worker threads (0: all cores)")
      ->check(ranged(0u, 1024u))
      ->capture_default_str();
  sub->add_option("--shard", f->shard, "Process only lines L with (L-1) % N == I, as I/N")->capture_default_str();
  sub->add_flag("--progress", f->progress, "Progress on stderr (default when stderr is a terminal)");
  sub->add_flag("--stats", f->stats,
                "Add each method's counters to the result (two-robot: exact_fallbacks, "
                "filter_evaluations); batch: a summary line on stderr");
  return {sub, [f] {
            // At the deadline batch writes the results finished so far, then
            // stops; the timer ends a line that does not stop by itself.
            apply_limits(f->solver.limits, answer_grace(f->solver.limits));
            Batch_options options;
            options.method = method_of(f->solver, false);
            check_bits(f->solver.bits);
            options.solve = solve_options_of(f->solver);
            options.solve.algebraic = algebraic_level(f->algebraic);
            options.solve.statistics = f->stats;
            options.threads = f->threads;
            options.progress = f->progress || isatty(2);
            parse_shard(f->shard, options.shard_index, options.shard_count);
            std::ifstream file;
            if (f->file == "-") {
              require_readable_stdin();
            } else {
              std::error_code ec;
              if (std::filesystem::is_directory(f->file, ec))
                throw Input_error("FILE: '" + f->file + "' is a directory, not a JSON Lines file");
              file.open(f->file, std::ios::binary);
              if (!file) throw Input_error("FILE: cannot open '" + f->file + "'");
            }
            std::ofstream out;
            if (f->out != "-") {
              out.open(f->out, std::ios::binary);
              if (!out) throw Input_error("--output: cannot write '" + f->out + "'");
            }
            std::ios::sync_with_stdio(false);
            const auto start = std::chrono::steady_clock::now();
            Batch_stats st;
            try {
              st = run_batch(f->file == "-" ? std::cin : file, f->out == "-" ? static_cast<std::ostream&>(std::cout) : out,
                             options);
            } catch (const Output_error& e) {
              if (f->out == "-") throw;
              throw Output_file_error(std::string(e.what()) + " (" + f->out + ")");
            }
            if (f->file != "-" && file.bad()) throw Input_error("FILE: cannot read '" + f->file + "'");
            if (f->stats) {
              const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
              std::cerr << "ponyx batch: " << st.lines << " lines, " << st.solved << " results, " << st.errors
                        << " errors, " << st.exact_fallbacks << " results with an exact fallback, "
                        << (s > 0 ? static_cast<double>(st.lines) / s : 0.0) << " lines/s\n";
            }
          }};
}

}  // namespace ponyx::cli
