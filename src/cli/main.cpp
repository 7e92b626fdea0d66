// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx: the command-line tool. Thin: parse arguments, call the library, print.
// One file per command (cmd_*.cpp). Exit status (docs/cli.md): 0 success,
// 2 bad input or usage, 1 internal failure.
#include "cli/cli.hpp"

#include <ponyx/error.hpp>
#include <ponyx/version.hpp>

#include <gmp.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <vector>

namespace {

// ---- out of memory: a clear error instead of GMP's abort or an OOM kill ----
[[noreturn]] void out_of_memory() {
  const char* msg = ponyx::cli::memory_limited ? "ponyx: error: out of memory (--max-memory exceeded)\n"
                                               : "ponyx: internal error: out of memory\n";
  ssize_t ignored = write(2, msg, std::strlen(msg));
  (void)ignored;
  _exit(ponyx::cli::memory_limited ? 2 : 1);
}
// GMP aborts when an allocation fails; these report it and exit instead.
void* gmp_alloc(std::size_t n) {
  void* p = std::malloc(n);
  if (!p) out_of_memory();
  return p;
}
void* gmp_realloc(void* p, std::size_t, std::size_t n) {
  void* q = std::realloc(p, n);
  if (!q) out_of_memory();
  return q;
}
void gmp_free(void* p, std::size_t) { std::free(p); }

}  // namespace

int main(int argc, char** argv) {
  namespace cli = ponyx::cli;
  mp_set_memory_functions(gmp_alloc, gmp_realloc, gmp_free);
  CLI::App app{"ponyx: certified optimal message delivery by robots with different speeds"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("ponyx ") + ponyx::version() + " (" + ponyx::dependency_versions() + ")");
  const std::vector<cli::Command> commands = {
      cli::add_solve(app),    cli::add_plot(app),     cli::add_batch(app),
      cli::add_ratio(app),    cli::add_worst_case(app), cli::add_validate(app),
      cli::add_generate(app), cli::add_paper_claims(app), cli::add_compare(app),
      cli::add_merge(app),    cli::add_graph(app),      cli::add_serve(app),
      cli::add_relay_family(app)};

  cli::decimal_integers_only(app);
  // A closed pipe is a write error (exit 1, "cannot write the results"),
  // not a silent death by SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);

  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const cli::Command& c : commands) known = known || c.app->check_name(argv[1]);
    if (!known) {
      std::cerr << "ponyx: error: unknown command '" << argv[1] << "' (try ponyx --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {  // one line, as ponyx's own messages
    std::string what = e.what();
    // CLI11's "Could not convert: --bits = abc" in ponyx's words.
    const std::string prefix = "Could not convert: ";
    if (const auto eq = what.find(" = "); what.rfind(prefix, 0) == 0 && eq != std::string::npos)
      what = what.substr(prefix.size(), eq - prefix.size()) + ": expected a number, got '" +
             what.substr(eq + 3) + "'";
    what = cli::parser_message(what);
    for (char& c : what)
      if (c == '\n') c = ' ';
    std::cerr << "ponyx: error: " << what << " (try ponyx --help)\n";
    return 2;
  }

  try {
    errno = 0;
    for (const cli::Command& c : commands)
      if (c.app->parsed()) c.run();
    cli::disarm_timeout();
    std::cout.flush();
    if (!std::cout) throw ponyx::Output_error(errno);
    if (!std::cerr) return 1;  // a summary or a result on standard error was lost
    return 0;
  } catch (const cli::Validation_failed& e) {
    cli::disarm_timeout();
    std::cout.flush();
    std::cerr << "ponyx: error: " << e.what() << '\n';
    return 3;
  } catch (const cli::Output_file_error& e) {
    cli::disarm_timeout();
    std::cerr << "ponyx: error: " << e.what() << '\n';
    return 1;
  } catch (const ponyx::Output_error& e) {
    cli::disarm_timeout();
    std::cerr << "ponyx: error: " << e.what() << " (standard output)\n";
    return 1;
  } catch (const ponyx::Input_error& e) {
    cli::disarm_timeout();
    std::cerr << "ponyx: error: " << e.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    out_of_memory();
  } catch (const std::exception& e) {
    cli::disarm_timeout();
    std::cerr << "ponyx: internal error: " << e.what() << '\n';
    return 1;
  }
}
