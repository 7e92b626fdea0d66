// SPDX-License-Identifier: LGPL-3.0-or-later
// The ponyx command line on the bundled data and on every kind of bad input
// (docs/cli.md: exit 0 success, 2 bad input or usage with a message on stderr).
#include <ponyx/version.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Cli_run {
  int status;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

Cli_run run(const std::string& args, const std::string& stdin_text = "") {
  // ctest runs each test in its own process, in parallel: the file names
  // carry the process id.
  static int counter = 0;
  std::string base = std::string(PONYX_TEST_TMP) + "/cli" + std::to_string(getpid()) + "-" +
                     std::to_string(counter++);
  std::ofstream(base + ".in") << stdin_text;
  std::string cmd = std::string(PONYX_CLI) + " " + args + " <" + base + ".in >" + base +
                    ".out 2>" + base + ".err";
  int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(base + ".out"), slurp(base + ".err")};
}

// The tool with shell redirections of its own (REDIRECT replaces the usual
// stdin/stdout files, e.g. ">/dev/full" or "<&-"); stderr is captured.
Cli_run run_redirected(const std::string& args, const std::string& redirect) {
  static int counter = 0;
  std::string base = std::string(PONYX_TEST_TMP) + "/clir" + std::to_string(getpid()) + "-" +
                     std::to_string(counter++);
  std::string cmd = std::string(PONYX_CLI) + " " + args + " " + redirect + " 2>" + base + ".err";
  int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, "", slurp(base + ".err")};
}

std::string data(const std::string& name) { return std::string(PONYX_DATA_DIR) + "/" + name; }
std::string tmp(const std::string& name) {
  return std::string(PONYX_TEST_TMP) + "/" + std::to_string(getpid()) + "-" + name;
}

TEST(Cli, SolvesBundledExample) {
  Cli_run r = run("solve " + data("instances/example-4-2.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["method"], "two-robot");
  EXPECT_EQ(j["certified"], true);
  EXPECT_EQ(j["case"], "tangent");
  EXPECT_NEAR(j["delivery_time"]["value"].get<double>(), 3 - std::sqrt(2.0), 1e-15);
  EXPECT_EQ(j["chain"], nlohmann::json::array({"slow", "fast"}));
  EXPECT_NEAR(j["handovers"][0]["point"]["x"]["value"].get<double>(), std::sqrt(2.0) - 1, 1e-15);
}

// Every bundled instance has its result in data/expected, and `ponyx solve`
// prints it byte for byte (a change of output is a change of that file:
// scripts/update-expected.sh; the values' correctness is checked elsewhere,
// see data/expected/README.md).
TEST(Cli, BundledInstancesMatchExpectedByteForByte) {
  std::size_t compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(data("instances"))) {
    if (entry.path().extension() != ".json") continue;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    Cli_run r = run("solve " + entry.path().string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, slurp(data("expected/" + name)));
    ++compared;
  }
  EXPECT_GE(compared, 7u);
}

TEST(Cli, StdinBitsAndMethods) {
  std::string in = slurp(data("instances/math-6-oval.json"));
  Cli_run r = run("solve - --bits 200 --method two-robot", in);
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["delivery_time"]["lower"].get<std::string>().size(), 60u);
  Cli_run a = run("solve - --method auto", in);
  EXPECT_EQ(a.status, 0);
}

TEST(Cli, BadInputExitsTwoWithAMessage) {
  const std::string robots = R"("robots":[{"position":[0,0],"speed":1},{"position":[1,1],"speed":2}])";
  struct Bad {
    std::string args, input, expect;
  };
  std::vector<Bad> bad = {
      {"solve -", "{not json", "malformed JSON"},
      {"solve -", "", "malformed JSON"},
      {"solve -", R"({"source":[0,0],"destination":[1,0],)" + robots + "} x", "malformed JSON"},
      {"solve -", R"({"source":[NaN,0],"destination":[1,0],)" + robots + "}", "malformed JSON"},
      {"solve -", R"({"source":["NaN",0],"destination":[1,0],)" + robots + "}", "source[0]"},
      {"solve -", R"({"source":[0,0],"destination":["Infinity",0],)" + robots + "}", "destination[0]"},
      {"solve -", R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":-1}]})", "robots[0].speed: must be positive"},
      {"solve -", R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":0}]})", "robots[0].speed: must be positive"},
      {"solve -", R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0]}]})", "robots[0].speed: missing"},
      {"solve -", R"({"source":[0,0],)" + robots + "}", "destination: missing"},
      {"solve -", R"({"source":[0,0,1],"destination":[1,0],)" + robots + "}", "source: expected [x, y]"},
      {"solve -", std::string(5000, '[') + std::string(5000, ']'), "nested deeper"},
      {"solve -", R"({"source":[0,0],"destination":["1e99999",0],)" + robots + "}", "exponent"},
      {"solve /nonexistent/file.json", "", "cannot open"},
      {"solve - --method teleport", "{}", "unknown method"},
      {"solve - --bits 0", R"({"source":[0,0],"destination":[1,0],)" + robots + "}", "--bits"},
      {"solve - --bits 10001", R"({"source":[0,0],"destination":[1,0],)" + robots + "}", "--bits"},
      {"solve - --bits many", "{}", "bits"},
      {"solve - --method two-robot",
       R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1}]})", "exactly 2 robots"},
      {"", "", "subcommand"},
      {"frobnicate", "", "frobnicate"},
      {"solve", "", "FILE"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.args + " <<< " + b.input.substr(0, 80));
    Cli_run r = run(b.args, b.input);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(b.expect), std::string::npos) << "stderr: " << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(Cli, ResourceLimitsAreCleanErrors) {
  // A grid of spacing |SD|/20000 takes seconds to label: a tiny --timeout
  // stops the run cleanly.
  std::string oval = slurp(data("instances/math-6-oval.json"));
  Cli_run t = run("solve - --method grid --epsilon 1/1000 --max-nodes 4000000 --timeout 0.2", oval);
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("time limit exceeded"), std::string::npos) << t.err;
#ifndef PONYX_UNDER_SANITIZER  // ASan needs terabytes of address space: no RLIMIT_AS
  // 300000 robots do not fit in 64 MiB: a clean error, not a crash.
  std::string many = R"({"source":[0,0],"destination":[1,0],"robots":[)";
  for (int i = 0; i < 300000; ++i) many += std::string(i ? "," : "") + R"({"position":[1,2],"speed":"1/3"})";
  many += "]}";
  Cli_run m = run("solve - --max-memory 64", many);
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("out of memory (--max-memory"), std::string::npos) << m.err;
#endif
  EXPECT_EQ(run("solve - --timeout -1", oval).status, 2);
  EXPECT_EQ(run("solve - --bits 10001", oval).status, 2);
  // batch at its --timeout: the results finished so far, then the error.
  std::string lines;
  for (int i = 0; i < 3; ++i) lines += R"({"source":[0,0],"destination":[3,0],"robots":[{"position":[0,1],"speed":1}]})" "\n";
  // seconds of grid search (tests/test_batch.cpp's slow line)
  const std::string slow = R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1},)"
                           R"({"position":[0,5],"speed":3},{"position":[50,50],"speed":"1/1000"})";
  Cli_run b = run("batch --method grid --threads 2 --timeout 0.5", lines + slow + "]}\n" + lines);
  EXPECT_EQ(b.status, 2);
  EXPECT_EQ(std::count(b.out.begin(), b.out.end(), '\n'), 3) << b.out;
  EXPECT_NE(b.err.find("time limit exceeded (--timeout) after 3 result lines (the last for input line 3)"),
            std::string::npos) << b.err;
}

