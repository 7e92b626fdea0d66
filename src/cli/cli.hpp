// SPDX-License-Identifier: LGPL-3.0-or-later
// The ponyx tool's pieces: one file per command (cmd_*.cpp), the options
// they share and the resource limits here (cli.cpp), dispatch in main.cpp.
// The tool only parses, calls the library and prints (docs/cli.md).
#ifndef PONYX_CLI_CLI_HPP
#define PONYX_CLI_CLI_HPP

#include <ponyx/export.hpp>

#include <ponyx/options.hpp>
#include <ponyx/solve.hpp>

#include <CLI/CLI.hpp>

#include <cstddef>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <sstream>
#include <string>

PONYX_BEGIN_EXPORTS
namespace ponyx::cli {

/// A registered subcommand and what it does when it was the one parsed.
struct Command {
  CLI::App* app = nullptr;
  std::function<void()> run;
};

/// A validation run found what --fail-on names: exit status 3 with the
/// message (the report is written).
struct Validation_failed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Results that cannot be written to a file (-o): exit status 1, the
/// message naming the file (Output_error names standard output).
struct Output_file_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// --timeout and --max-memory (every command).
struct Limits {
  double timeout_seconds = 0;
  std::size_t max_memory_mib = 0;
};
void add_limit_options(CLI::App& sub, Limits& limits);
/// Arms the timer and the address-space limit; their breach ends the process
/// with exit status 2 and a message. `grace` (seconds) delays the timer's
/// hard stop past --timeout, for commands that stop by themselves at the
/// deadline (Solve_options::deadline) and then write what they have.
/// Stops the --timeout alarm: the run has ended (with a result or an error
/// already being reported), so the hard stop must not report a second time.
void disarm_timeout();
void apply_limits(const Limits& limits, double grace = 0);
/// The grace of a command that writes what it has at the deadline (batch;
/// solve and plot with --anytime): 1 s plus a tenth of --timeout.
inline double answer_grace(const Limits& limits) { return 1 + limits.timeout_seconds / 10; }
/// The --timeout deadline as the library takes it (none without --timeout).
std::chrono::steady_clock::time_point deadline_of(const Limits& limits);
/// Whether apply_limits set an address-space limit (an allocation failure
/// is then the limit's, exit 2, not an internal error).
extern bool memory_limited;

/// The method and its options (solve, batch, plot).
struct Solver_flags {
  std::string method = "auto";
  int bits = 64;
  double gap = 1e-9;
  std::size_t max_nodes = 0;  // 0: each method's default
  std::string epsilon = "1/10";
  int neighbours = 4;
  bool anytime = false;  // exact: a budget stop prints the interval reached (status budget)
  Limits limits;
};
void add_solver_options(CLI::App& sub, Solver_flags& flags);
/// Every integer option of every command reads decimal digits only: CLI11
/// alone takes 010 as octal, 0x10 as hex and wraps -3 for an unsigned option
/// to 2^64 - 3. Leading zeros are decimal; a sign on an unsigned option, a
/// prefix or anything else is refused with the option's name.
void decimal_integers_only(CLI::App& app);
/// CLI11's "--x: Value 5 not in range 0.000000 to 1.000000" in ponyx's words:
/// "--x: expected 0 to 1, got '5'"; other messages unchanged.
std::string parser_message(std::string what);
/// CLI::Range(lo, hi) whose help reads "lo..hi" (CLI11's own reads
/// "UINT in [1 - 4000000000]").
template <class T>
CLI::Validator ranged(T lo, T hi) {
  auto text = [](T x) {
    std::ostringstream o;
    o << x;
    return o.str();
  };
  CLI::Validator v = CLI::Range(lo, hi);
  v.description(text(lo) + ".." + text(hi));
  return v;
}
/// --bits within 1..10000 (Input_error otherwise).
void check_bits(int bits);
bool is_float_method(const Solver_flags& flags);
/// The library method (float baselines: automatic; they are run apart).
/// `floats`: the command runs the floating-point baselines itself (solve);
/// elsewhere a baseline is refused (Input_error), as is an unknown name,
/// with the list of the methods the command takes.
Method method_of(const Solver_flags& flags, bool floats);
/// bits and the per-method options from the flags (Input_error on a bad --epsilon).
Solve_options solve_options_of(const Solver_flags& flags);
Algebraic_output algebraic_level(const std::string& name);

/// Input_error unless standard input is open for reading.
void require_readable_stdin();
/// A file's text, or standard input for "-" (Input_error if it cannot be
/// read: no such file, a directory, standard input closed).
std::string read_input(const std::string& path);
/// Writes text to a file (Input_error naming `option` if that fails).
/// The SVG converted to `format` (png, pdf) into PATH by rsvg-convert.
void convert_svg(const std::string& path, const std::string& svg, const std::string& format,
                 const std::string& option);
void write_file(const std::string& path, const std::string& text, const std::string& option);
/// An SVG picture to `path`, "-" for standard output; a name ending in
/// another picture format's extension (.png, .pdf, ...) is refused.
void write_svg(const std::string& path, const std::string& svg, const std::string& option);

Command add_solve(CLI::App& app);
Command add_plot(CLI::App& app);
Command add_batch(CLI::App& app);
Command add_ratio(CLI::App& app);
Command add_worst_case(CLI::App& app);
Command add_validate(CLI::App& app);
Command add_generate(CLI::App& app);
Command add_paper_claims(CLI::App& app);
Command add_compare(CLI::App& app);
Command add_merge(CLI::App& app);
Command add_graph(CLI::App& app);
Command add_serve(CLI::App& app);
Command add_relay_family(CLI::App& app);

}  // namespace ponyx::cli

PONYX_END_EXPORTS
#endif
