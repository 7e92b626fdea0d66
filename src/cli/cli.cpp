// SPDX-License-Identifier: LGPL-3.0-or-later
// Options the commands share, resource limits, files.
#include "cli/cli.hpp"

#include <ponyx/error.hpp>
#include <ponyx/number.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <cctype>
#include <iostream>
#include <sstream>

namespace ponyx::cli {

bool memory_limited = false;

namespace {
// Who reports the end of the run: 0 nobody yet, 1 the run itself (the hard
// stop then stays silent), 2 the hard stop (an alarm can reach any thread,
// so blocking it in one is not enough).
std::atomic<int> reporter{0};
static_assert(std::atomic<int>::is_always_lock_free, "used in a signal handler");

void on_timeout(int) {
  int nobody = 0;
  if (!reporter.compare_exchange_strong(nobody, 2)) return;
  const char msg[] = "ponyx: error: time limit exceeded (--timeout)\n";
  ssize_t ignored = write(2, msg, sizeof msg - 1);
  (void)ignored;
  _exit(2);
}
}  // namespace

void add_limit_options(CLI::App& sub, Limits& limits) {
  // A number's own text is checked: CLI11 reads "nan" as a double and wraps
  // "-5" into a size_t, and neither is a limit.
  const CLI::Validator seconds(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || !std::isfinite(x) || x < 0 || x > 1e7)
          return "expected a number of seconds from 0 to 10^7, got '" + s + "'";
        return "";
      },
      "SECONDS 0..1e7");
  const CLI::Validator mebibytes(
      [](std::string& s) -> std::string {
        if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
          return "expected a whole number of MiB from 0 to 999999999, got '" + s + "'";
        return "";
      },
      "MIB 0..999999999");
  sub.add_option("--timeout", limits.timeout_seconds, "Give up after SECONDS (exit 2); 0: no limit")
      ->check(seconds);
  sub.add_option("--max-memory", limits.max_memory_mib, "Give up beyond MIB of memory (exit 2); 0: no limit")
      ->check(mebibytes);
}

namespace {
const auto process_start = std::chrono::steady_clock::now();
}

std::chrono::steady_clock::time_point deadline_of(const Limits& limits) {
  if (!(limits.timeout_seconds > 0)) return std::chrono::steady_clock::time_point::max();
  return process_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(limits.timeout_seconds));
}

void disarm_timeout() {
  int nobody = 0;
  if (!reporter.compare_exchange_strong(nobody, 1) && nobody == 2) {
    for (;;) pause();  // the alarm came first: it reports and exits
  }
  itimerval off{};  // (called again on a later error: nothing changes)
  setitimer(ITIMER_REAL, &off, nullptr);
}

void apply_limits(const Limits& limits, double grace) {
  if (limits.timeout_seconds > 0) {
    std::signal(SIGALRM, on_timeout);
    itimerval t{};
    const double seconds = limits.timeout_seconds + grace;
    t.it_value.tv_sec = static_cast<time_t>(seconds);
    t.it_value.tv_usec = static_cast<suseconds_t>((seconds - static_cast<double>(t.it_value.tv_sec)) * 1e6);
    setitimer(ITIMER_REAL, &t, nullptr);
  }
  if (limits.max_memory_mib > 0) {
    rlimit r{};
    r.rlim_cur = r.rlim_max = static_cast<rlim_t>(limits.max_memory_mib) << 20;
    if (setrlimit(RLIMIT_AS, &r) != 0) throw Input_error("--max-memory: cannot set the limit");
    memory_limited = true;
  }
}

void decimal_integers_only(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({})) {
    for (CLI::Option* opt : sub->get_options({})) {
      const std::string type = opt->get_type_name();
      const bool is_unsigned = type.rfind("UINT", 0) == 0, is_int = is_unsigned || type.rfind("INT", 0) == 0;
      if (!is_int) continue;
      opt->transform(CLI::Validator(
          [is_unsigned](std::string& text) -> std::string {
            std::size_t at = 0;
            const bool negative = !text.empty() && text[0] == '-';
            if (!text.empty() && (text[0] == '+' || text[0] == '-')) at = 1;
            const bool digits = at < text.size() && text.find_first_not_of("0123456789", at) == std::string::npos;
            if (!digits)
              return std::string("expected ") + (is_unsigned ? "a non-negative" : "an") + " integer in decimal digits, got '" +
                     text + "'";
            if (negative && is_unsigned && text.find_first_not_of('0', 1) != std::string::npos)
              return "expected a non-negative integer, got '" + text + "'";
            const std::size_t first = std::min(text.find_first_not_of('0', at), text.size() - 1);
            text = (negative ? "-" : "") + text.substr(first);  // 010 is ten
            return "";
          },
          ""));
    }
    decimal_integers_only(*sub);
  }
}