TEST(Cli, AlgebraicOption) {
  std::string in = slurp(data("instances/math-6-oval.json"));
  auto all = nlohmann::json::parse(run("solve - --algebraic all", in).out);
  auto par = nlohmann::json::parse(run("solve - --algebraic parameter", in).out);
  auto none = nlohmann::json::parse(run("solve - --algebraic none", in).out);
  EXPECT_TRUE(all["delivery_time"].contains("algebraic"));
  EXPECT_TRUE(all["handovers"][0]["point"]["x"].contains("algebraic"));
  EXPECT_FALSE(par["delivery_time"].contains("algebraic"));
  EXPECT_TRUE(par["parameter"]["value"].contains("algebraic"));
  EXPECT_FALSE(none["parameter"]["value"].contains("algebraic"));
  // The enclosures come from different proofs (none: the filtered fast
  // path; otherwise the exact kernel), so they intersect; both round outward
  // from far tighter intervals, so here they print the same digits.
  EXPECT_EQ(all["delivery_time"]["lower"], none["delivery_time"]["lower"]);
  EXPECT_EQ(all["delivery_time"]["upper"], none["delivery_time"]["upper"]);
  EXPECT_EQ(run("solve - --algebraic some", in).status, 2);
}

TEST(Cli, StatsOption) {
  std::string in = slurp(data("instances/math-6-oval.json"));
  auto plain = nlohmann::json::parse(run("solve - --algebraic none", in).out);
  EXPECT_FALSE(plain.contains("statistics"));  // unchanged output without --stats
  Cli_run r = run("solve - --algebraic none --stats", in);
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["statistics"]["exact_fallbacks"], 0);
  EXPECT_GT(j["statistics"]["filter_evaluations"], 0);
  // Polynomials requested: still the filtered path (no fallback), with s's
  // polynomial from the critical polynomial's factors.
  auto described = nlohmann::json::parse(run("solve - --algebraic parameter --stats", in).out);
  EXPECT_EQ(described["statistics"]["exact_fallbacks"], 0);
  EXPECT_TRUE(described["parameter"]["value"].contains("algebraic"));
  // batch: statistics per line and a summary on stderr.
  std::string lines;
  for (int i = 0; i < 3; ++i) lines += nlohmann::json::parse(in).dump() + "\n";
  Cli_run b = run("batch --stats --threads 2", lines);
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(b.err.find("3 lines, 3 results, 0 errors, 0 results with an exact fallback"),
            std::string::npos) << b.err;
  EXPECT_NE(b.out.find("\"exact_fallbacks\":0"), std::string::npos);
}

