// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx: the command-line tool. Thin: parse arguments, call the library, print.
// Exit status (docs/cli.md): 0 success, 2 bad input or usage, 1 internal failure.
#include <ponyx/batch.hpp>
#include <ponyx/lab/compare.hpp>
#include <ponyx/error.hpp>
#include <ponyx/lab/float_solvers.hpp>
#include <ponyx/lab/paper_claims.hpp>
#include <ponyx/lab/ratio.hpp>
#include <ponyx/svg.hpp>
#include <ponyx/lab/json.hpp>
#include <ponyx/lab/validate.hpp>
#include <ponyx/io.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/version.hpp>

#include <CLI/CLI.hpp>

#include <gmp.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <unistd.h>

#include <csignal>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

namespace {

// ---- resource limits: clear errors instead of hangs, crashes or OOM kills ----
bool memory_limited = false;

[[noreturn]] void out_of_memory() {
  const char* msg = memory_limited ? "ponyx: error: out of memory (--max-memory exceeded)\n"
                                   : "ponyx: internal error: out of memory\n";
  ssize_t ignored = write(2, msg, std::strlen(msg));
  (void)ignored;
  _exit(memory_limited ? 2 : 1);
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

void on_timeout(int) {
  const char msg[] = "ponyx: error: time limit exceeded (--timeout)\n";
  ssize_t ignored = write(2, msg, sizeof msg - 1);
  (void)ignored;
  _exit(2);
}

void apply_limits(double timeout_seconds, std::size_t max_memory_mib) {
  if (timeout_seconds > 0) {
    std::signal(SIGALRM, on_timeout);
    itimerval t{};
    t.it_value.tv_sec = static_cast<time_t>(timeout_seconds);
    t.it_value.tv_usec = static_cast<suseconds_t>((timeout_seconds - t.it_value.tv_sec) * 1e6);
    setitimer(ITIMER_REAL, &t, nullptr);
  }
  if (max_memory_mib > 0) {
    rlimit r{};
    r.rlim_cur = r.rlim_max = static_cast<rlim_t>(max_memory_mib) << 20;
    if (setrlimit(RLIMIT_AS, &r) != 0) throw ponyx::Input_error("--max-memory: cannot set the limit");
    memory_limited = true;
  }
}

std::string read_input(const std::string& path) {
  std::ostringstream ss;
  if (path == "-") {
    ss << std::cin.rdbuf();
    return ss.str();
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ponyx::Input_error("FILE: cannot open '" + path + "'");
  ss << file.rdbuf();
  return ss.str();
}

}  // namespace

int main(int argc, char** argv) {
  mp_set_memory_functions(gmp_alloc, gmp_realloc, gmp_free);
  CLI::App app{"ponyx: certified optimal message delivery by robots with different speeds"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("ponyx ") + ponyx::version());

  std::string file, method = "auto", algebraic = "all", shard = "0/1";
  int bits = 64;
  double timeout = 0;
  std::size_t max_memory = 0;
  unsigned threads = 0;
  double gap = 1e-9;
  std::size_t max_nodes = 0;  // 0: each method's default
  std::string epsilon = "1/10";
  int neighbours = 4;
  bool progress = false;
  bool stats = false;
  CLI::App* solve = app.add_subcommand("solve", "Solve one JSON instance; print the JSON result");
  solve->add_option("FILE", file, "Instance file (JSON), or - for standard input")->required();
  std::string svg_out;
  solve->add_option("--svg", svg_out, "Also draw the solution into OUT.svg");
  std::string plot_out, plot_title;
  CLI::App* plot = app.add_subcommand("plot", "Solve a JSON instance and draw it: ponyx plot FILE -o OUT.svg");
  plot->add_option("FILE", file, "Instance file (JSON), or - for standard input")->required();
  plot->add_option("-o,--output", plot_out, "SVG file to write")->required();
  plot->add_option("--title", plot_title, "Heading of the picture");
  CLI::App* batch = app.add_subcommand(
      "batch", "Solve JSON Lines from standard input; one result line per input line, in order");
  for (CLI::App* sub : {solve, batch, plot}) {
    sub->add_option("--method", method,
                    "auto | two-robot | online | exact | grid | float-closed-form | float-sampling | float-nlopt | float-newton")
        ->capture_default_str();
    sub->add_option("--bits", bits, "Relative width of every enclosure <= 2^-BITS (1..10000)")
        ->capture_default_str();
    sub->add_option("--timeout", timeout, "Give up after SECONDS (exit 2); 0: no limit")
        ->check(CLI::Range(0.0, 1e7));
    sub->add_option("--max-memory", max_memory, "Give up beyond MIB of memory (exit 2); 0: no limit");
    sub->add_option("--gap", gap, "Method exact: target relative gap of the certified interval")
        ->check(CLI::Range(1e-30, 0.5))
        ->capture_default_str();
    sub->add_option("--max-nodes", max_nodes,
                    "Budget (exit 2 beyond): method exact, branch-and-bound nodes (default 10^6); "
                    "method grid, grid vertices labelled (default 5*10^6, about 1 GB)")
        ->check(CLI::Range(std::size_t{1}, std::size_t{4000000000}));
    sub->add_option("--epsilon", epsilon, "Method grid: epsilon' of Theorem 3.2 (a time; exact decimal or p/q)")
        ->capture_default_str();
    sub->add_option("--neighbours", neighbours, "Method grid: 4 (the paper's grid) or 8 (with diagonals)")
        ->check(CLI::IsMember({4, 8}))
        ->capture_default_str();
  }
  solve->add_option("--algebraic", algebraic,
                    "Defining polynomials for: all values, the parameter only, or none")
      ->check(CLI::IsMember({"all", "parameter", "none"}))
      ->capture_default_str();
  std::string batch_algebraic = "none";
  batch->add_option("--algebraic", batch_algebraic, "all | parameter | none")
      ->check(CLI::IsMember({"all", "parameter", "none"}))
      ->capture_default_str();
  batch->add_option("--threads", threads, "Worker threads (0: all cores)")->capture_default_str();
  batch->add_option("--shard", shard, "Process only lines L with (L-1) % N == I, as I/N")
      ->capture_default_str();
  batch->add_flag("--progress", progress, "Progress on stderr (default when stderr is a terminal)");
  for (CLI::App* sub : {solve, batch})
    sub->add_flag("--stats", stats,
                  "Add each method's counters to the result (two-robot: exact_fallbacks, "
                  "filter_evaluations); batch: a summary line on stderr");
  CLI::App* ratio = app.add_subcommand("ratio", "Certified competitive ratio T_online / T_opt");
  ratio->add_option("FILE", file, "Instance file (JSON), or - for standard input")->required();
  ratio->add_option("--bits", bits, "Relative width of the enclosures <= 2^-BITS")->capture_default_str();
  ponyx::Worst_case_options wc;
  CLI::App* worst = app.add_subcommand(
      "worst-case", "Search instances for the largest ratio T_online / T_opt (random restarts + BOBYQA)");
  worst->add_option("--robots", wc.robots, "Number of robots (2..8)")->capture_default_str();
  worst->add_option("--trials", wc.trials, "Random restarts")->capture_default_str();
  worst->add_option("--seed", wc.seed, "Random seed")->capture_default_str();
  worst->add_option("--evaluations", wc.evaluations, "Objective evaluations per restart")
      ->capture_default_str();
  std::string solver, instances_file, family = "uniform", output = "validation-report";
  std::size_t random_count = 0;
  std::uint64_t seed = 1;
  CLI::App* validate = app.add_subcommand(
      "validate", "Compare a float-... solver with the certified engine; write a report");
  validate->add_option("--solver", solver, "float-closed-form | float-sampling | float-nlopt | float-newton")->required();
  auto* files = validate->add_option("--instances", instances_file, "JSON Lines file of instances");
  auto* randoms = validate->add_option("--random", random_count, "Number of generated instances");
  files->excludes(randoms);
  validate->add_option("--seed", seed, "Seed of the generated instances")->capture_default_str();
  validate->add_option("--family", family,
                       "uniform | fast-solo-boundary | slow-solo-boundary | tangency | v-near-1 | "
                       "v-large | large-offset | tiny-scale | near-coincident | near-line")
      ->capture_default_str();
  validate->add_option("--output", output, "Report prefix: PREFIX.json, PREFIX.md, PREFIX.svg")
      ->capture_default_str();
  CLI::App* generate = app.add_subcommand(
      "generate", "Print generated two-robot instances of a validation family as JSON Lines");
  generate->add_option("--family", family, "Family (see validate --help)")->capture_default_str();
  generate->add_option("--random", random_count, "Number of instances")->required();
  generate->add_option("--seed", seed, "Seed")->capture_default_str();
  ponyx::Paper_claims_options pc;
  std::string claims_out = "validation/paper-claims.md";
  CLI::App* claims = app.add_subcommand("paper-claims", "Recompute the paper's numeric claims; write a Markdown report");
  claims->add_option("--random", pc.random_two_robot, "Random two-robot instances for Theorem 4.1")->capture_default_str();
  claims->add_option("--random-n", pc.random_n_robot, "Random instances per n for Theorem 4.3")->capture_default_str();
  claims->add_option("--seed", pc.seed, "Seed")->capture_default_str();
  claims->add_option("--output", claims_out, "Report file")->capture_default_str();
  ponyx::Compare_options cmp;
  std::string cmp_out = "validation/method-comparison.md", cmp_eps = "1";
  CLI::App* compare = app.add_subcommand(
      "compare", "Online and grid against the exact n-robot optimum on random instances; write a Markdown report");
  compare->add_option("--robots", cmp.robots, "Values of n")->capture_default_str();
  compare->add_option("--random", cmp.instances, "Instances per n")->capture_default_str();
  compare->add_option("--seed", cmp.seed, "Seed")->capture_default_str();
  compare->add_option("--epsilon", cmp_eps, "eps' of the grid runs")->capture_default_str();
  compare->add_option("--output", cmp_out, "Report file")->capture_default_str();
  for (CLI::App* sub : {ratio, worst, validate, generate, claims, compare}) {
    sub->add_option("--timeout", timeout, "Give up after SECONDS (exit 2); 0: no limit")
        ->check(CLI::Range(0.0, 1e7));
    sub->add_option("--max-memory", max_memory, "Give up beyond MIB of memory (exit 2); 0: no limit");
  }

  auto is_command = [&app](const std::string& name) {
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
      if (sub->check_name(name)) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !is_command(argv[1])) {
    std::cerr << "ponyx: error: unknown command '" << argv[1] << "' (try ponyx --help)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  try {
    apply_limits(timeout, max_memory);
    const bool float_method = method.rfind("float-", 0) == 0;
    ponyx::Method m = float_method ? ponyx::Method::automatic : ponyx::parse_method(method);
    auto level = [](const std::string& a) {
      return a == "none"        ? ponyx::Algebraic_output::none
             : a == "parameter" ? ponyx::Algebraic_output::parameter
                                : ponyx::Algebraic_output::all;
    };
    if (bits < 1 || bits > 10000) throw ponyx::Input_error("--bits: must be between 1 and 10000");
    auto set_method_options = [&](ponyx::Solve_options& o) {
      o.exact.gap = gap;
      if (max_nodes) o.exact.max_nodes = o.grid.max_nodes = max_nodes;
      std::string why;
      if (!ponyx::parse_rational(epsilon, o.grid.epsilon_prime, why) || o.grid.epsilon_prime <= 0)
        throw ponyx::Input_error("--epsilon: expected a positive number, got '" + epsilon + "'");
      o.grid.neighbours = neighbours;
    };
    if (solve->parsed() && float_method) {
      ponyx::Instance instance = ponyx::parse_instance(read_input(file));
      std::cout << ponyx::to_json(ponyx::solve_float(method, instance), method) << '\n';
    } else if (claims->parsed()) {
      std::string md = ponyx::paper_claims_markdown(ponyx::check_paper_claims(pc), pc);
      std::ofstream f(claims_out);
      if (!(f << md)) throw ponyx::Input_error("--output: cannot write '" + claims_out + "'");
      std::cout << md;
    } else if (compare->parsed()) {
      std::string why;
      if (!ponyx::parse_rational(cmp_eps, cmp.epsilon_prime, why))
        throw ponyx::Input_error("--epsilon: expected a number, got '" + cmp_eps + "'");
      std::string md = ponyx::compare_markdown(ponyx::compare_methods(cmp), cmp);
      std::ofstream f(cmp_out);
      if (!(f << md)) throw ponyx::Input_error("--output: cannot write '" + cmp_out + "'");
      std::cout << md;
    } else if (generate->parsed()) {
      if (random_count > 10000000) throw ponyx::Input_error("--random: at most 10^7");
      for (const ponyx::Instance& in : ponyx::make_family(family, random_count, seed))
        std::cout << ponyx::to_json(in, -1) << '\n';
    } else if (validate->parsed()) {
      std::vector<ponyx::Instance> instances;
      std::string source;
      if (!instances_file.empty()) {
        std::istringstream lines(read_input(instances_file));
        std::size_t n = 0;
        for (std::string line; std::getline(lines, line);) {
          ++n;
          if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
          try {
            instances.push_back(ponyx::parse_instance(line));
          } catch (const ponyx::Input_error& e) {
            throw ponyx::Input_error(instances_file + ":" + std::to_string(n) + ": " + e.what());
          }
        }
        source = instances_file;
      } else {
        if (random_count == 0 || random_count > 10000000)
          throw ponyx::Input_error("validate: give --instances FILE or --random N (1..10^7)");
        instances = ponyx::make_family(family, random_count, seed);
        source = "family " + family + ", seed " + std::to_string(seed);
      }
      ponyx::Validation_report rep = ponyx::validate(instances, solver, source);
      ponyx::write_report(rep, output);
      const auto& s = rep.summary;
      std::cout << "validate: " << s.instances << " instances, " << s.failures << " failures, "
                << s.case_mismatches << " wrong cases, max relative error " << s.max_rel_error
                << "; report in " << output << ".{json,md,svg}\n";
    } else if (plot->parsed()) {
      ponyx::Instance instance = ponyx::parse_instance(read_input(file));
      ponyx::Solve_options options;
      options.bits = bits;
      options.algebraic = ponyx::Algebraic_output::none;
      set_method_options(options);
      ponyx::Result r = ponyx::solve(instance, m, options);
      std::ofstream svg(plot_out);
      if (!(svg << ponyx::render_svg(instance, r, {plot_title})))
        throw ponyx::Input_error("--output: cannot write '" + plot_out + "'");
      std::cerr << "ponyx: wrote " << plot_out << " (" << r.method << ", T = " << r.delivery_time.value << ")\n";
    } else if (solve->parsed()) {
      ponyx::Instance instance = ponyx::parse_instance(read_input(file));
      ponyx::Solve_options options;
      options.bits = bits;
      options.algebraic = level(algebraic);
      options.statistics = stats;
      set_method_options(options);
      ponyx::Result r = ponyx::solve(instance, m, options);
      if (!svg_out.empty()) {
        std::ofstream svg(svg_out);
        if (!(svg << ponyx::render_svg(instance, r)))
          throw ponyx::Input_error("--svg: cannot write '" + svg_out + "'");
      }
      std::cout << ponyx::to_json(r) << '\n';
    } else if (ratio->parsed()) {
      ponyx::Solve_options options;
      options.bits = bits;
      options.algebraic = ponyx::Algebraic_output::none;
      std::cout << ponyx::to_json(ponyx::competitive_ratio(ponyx::parse_instance(read_input(file)), options))
                << '\n';
    } else if (worst->parsed()) {
      std::cout << ponyx::to_json(ponyx::worst_case_search(wc)) << '\n';
    } else if (batch->parsed()) {
      ponyx::Batch_options options;
      options.method = m;
      options.solve.bits = bits;
      options.solve.algebraic = level(batch_algebraic);
      options.solve.statistics = stats;
      set_method_options(options.solve);
      options.threads = threads;
      options.progress = progress || isatty(2);
      auto slash = shard.find('/');
      try {
        if (slash == std::string::npos) throw std::invalid_argument(shard);
        options.shard_index = std::stoul(shard.substr(0, slash));
        options.shard_count = std::stoul(shard.substr(slash + 1));
      } catch (const std::exception&) {
        throw ponyx::Input_error("--shard: expected I/N, got '" + shard + "'");
      }
      std::ios::sync_with_stdio(false);
      const auto start = std::chrono::steady_clock::now();
      ponyx::Batch_stats st = ponyx::run_batch(std::cin, std::cout, options);
      if (stats) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cerr << "ponyx batch: " << st.lines << " lines, " << st.solved << " results, " << st.errors
                  << " errors, " << st.exact_fallbacks << " results with an exact fallback, "
                  << (s > 0 ? static_cast<double>(st.lines) / s : 0.0) << " lines/s\n";
      }
    }
    return 0;
  } catch (const ponyx::Input_error& e) {
    std::cerr << "ponyx: error: " << e.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    out_of_memory();
  } catch (const std::exception& e) {
    std::cerr << "ponyx: internal error: " << e.what() << '\n';
    return 1;
  }
}