std::string parser_message(std::string what) {
  const std::string value = "Value ", range = " not in range ", to = " to ";
  const auto v = what.find(value), r = what.find(range);
  if (v == std::string::npos || r == std::string::npos || r < v) return what;
  const auto t = what.find(to, r + range.size());
  if (t == std::string::npos) return what;
  auto trim = [](std::string n) {  // std::to_string's 0.000000 -> 0
    if (n.find('.') != std::string::npos) {
      while (!n.empty() && n.back() == '0') n.pop_back();
      if (!n.empty() && n.back() == '.') n.pop_back();
    }
    return n;
  };
  return what.substr(0, v) + "expected " + trim(what.substr(r + range.size(), t - r - range.size())) + " to " +
         trim(what.substr(t + to.size())) + ", got '" + what.substr(v + value.size(), r - v - value.size()) + "'";
}

void add_solver_options(CLI::App& sub, Solver_flags& f) {
  sub.add_option("--method", f.method,
                 "auto | two-robot | online | exact | grid | float-closed-form | float-sampling | float-nlopt | float-newton")
      ->capture_default_str();
  sub.add_option("--bits", f.bits, "Relative width of every enclosure <= 2^-BITS (1..10000)")
      ->capture_default_str();
  add_limit_options(sub, f.limits);
  const CLI::Validator gap(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || !(x >= 1e-300 && x <= 0.5))
          return "expected a number from 1e-300 to 0.5, got '" + s + "'";
        return "";
      },
      "1e-300..0.5");
  sub.add_option("--gap", f.gap, "Method exact: target relative gap of the certified interval")
      ->check(gap)
      ->capture_default_str();
  sub.add_option("--max-nodes", f.max_nodes,
                 "Budget (exit 2 beyond): method exact, branch-and-bound nodes (default 10^6); "
                 "method grid, grid vertices labelled (default 5*10^6, about 1 GB)")
      ->check(ranged(std::size_t{1}, std::size_t{4000000000}));
  sub.add_option("--epsilon", f.epsilon, "Method grid: epsilon' of Theorem 3.2 (a time; exact decimal or p/q)")
      ->capture_default_str();
  sub.add_option("--neighbours", f.neighbours, "Method grid: 4 (the paper's grid) or 8 (with diagonals)")
      ->check(CLI::IsMember({4, 8}))
      ->capture_default_str();
  sub.add_flag("--anytime", f.anytime,
               "Method exact: when --max-nodes or --timeout stops the search, the certified interval "
               "reached with status budget (exit 0) instead of exit 2");
}

void check_bits(int bits) {
  if (bits < 1 || bits > 10000) throw Input_error("--bits: must be between 1 and 10000");
}

namespace {
const char* const float_methods[] = {"float-closed-form", "float-sampling", "float-nlopt", "float-newton"};
}

bool is_float_method(const Solver_flags& f) {
  for (const char* name : float_methods)
    if (f.method == name) return true;
  return false;
}

Method method_of(const Solver_flags& f, bool floats) {
  if (is_float_method(f)) {
    if (floats) return Method::automatic;  // run apart by the command
    throw Input_error("--method: " + f.method +
                      " is a floating-point baseline, for solve and validate only (here: auto, two-robot, "
                      "exact, grid or online)");
  }
  try {
    return parse_method(f.method);
  } catch (const Input_error&) {
    throw Input_error("--method: unknown method '" + f.method + "' (expected auto, two-robot, exact, grid" +
                      (floats ? ", online, float-closed-form, float-sampling, float-nlopt or float-newton)"
                              : " or online)"));
  }
}

Solve_options solve_options_of(const Solver_flags& f) {
  Solve_options o;
  o.bits = f.bits;
  o.deadline = deadline_of(f.limits);
  o.exact.gap = f.gap;
  if (f.max_nodes) o.exact.max_nodes = o.grid.max_nodes = f.max_nodes;
  o.exact.anytime = f.anytime;
  std::string why;
  if (!parse_rational(f.epsilon, o.grid.epsilon_prime, why) || o.grid.epsilon_prime <= 0)
    throw Input_error("--epsilon: expected a positive number, got '" + f.epsilon + "'");
  o.grid.neighbours = f.neighbours;
  return o;
}

Algebraic_output algebraic_level(const std::string& a) {
  return a == "none"        ? Algebraic_output::none
         : a == "parameter" ? Algebraic_output::parameter
                            : Algebraic_output::all;
}

void require_readable_stdin() {
  if (fcntl(0, F_GETFL) == -1)
    throw Input_error(std::string("cannot read standard input: ") + std::strerror(errno));
}