TEST(Cli, RatioAndWorstCase) {
  Cli_run r = run("ratio " + data("instances/example-4-2.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["ratio"]["value"].get<double>(), (5 + 4 * std::sqrt(2.0)) / 7, 1e-15);
  EXPECT_EQ(j["optimum"]["case"], "tangent");
  Cli_run w = run("worst-case --trials 1 --evaluations 10 --seed 5");
  ASSERT_EQ(w.status, 0) << w.err;
  auto k = nlohmann::json::parse(w.out);
  EXPECT_TRUE(k.contains("instance"));
  EXPECT_LE(k["ratio"]["value"].get<double>(), (5 + 4 * std::sqrt(2.0)) / 7 + 1e-12);
  EXPECT_EQ(run("worst-case --robots 9").status, 2);
  EXPECT_EQ(run("ratio " + data("instances/source-is-destination.json")).status, 2);
}

TEST(Cli, SvgOutput) {
  std::string out = std::string(PONYX_TEST_TMP) + "/oval.svg";
  Cli_run r = run("solve " + data("instances/math-6-oval.json") + " --svg " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  std::string svg = slurp(out);
  EXPECT_NE(svg.find("class=\"boundary-F\""), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(run("solve " + data("instances/math-6-oval.json") + " --svg /nonexistent/dir/x.svg").status, 2);
}

TEST(Cli, HelpAndVersionExitZero) {
  EXPECT_EQ(run("--help").status, 0);
  EXPECT_EQ(run("solve --help").status, 0);
  Cli_run v = run("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("ponyx"), std::string::npos);
  EXPECT_NE(v.out.find(ponyx::version()), std::string::npos);  // one version source
  for (const char* lib : {"CGAL 5.", "GMP 6.", "MPFR 4.", "MPFI 1.", "Boost 1."})
    EXPECT_NE(v.out.find(lib), std::string::npos) << v.out;
}

// validate --results: answers from elsewhere (here ponyx's own, then three
// spoiled), --fail-on wrong for CI: exit 3 and the counts.
TEST(Cli, ValidateResultsOfAnotherSolver) {
  std::string instances, right, spoiled;
  for (int i = 0; i < 20; ++i) {
    const std::string line = R"({"source":[0,0],"destination":[)" + std::to_string(3 + i) +
                             R"(,1],"robots":[{"position":[0,)" + std::to_string(i % 3) +
                             R"(],"speed":1},{"position":[2,2],"speed":")" + std::to_string(2 + i % 3) + R"("}]})";
    instances += line + "\n";
  }
  std::ofstream(tmp("inst.jsonl")) << instances;
  Cli_run b = run("batch", instances);
  ASSERT_EQ(b.status, 0);
  std::ofstream(tmp("right.jsonl")) << b.out;
  Cli_run ok = run("validate --instances " + tmp("inst.jsonl") + " --results " + tmp("right.jsonl") +
                   " --fail-on wrong --output " + tmp("right"));
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("0 failures, 0 wrong"), std::string::npos) << ok.out;
  std::istringstream lines(b.out);
  int k = 0;
  for (std::string l; std::getline(lines, l); ++k)
    spoiled += k < 3 ? std::string(R"({"delivery_time": 1e-3})") + "\n" : l + "\n";
  std::ofstream(tmp("spoiled.jsonl")) << spoiled;
  Cli_run bad = run("validate --instances " + tmp("inst.jsonl") + " --results " + tmp("spoiled.jsonl") +
                    " --fail-on wrong --output " + tmp("spoiled"));
  EXPECT_EQ(bad.status, 3);
  EXPECT_NE(bad.err.find("ponyx: error: validate: 3 wrong answers, 0 failures (--fail-on wrong)"),
            std::string::npos) << bad.err;
  EXPECT_EQ(run("validate --results " + tmp("spoiled.jsonl")).status, 2);  // needs --instances
}

// batch reads a file argument and writes -o FILE (standard input and output
// by default); a write error names the file.
TEST(Cli, BatchFileArgumentAndOutputFile) {
  const std::string in = tmp("lines.jsonl"), out = tmp("results.jsonl");
  std::ofstream(in) << R"({"source":[0,0],"destination":[3,0],"robots":[{"position":[0,1],"speed":1}]})" "\n{bad\n";
  Cli_run piped = run("batch", slurp(in));
  Cli_run file = run("batch " + in + " -o " + out);
  EXPECT_EQ(file.status, 0) << file.err;
  EXPECT_EQ(file.out, "");
  EXPECT_EQ(slurp(out), piped.out);
  EXPECT_EQ(std::count(piped.out.begin(), piped.out.end(), '\n'), 2);
  Cli_run full = run("batch " + in + " -o /dev/full");
  EXPECT_EQ(full.status, 1);
  EXPECT_NE(full.err.find("cannot write the results: No space left on device (/dev/full)"), std::string::npos)
      << full.err;
  EXPECT_EQ(run("batch /nonexistent.jsonl").status, 2);
  EXPECT_EQ(run("batch --threads 4000000001", slurp(in)).status, 2);  // was SIGABRT (found by fuzz_cli)
  EXPECT_NE(run("batch " + std::string(PONYX_TEST_TMP)).err.find("is a directory"), std::string::npos);
}

// Surprises that did the wrong thing silently (each exit 0 before): a float
// baseline drawn or batched as the certified answer, an SVG written to a
// file named "-" or into x.jpg; and the argument parser's own wording.
// Point sets through the command line: solve and batch print the same
// result (the DOM and the compact writer), plot draws the other points.
// `solve` of a bundled file (with `options`), the same instance as a `batch`
// line giving the same result, and `plot` drawing `marker`; the solve's result.
nlohmann::json solve_batch_and_plot(const std::string& name, const std::string& options, const std::string& marker) {
  const Cli_run s = run("solve " + data(name) + options);
  EXPECT_EQ(s.status, 0) << s.err;
  if (s.status != 0) return {};
  const auto doc = nlohmann::json::parse(s.out);
  const Cli_run b = run("batch", nlohmann::json::parse(slurp(data(name))).dump() + "\n");
  EXPECT_EQ(b.status, 0) << b.err;
  if (b.status == 0) {
    auto line = nlohmann::json::parse(b.out);
    line.erase("line");
    EXPECT_EQ(line, doc) << name;
  }
  const Cli_run p = run("plot " + data(name) + " -o -");
  EXPECT_EQ(p.status, 0) << p.err;
  EXPECT_NE(p.out.find(marker), std::string::npos) << name;
  return doc;
}

TEST(Cli, PointSetsInSolveBatchAndPlot) {
  for (const char* name : {"point-sets/two-sources.json", "point-sets/three-destinations.json"}) {
    const auto doc = solve_batch_and_plot(name, " --algebraic none", "-choice\"");
    EXPECT_TRUE(doc.contains("source_choice") || doc.contains("destination_choice")) << name;
    EXPECT_TRUE(doc.contains("point_sets")) << name;
  }
  const Cli_run online = run("solve " + data("point-sets/two-sources.json") + " --method online");
  EXPECT_EQ(online.status, 2);
  EXPECT_NE(online.err.find("online: Algorithm 4 takes a single source and destination"), std::string::npos) << online.err;
}

// Regions and obstacles: solve, batch and plot take them; every method and
// tool that cannot take them refuses (exit 2) instead of ignoring them.
TEST(Cli, RegionsAndObstaclesInSolveBatchPlotAndRefusals) {
  solve_batch_and_plot("regions/two-regions.json", "", "source-region");
  solve_batch_and_plot("obstacles/city-block.json", "", "class=\"obstacle\"");
  const Cli_run two = run("solve " + data("regions/two-regions.json") + " --method two-robot");
  EXPECT_EQ(two.status, 0) << two.err;
  for (const std::string& c : {std::string("solve ") + data("regions/two-regions.json") + " --method grid",
                               std::string("solve ") + data("regions/two-regions.json") + " --method online",
                               std::string("solve ") + data("regions/two-regions.json") + " --method float-newton",
                               std::string("solve ") + data("obstacles/far-obstacle.json") + " --method float-closed-form",
                               std::string("solve ") + data("obstacles/far-obstacle.json") + " --method two-robot",
                               std::string("ratio ") + data("obstacles/far-obstacle.json"),
                               std::string("ratio ") + data("regions/two-regions.json")}) {
    const Cli_run r = run(c);
    EXPECT_EQ(r.status, 2) << c;
    EXPECT_FALSE(r.err.empty()) << c;
  }
}

// Integer options read decimal digits only (CLI11 alone read 010 as eight,
// 0x10 as sixteen, and --random -3 as 2^64 - 3, which ran out of memory);
// range messages in ponyx's words; a closed pipe, a full disk and a lost
// standard error are write errors (exit 1), a path that cannot be opened is
// bad usage (exit 2).
TEST(Cli, DecimalIntegersAndWriteErrors) {
  const std::string example = data("instances/example-4-2.json");
  const Cli_run ten = run("solve " + example + " --bits 010 --algebraic none");
  const Cli_run decimal = run("solve " + example + " --bits 10 --algebraic none");
  ASSERT_EQ(ten.status, 0) << ten.err;
  EXPECT_EQ(ten.out, decimal.out);
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"solve " + example + " --bits 0x10", "--bits: expected an integer in decimal digits, got '0x10'"},
           {"solve " + example + " --bits 1e3", "--bits: expected an integer in decimal digits, got '1e3'"},
           {"solve " + example + " --max-nodes -5", "--max-nodes: expected a non-negative integer, got '-5'"},
           {"solve " + example + " --max-nodes 0", "--max-nodes: expected 1 to 4000000000, got '0'"},
           {"paper-claims --random -3", "--random: expected a non-negative integer, got '-3'"},
           {"validate --random 10 --wrong-above 5", "--wrong-above: expected 0 to 1, got '5'"}}) {
    const Cli_run r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find("ponyx: error: " + message + " (try ponyx --help)"), std::string::npos) << args << ": " << r.err;
  }
  // A reader that closes the pipe early: exit 1 with the reason, not SIGPIPE.
  std::string many;
  for (int i = 0; i < 3000; ++i) many += "{\"source\":[0,0],\"destination\":[1,0],\"robots\":[{\"id\":\"a\",\"position\":[0,0],\"speed\":1}]}\n";
  std::ofstream(tmp("many.jsonl")) << many;
  const std::string base = tmp("pipe");
  const int raw = std::system(("bash -c '" + std::string(PONYX_CLI) + " batch " + tmp("many.jsonl") + " 2>" + base +
                               ".err | head -c 10 >/dev/null; exit ${PIPESTATUS[0]}'").c_str());
  EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 1);
  EXPECT_NE(slurp(base + ".err").find("cannot write the results: Broken pipe (standard output)"), std::string::npos)
      << slurp(base + ".err");
  const Cli_run tikz_full = run("plot " + example + " -o /dev/full");
  EXPECT_EQ(tikz_full.status, 1) << tikz_full.err;
  EXPECT_NE(tikz_full.err.find("cannot write the results: No space left on device (/dev/full)"), std::string::npos)
      << tikz_full.err;
  const Cli_run no_dir = run("plot " + example + " -o /nonexistent/x.tikz");
  EXPECT_EQ(no_dir.status, 2);
  EXPECT_NE(no_dir.err.find("--output: cannot open '/nonexistent/x.tikz' for writing"), std::string::npos) << no_dir.err;
  const int lost = std::system(("bash -c '" + std::string(PONYX_CLI) + " relay-family --robots 3 >/dev/null 2>/dev/full'").c_str());
  EXPECT_EQ(WIFEXITED(lost) ? WEXITSTATUS(lost) : -1, 1);  // its exact time goes to standard error
}

// plot's figure options: style, sizes, a compared schedule, TikZ; bad values
// named, exit 2, nothing written.
TEST(Cli, PlotStylesSizesCompareAndTikz) {
  const std::string inst = data("paper/lowerbound-speed.json");
  Cli_run screen = run("plot " + inst + " --style screen --width 900 --font-size 16 -o -");
  ASSERT_EQ(screen.status, 0) << screen.err;
  EXPECT_NE(screen.out.find("width=\"900\""), std::string::npos);
  EXPECT_NE(screen.out.find("font-size=\"16\""), std::string::npos);
  Cli_run paper = run("plot " + inst + " --compare online -o -");
  ASSERT_EQ(paper.status, 0) << paper.err;
  EXPECT_NE(paper.out.find("width=\"240pt\""), std::string::npos);
  EXPECT_NE(paper.out.find("class=\"compare\""), std::string::npos);
  EXPECT_NE(paper.err.find("online, T = "), std::string::npos) << paper.err;
  Cli_run tikz = run("plot " + inst + " -o " + tmp("fig.TeX"));
  ASSERT_EQ(tikz.status, 0) << tikz.err;
  EXPECT_NE(slurp(tmp("fig.TeX")).find("\\begin{tikzpicture}"), std::string::npos);
  EXPECT_EQ(run("solve " + inst + " --svg " + tmp("x.tikz")).status, 2);  // solve --svg writes SVG only
  for (const auto& [flags, message] : std::vector<std::pair<std::string, std::string>>{
           {"--style print", "--style: expected paper or screen, got 'print'"},
           {"--width 10", "--width: expected 50 to 10000"},
           {"--width nan", "--width: expected 50 to 10000"},
           {"--font-size 0.5", "--font-size: expected 2 to 200"},
           {"--compare foo", "--compare: unknown method 'foo'"},
           {"--compare float-newton", "--compare: float-newton is a floating-point baseline"}}) {
    Cli_run r = run("plot " + inst + " " + flags + " -o " + tmp("bad.svg"));
    EXPECT_EQ(r.status, 2) << flags;
    EXPECT_NE(r.err.find(message), std::string::npos) << flags << ": " << r.err;
    EXPECT_FALSE(std::ifstream(tmp("bad.svg"))) << flags;
  }
}