std::string read_input(const std::string& path) {
  std::ostringstream ss;
  if (path == "-") {
    require_readable_stdin();
    ss << std::cin.rdbuf();
    if (std::cin.bad()) throw Input_error("cannot read standard input");
    return ss.str();
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Input_error("FILE: '" + path + "' is a directory, not an instance file");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Input_error("FILE: cannot open '" + path + "'");
  ss << file.rdbuf();
  if (file.bad()) throw Input_error("FILE: cannot read '" + path + "'");
  return ss.str();
}

namespace {
// Writing PATH through a temporary file beside it, renamed at the end, so
// that a failed write leaves no truncated file (and an existing file as it
// was). Devices and pipes (/dev/stdout, /dev/full, a fifo) are written
// directly.
bool write_in_place(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
}
std::string temporary_beside(const std::string& path) { return path + ".ponyx-tmp-" + std::to_string(getpid()); }
}  // namespace

void write_svg(const std::string& path, const std::string& svg, const std::string& option) {
  if (path == "-") {
    std::cout << svg;
    return;
  }
  const auto dot = path.rfind('.');
  std::string ext = dot == std::string::npos || path.find('/', dot) != std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "png" || ext == "pdf") {  // converted by rsvg-convert (Debian librsvg2-bin)
    convert_svg(path, svg, ext, option);
    return;
  }
  if (ext != "svg" && !write_in_place(path))  // a device or a pipe takes SVG whatever its name
    throw Input_error(option + ": ponyx writes .svg, .png or .pdf" +
                      std::string(option == "--output" ? " (or .tikz, .tex)" : "") + ", not '" + path + "'");
  write_file(path, svg, option);
}


void convert_svg(const std::string& path, const std::string& svg, const std::string& format,
                 const std::string& option) {
  // rsvg-convert reads the SVG on its standard input (a pipe: no temporary
  // file) and writes PATH; its exit status decides.
  const bool direct = write_in_place(path);
  const std::string target = direct ? path : temporary_beside(path);
  {  // can it be written at all? (no such directory, no permission: bad usage)
    errno = 0;
    std::ofstream probe(target, std::ios::binary | std::ios::app);
    if (!probe.is_open())
      throw Input_error(option + ": cannot open '" + path + "' for writing" + (errno ? std::string(": ") + std::strerror(errno) : ""));
  }
  int in[2];
  if (pipe(in) != 0) throw Input_error(option + ": cannot start rsvg-convert (pipe)");
  const pid_t pid = fork();
  if (pid < 0) throw Input_error(option + ": cannot start rsvg-convert (fork)");
  if (pid == 0) {
    std::signal(SIGPIPE, SIG_DFL);  // the parent ignores it; rsvg-convert expects the default
    dup2(in[0], 0);
    close(in[0]);
    close(in[1]);
    execlp("rsvg-convert", "rsvg-convert", "-f", format.c_str(), "-o", target.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(in[0]);
  const auto previous = std::signal(SIGPIPE, SIG_IGN);
  std::size_t done = 0;
  while (done < svg.size()) {
    const ssize_t n = write(in[1], svg.data() + done, svg.size() - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  close(in[1]);
  std::signal(SIGPIPE, previous);
  int status = 0;
  waitpid(pid, &status, 0);
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && done == svg.size();
  if (!ok && !direct) std::remove(target.c_str());
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    throw Input_error(option + ": ." + format + " needs rsvg-convert (Debian librsvg2-bin), not found; or name it .svg");
  if (!ok) throw Output_file_error("cannot write the results: rsvg-convert failed (" + path + ")");
  if (!direct && std::rename(target.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(target.c_str());
    throw Output_file_error("cannot write the results: " + std::string(std::strerror(e)) + " (" + path + ")");
  }
}

void write_file(const std::string& path, const std::string& text, const std::string& option) {
  const bool direct = write_in_place(path);
  const std::string target = direct ? path : temporary_beside(path);
  errno = 0;
  std::ofstream f(target, std::ios::binary);
  if (!f.is_open())
    throw Input_error(option + ": cannot open '" + path + "' for writing" + (errno ? std::string(": ") + std::strerror(errno) : ""));
  errno = 0;
  f << text;
  f.close();
  int e = errno;
  bool ok = static_cast<bool>(f);
  if (ok && !direct && std::rename(target.c_str(), path.c_str()) != 0) ok = false, e = errno;
  if (!ok) {
    if (!direct) std::remove(target.c_str());
    throw Output_file_error("cannot write the results: " + std::string(e ? std::strerror(e) : "write failed") + " (" + path + ")");
  }
}

}  // namespace ponyx::cli