TEST(Cli, NoSilentSurprisesInPlotBatchAndMethods) {
  const std::string example = data("instances/example-4-2.json");
  Cli_run p = run("plot " + example + " --method float-newton -o " + tmp("f.svg"));
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.err.find("floating-point baseline"), std::string::npos) << p.err;
  Cli_run b = run("batch --method float-newton", slurp(example));
  EXPECT_EQ(b.status, 2);
  EXPECT_EQ(b.out, "");
  Cli_run out = run("plot " + example + " -o -");
  EXPECT_EQ(out.status, 0);
  EXPECT_EQ(out.out.rfind("<?xml", 0), 0u);
  EXPECT_NE(out.err.find("wrote standard output"), std::string::npos);
  Cli_run jpg = run("plot " + example + " -o " + tmp("x.jpg"));
  EXPECT_EQ(jpg.status, 2);
  EXPECT_NE(jpg.err.find("--output: ponyx writes .svg, .png or .pdf (or .tikz, .tex), not"), std::string::npos) << jpg.err;
  EXPECT_FALSE(std::ifstream(tmp("x.jpg")));
  // PNG and PDF through rsvg-convert (librsvg2-bin), when it is installed
  if (std::system("command -v rsvg-convert >/dev/null 2>&1") == 0) {
    for (const auto& [ext, magic] : {std::make_pair(std::string("png"), std::string("\x89PNG")),
                                     std::make_pair(std::string("pdf"), std::string("%PDF"))}) {
      Cli_run r = run("plot " + example + " -o " + tmp("x." + ext));
      EXPECT_EQ(r.status, 0) << r.err;
      EXPECT_EQ(slurp(tmp("x." + ext)).substr(0, magic.size()), magic) << ext;
    }
    EXPECT_EQ(run("plot " + example + " -o /nonexistent/x.pdf").status, 2);
  } else {
    Cli_run r = run("plot " + example + " -o " + tmp("x.pdf"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("needs rsvg-convert"), std::string::npos) << r.err;
  }
  EXPECT_EQ(run("solve " + example + " --svg -").status, 2);
  Cli_run m = run("solve " + example + " --method foo");
  EXPECT_NE(m.err.find("float-newton"), std::string::npos) << m.err;  // every method solve takes
  Cli_run bits = run("solve " + example + " --bits abc");
  EXPECT_NE(bits.err.find("ponyx: error: --bits: expected an integer in decimal digits, got 'abc'"), std::string::npos) << bits.err;
}

// Regression tests of failures an adversarial run found: each failed before
// its fix (exit 0 and silent loss, bad values accepted, unclear messages).
TEST(Cli, WriteErrorsOnStandardOutputAreReported) {
  const std::string file = data("instances/example-4-2.json");
  for (const std::string& args : {"solve " + file, std::string("generate --random 20000"),
                                  std::string("ratio ") + file}) {
    SCOPED_TRACE(args);
    for (const char* redirect : {">/dev/full", ">&-"}) {
      Cli_run r = run_redirected(args, std::string("</dev/null ") + redirect);
      EXPECT_EQ(r.status, 1) << redirect;
      EXPECT_NE(r.err.find("cannot write the results"), std::string::npos) << r.err;
    }
  }
  std::string lines;
  for (int i = 0; i < 3000; ++i) lines += R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1}]})" "\n";
  const std::string in = std::string(PONYX_TEST_TMP) + "/batch-full.jsonl";
  std::ofstream(in) << lines;
  Cli_run b = run_redirected("batch --threads 2", "<" + in + " >/dev/full");
  EXPECT_EQ(b.status, 1);
  EXPECT_NE(b.err.find("No space left on device"), std::string::npos) << b.err;
}

TEST(Cli, ShardMustBeTwoIntegersWithIndexBelowCount) {
  std::string six;
  for (int i = 0; i < 6; ++i) six += R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1}]})" "\n";
  for (const char* bad : {"0/-1", "1/-1", "1/3/4", "0/2x", "1/2abc", "2/2", "0/0", "/2", "1/", "-1/2"}) {
    Cli_run r = run(std::string("batch --shard ") + bad, six);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_TRUE(r.out.empty()) << bad;
    EXPECT_NE(r.err.find("--shard: expected I/N with 0 <= I < N"), std::string::npos) << r.err;
  }
  Cli_run ok = run("batch --shard 1/2", six);
  EXPECT_EQ(ok.status, 0);
  EXPECT_EQ(std::count(ok.out.begin(), ok.out.end(), '\n'), 3);
}

TEST(Cli, NulByteAfterTheObjectIsRejected) {
  const std::string good = R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1}]})";
  Cli_run r = run("solve -", good + std::string(1, '\0') + "GARBAGE {{{");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("NUL byte"), std::string::npos) << r.err;
  Cli_run b = run("batch", good + std::string(1, '\0') + "x\n" + good + "\n");
  EXPECT_EQ(b.status, 0);
  EXPECT_NE(b.out.find(R"("error":"input: a NUL byte)"), std::string::npos) << b.out;
  EXPECT_NE(b.out.find(R"("line":2)"), std::string::npos);
}

TEST(Cli, LimitOptionsRejectValuesThatAreNoLimits) {
  const std::string file = data("instances/example-4-2.json");
  for (const char* bad : {"--max-memory -5", "--max-memory 18446744073709551616", "--timeout nan",
                          "--timeout -1", "--timeout inf", "--timeout 1e8"}) {
    Cli_run r = run("solve " + file + " " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_TRUE(r.out.empty()) << bad;
  }
  EXPECT_EQ(run("solve " + file + " --timeout 30").status, 0);
#ifndef PONYX_UNDER_SANITIZER  // ASan needs terabytes of address space: no RLIMIT_AS
  EXPECT_EQ(run("solve " + file + " --max-memory 4000").status, 0);
#endif
}

TEST(Cli, UnreadableInputsSayWhy) {
  Cli_run dir = run("solve " + std::string(PONYX_DATA_DIR));
  EXPECT_EQ(dir.status, 2);
  EXPECT_NE(dir.err.find("is a directory"), std::string::npos) << dir.err;
  for (const char* args : {"solve -", "batch"}) {
    Cli_run closed = run_redirected(args, "<&- >/dev/null");
    EXPECT_EQ(closed.status, 2) << args;
    EXPECT_NE(closed.err.find("cannot read standard input"), std::string::npos) << closed.err;
  }
}

TEST(Cli, SvgOfIdsWithControlCharactersIsWellFormed) {
  const std::string svg = std::string(PONYX_TEST_TMP) + "/control-ids.svg";
  Cli_run r = run("plot - -o " + svg,
                  R"({"source":[0,0],"destination":[4,0],"robots":[{"id":"a\u0000b","position":[0,1],"speed":1},)"
                  R"({"id":"c\u0001d","position":[1,2],"speed":3}]})");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = slurp(svg);
  for (char c = 0; c < 0x20; ++c)
    if (c != '\t' && c != '\n' && c != '\r') {
      EXPECT_EQ(text.find(c), std::string::npos) << int(c);
    }
  EXPECT_NE(text.find("a\\x00b"), std::string::npos);
}

TEST(Cli, ErrorMessagesAreOneShortLine) {
  const std::string file = data("instances/example-4-2.json");
  auto one_line = [](const std::string& err) {
    return !err.empty() && err.rfind("ponyx: error: ", 0) == 0 && err.find('\n') == err.size() - 1;
  };
  Cli_run gap = run("solve " + file + " --gap 1e-301");  // the parser's own message, reworded
  EXPECT_EQ(gap.status, 2);
  EXPECT_TRUE(one_line(gap.err)) << gap.err;
  EXPECT_NE(gap.err.find("1e-300"), std::string::npos) << gap.err;
  Cli_run unknown = run("solve " + file + " --frobnicate");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_TRUE(one_line(unknown.err)) << unknown.err;
  // A grid too fine: N has 901 digits; the message shows it abbreviated.
  Cli_run fine = run("solve " + file + " --method grid --epsilon 1e-900");
  EXPECT_EQ(fine.status, 2);
  EXPECT_TRUE(one_line(fine.err)) << fine.err;
  EXPECT_LT(fine.err.size(), 200u) << fine.err;
  EXPECT_NE(fine.err.find("e900"), std::string::npos) << fine.err;
}

}  // namespace

namespace {
const char* kThree =
    R"({"source":[8,40],"destination":[80,65],"robots":[{"id":"a","position":[10,20],"speed":5},)"
    R"({"id":"b","position":[30,55],"speed":6},{"id":"c","position":[45,36],"speed":7}]})";
}

TEST(Cli, ExactAndGridMethods) {
  Cli_run ex = run("solve - --method exact", kThree);
  ASSERT_EQ(ex.status, 0) << ex.err;
  auto e = nlohmann::json::parse(ex.out);
  EXPECT_EQ(e["method"], "exact");
  EXPECT_TRUE(e["certified"].get<bool>());
  EXPECT_LE(e["relative_gap"].get<double>(), 1e-9);
  EXPECT_TRUE(e["statistics"].contains("nodes"));
  Cli_run au = run("solve - --algebraic none", kThree);  // auto: exact for n >= 3
  ASSERT_EQ(au.status, 0) << au.err;
  EXPECT_EQ(nlohmann::json::parse(au.out)["method"], "exact");
  Cli_run gr = run("solve - --method grid --epsilon 0.5 --neighbours 8", kThree);
  ASSERT_EQ(gr.status, 0) << gr.err;
  auto g = nlohmann::json::parse(gr.out);
  EXPECT_EQ(g["method"], "grid");
  EXPECT_FALSE(g["certified"].get<bool>());
  EXPECT_TRUE(g.contains("guarantee"));
  EXPECT_FALSE(g["trajectories"].empty());
  EXPECT_GE(g["delivery_time"]["value"].get<double>(), e["delivery_time"]["value"].get<double>());
  // Bad options and budgets: exit 2 with a message.
  EXPECT_EQ(run("solve - --method grid --epsilon 0", kThree).status, 2);
  EXPECT_EQ(run("solve - --method grid --epsilon abc", kThree).status, 2);
  EXPECT_EQ(run("solve - --method grid --neighbours 6", kThree).status, 2);
  Cli_run budget = run("solve - --method grid --epsilon 0.0001 --max-nodes 1000", kThree);
  EXPECT_EQ(budget.status, 2);
  EXPECT_NE(budget.err.find("--max-nodes"), std::string::npos);
  EXPECT_EQ(run("solve - --method exact --max-nodes 1", kThree).status, 2);
  EXPECT_EQ(run("solve - --method exact --gap 0", kThree).status, 2);
  // --anytime: a budget or --timeout stop prints the certified interval
  // reached (status budget, exit 0); --progress shows it narrowing. The
  // 32-robot relay family takes minutes in full.
  const std::string relay = data("paper/online/relay-family-n32.json");
  for (const std::string stop : {"--max-nodes 5", "--timeout 1"}) {
    Cli_run any = run("solve " + relay + " --algebraic none --anytime --progress " + stop);
    ASSERT_EQ(any.status, 0) << stop << ": " << any.err;
    const nlohmann::json a = nlohmann::json::parse(any.out);
    EXPECT_EQ(a["status"], "budget") << stop;
    EXPECT_LT(a["delivery_time"]["lower"].get<std::string>(), a["delivery_time"]["upper"].get<std::string>());
    EXPECT_GT(a["relative_gap"].get<double>(), 1e-9);
    EXPECT_NE(any.err.find("ponyx: exact: "), std::string::npos) << any.err;
  }
  EXPECT_EQ(run("solve " + relay + " --algebraic none --max-nodes 5").status, 2);
  // The report goes to standard output, or to --output only (it went to both,
  // and by default over the committed validation/method-comparison.md).
  Cli_run cmp = run("compare --robots 3 --random 2");
  ASSERT_EQ(cmp.status, 0) << cmp.err;
  EXPECT_NE(cmp.out.find("| 3 | 2 |"), std::string::npos);
  const std::string file = std::string(PONYX_TEST_TMP) + "/cmp.md";
  Cli_run to_file = run("compare --robots 3 --random 2 --output " + file);
  ASSERT_EQ(to_file.status, 0) << to_file.err;
  EXPECT_EQ(to_file.out, "");
  EXPECT_NE(to_file.err.find("ponyx: wrote " + file), std::string::npos);
  EXPECT_EQ(slurp(file), cmp.out);
}

TEST(Cli, GalleryRegeneratesDeterministically) {
  // data/paper/figures.txt lists name | method | options | caption; the SVGs
  // and TikZ files in docs/figures/ must be exactly what `ponyx plot` makes
  // of them now.
  std::ifstream list(data("paper/figures.txt"));
  ASSERT_TRUE(list) << "data/paper/figures.txt";
  auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
    return s;
  };
  int figures = 0;
  for (std::string line; std::getline(list, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string part; std::getline(ss, part, '|');) f.push_back(trim(part));
    ASSERT_EQ(f.size(), 4u) << line;
    std::string out = std::string(PONYX_TEST_TMP) + "/" + f[0] + ".svg";
    Cli_run r = run("plot " + data("paper/" + f[0] + ".json") + " -o " + out + " --method " + f[1] + " " + f[2]);
    ASSERT_EQ(r.status, 0) << f[0] << ": " << r.err;
    EXPECT_EQ(slurp(out), slurp(std::string(PONYX_DATA_DIR) + "/../docs/figures/" + f[0] + ".svg")) << f[0];
    const std::string tikz = std::string(PONYX_TEST_TMP) + "/" + f[0] + ".tikz";
    ASSERT_EQ(run("plot " + data("paper/" + f[0] + ".json") + " -o " + tikz + " --method " + f[1] + " " + f[2]).status, 0);
    EXPECT_EQ(slurp(tikz), slurp(std::string(PONYX_DATA_DIR) + "/../docs/figures/" + f[0] + ".tikz")) << f[0];
    ++figures;
  }
  EXPECT_GE(figures, 12);
}

namespace {

// ponyx graph on the bundled graphs, as JSON and as DIMACS written here;
// bad files and options exit 2 naming the place; write errors exit 1.
TEST(Cli, GraphCommand) {
  const std::string grid = data("graphs/street-grid.json");
  Cli_run r = run("graph " + grid + " --svg " + tmp("route.svg"));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["method"], "graph");
  EXPECT_TRUE(j["reachable"].get<bool>());
  EXPECT_EQ(j["delivery_time"]["lower"], j["delivery_time"]["upper"]);  // exact
  EXPECT_NE(slurp(tmp("route.svg")).find("class=\"handover\""), std::string::npos);
  // nodes only is never faster
  const nlohmann::json nodes = nlohmann::json::parse(run("graph " + grid + " --nodes-only").out);
  EXPECT_GE(nodes["delivery_time"]["value"].get<double>(), j["delivery_time"]["value"].get<double>());
  // the inside-edge example, as DIMACS with an agents file
  std::ofstream(tmp("p.gr")) << "c s=1 m=2 y=3\np sp 3 2\na 1 2 1\na 2 3 1\n";
  std::ofstream(tmp("agents.json"))
      << R"({"source": 1, "target": 3, "agents": [{"id": "slow", "start": 1, "speed": 1}, {"id": "fast", "start": 3, "speed": 3}]})";
  r = run("graph " + tmp("p.gr") + " --agents " + tmp("agents.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json d = nlohmann::json::parse(r.out);
  EXPECT_EQ(d["delivery_time"]["lower"], "1");
  EXPECT_EQ(d["handovers"][0]["edge"]["offset"], "0.5");
  // the same graph from standard input, with agent sets a line
  std::ofstream(tmp("sets.jsonl"))
      << R"({"source": 1, "target": 3, "agents": [{"id": "slow", "start": 1, "speed": 1}, {"id": "fast", "start": 3, "speed": 3}]})"
      << "\n" << R"({"source": 1, "target": 2, "agents": [{"id": "slow", "start": 1, "speed": 1}]})" << "\n";
  r = run("graph --format dimacs --agents " + tmp("sets.jsonl") + " -", slurp(tmp("p.gr")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(R"({"line":1,)"), std::string::npos);
  EXPECT_NE(r.out.find(R"({"line":2,)"), std::string::npos);
  // errors
  EXPECT_EQ(run("graph " + tmp("p.gr")).err, "ponyx: error: --agents: required with a DIMACS, DOT or GraphML graph\n");
  std::ofstream(tmp("bad.gr")) << "p sp 3 2\na 1 2 1\na 2 9 1\n";
  r = run("graph " + tmp("bad.gr") + " --agents " + tmp("agents.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "ponyx: error: " + tmp("bad.gr") + " line 3: node 9 out of range 1..3\n");
  std::ofstream(tmp("bad.json")) << R"({"nodes": 2, "edges": [[0, 1, -1]], "agents": [{"start": 0, "speed": 1}], "source": 0, "target": 1})";
  r = run("graph " + tmp("bad.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "ponyx: error: edges[0][2]: must be positive, got -1\n");
  EXPECT_EQ(run("graph " + grid + " --agents " + tmp("agents.json")).status, 2);
  EXPECT_EQ(run("graph " + tmp("p.gr") + " --agents " + tmp("agents.json") + " --svg " + tmp("x.svg")).status, 2);
  EXPECT_EQ(run("graph /nonexistent.json").status, 2);
  EXPECT_EQ(run_redirected("graph " + grid, ">/dev/full").status, 1);
  // DOT, by its suffix, with the same agents file (node names as in the file)
  std::ofstream(tmp("p.dot")) << "graph { s -- m [length=1]; m -- y [length=1] }\n";
  std::ofstream(tmp("dot-agents.json"))
      << R"({"source": "s", "target": "y", "agents": [{"id": "slow", "start": "s", "speed": 1}, {"id": "fast", "start": "y", "speed": 3}]})";
  r = run("graph " + tmp("p.dot") + " --agents " + tmp("dot-agents.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["delivery_time"]["lower"], "1");
  EXPECT_EQ(run("graph " + tmp("p.dot")).err, "ponyx: error: --agents: required with a DIMACS, DOT or GraphML graph\n");
  // GraphML, by its suffix, with the same agents file
  std::ofstream(tmp("p.graphml"))
      << R"(<?xml version="1.0"?><graphml><key id="d0" for="edge" attr.name="length"/>)"
      << R"(<graph edgedefault="undirected"><node id="s"/><node id="m"/><node id="y"/>)"
      << R"(<edge source="s" target="m"><data key="d0">1</data></edge>)"
      << R"(<edge source="m" target="y"><data key="d0"> 1 </data></edge></graph></graphml>)";
  r = run("graph " + tmp("p.graphml") + " --agents " + tmp("dot-agents.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["delivery_time"]["lower"], "1");
  std::ofstream(tmp("bad.graphml")) << R"(<graphml><graph><node id="s"/><edge source="s" target="q"/></graph></graphml>)";
  r = run("graph " + tmp("bad.graphml") + " --agents " + tmp("dot-agents.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "ponyx: error: " + tmp("bad.graphml") + " edge 0 (s - q): unknown node 'q'\n");
  // many agent sets on one graph: a result line each, errors as batch writes them
  std::ofstream(tmp("sets.jsonl"))
      << R"({"source": "s", "target": "y", "agents": [{"id": "slow", "start": "s", "speed": 1}, {"id": "fast", "start": "y", "speed": 3}]})"
      << "\n"
      << R"({"source": "s", "target": "y", "agents": [{"start": "m", "speed": 2}]})" << "\n"
      << R"({"source": "s", "target": "nowhere", "agents": [{"start": "m", "speed": 2}]})" << "\n"
      << "\n" << "{\"source\": \"s\", \"target\": \"\xff\"}" << "\n";  // a byte that is no UTF-8
  r = run("graph " + tmp("p.dot") + " --agents " + tmp("sets.jsonl"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::vector<nlohmann::json> got;
  for (std::string l; std::getline(lines, l);) got.push_back(nlohmann::json::parse(l));
  ASSERT_EQ(got.size(), 5u);
  EXPECT_EQ(got[3], nlohmann::json({{"line", 4}, {"error", "empty line"}}));  // as batch says it
  EXPECT_NE(got[4]["error"].get<std::string>().find("\\xff"), std::string::npos) << got[4];
  EXPECT_EQ(got[0]["line"], 1);
  EXPECT_EQ(got[0]["delivery_time"]["lower"], "1");
  EXPECT_EQ(got[1]["delivery_time"]["lower"], "1.5");  // m to s (1/2), then s to y (1)
  EXPECT_EQ(got[2], nlohmann::json({{"line", 3}, {"error", "target: unknown node 'nowhere'"}}));
  // the same with the JSON graph, whose own agents are then optional
  std::ofstream(tmp("bare.json")) << R"({"nodes": ["s", "m", "y"], "edges": [["s", "m", 1], ["m", "y", 1]]})";
  EXPECT_EQ(run("graph " + tmp("bare.json") + " --agents " + tmp("sets.jsonl")).out, r.out);
}

}  // namespace
