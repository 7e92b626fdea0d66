// SPDX-License-Identifier: LGPL-3.0-or-later
// Batch mode: order, error lines, shards, and the same output on 1 and 2 threads.
#include <ponyx/batch.hpp>
#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/solve.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <fstream>
#include <memory>
#include <random>
#include <set>
#include <sstream>

namespace ponyx {
namespace {

std::string instance(int i) {
  return R"({"source":[0,0],"destination":[)" + std::to_string(10 + i % 7) + R"(,0],"robots":[)"
         R"({"position":[-1,)" + std::to_string(i % 3) + R"(],"speed":1},{"position":[0,)" +
         std::to_string(1 + i % 5) + R"(],"speed":")" + std::to_string(2 + i % 4) + R"(/1"}]})";
}

std::vector<nlohmann::json> run(const std::string& input, Batch_options o, Batch_stats* stats = nullptr) {
  std::istringstream in(input);
  std::ostringstream out;
  Batch_stats s = run_batch(in, out, o);
  if (stats) *stats = s;
  std::vector<nlohmann::json> lines;
  std::istringstream res(out.str());
  for (std::string l; std::getline(res, l);) lines.push_back(nlohmann::json::parse(l));
  return lines;
}

// The compact result line is written directly (io.cpp's Compact_writer), not
// through the JSON DOM: it must be byte for byte what the DOM prints, i.e.
// what re-parsing the indented form (the DOM path) and dumping it gives. On
// every case, method and optional field: notes, parameter, algebraic
// descriptions, relative gap, statistics, guarantee, trajectories, ids that
// need escaping.
TEST(Batch, CompactLineIsTheDomsText) {
  std::vector<std::string> texts;
  for (const char* name : {"example-4-2", "fast-solo", "math-6-oval", "single-robot", "slow-solo",
                           "source-is-destination", "straight-tangency"}) {
    std::ifstream in(std::string(PONYX_DATA_DIR) + "/instances/" + name + ".json");
    ASSERT_TRUE(in) << name;
    texts.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  for (int i = 0; i < 40; ++i) texts.push_back(instance(i));
  texts.push_back(R"({"source":[0,0],"destination":[3,1],"robots":[{"id":"a\"b\\c\u00e9\n","position":[0,1],"speed":1},)"
                  R"({"id":"x y","position":[2,-1],"speed":"5/2"},{"position":[1,2],"speed":"3.5"}]})");
  texts.push_back(R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1},{"position":[0,3],"speed":1}]})");
  std::size_t checked = 0;
  for (const std::string& text : texts) {
    const Instance in = parse_instance(text);
    for (Method m : {Method::automatic, Method::two_robot, Method::exact, Method::grid, Method::online}) {
      for (Algebraic_output a : {Algebraic_output::none, Algebraic_output::all}) {
        for (bool stats : {false, true}) {
          Solve_options o = describing(a);
          o.statistics = stats;
          Result r;
          try {
            r = solve(in, m, o);
          } catch (const Input_error&) {
            continue;  // e.g. two-robot on three robots
          }
          EXPECT_EQ(to_json(r, -1), nlohmann::json::parse(to_json(r, 2)).dump()) << text;
          ++checked;
          if (m == Method::grid) break;  // slow; the options do not change its fields
        }
        if (m == Method::grid) break;
      }
    }
  }
  EXPECT_GT(checked, 300u);
}

TEST(Batch, OrderErrorsAndThreads) {
  std::string input;
  for (int i = 0; i < 200; ++i) input += (i == 50 ? std::string("{broken") : i == 51 ? std::string("") : instance(i)) + "\n";
  Batch_options one;
  one.threads = 1;
  Batch_options two;
  two.threads = 2;
  two.chunk_lines = 7;  // many chunks
  Batch_stats s1, s2;
  auto a = run(input, one, &s1), b = run(input, two, &s2);
  ASSERT_EQ(a.size(), 200u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(s1.lines, 200u);
  EXPECT_EQ(s1.errors, 2u);
  EXPECT_EQ(s1.solved, 198u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i]["line"], i + 1);
  EXPECT_NE(a[50]["error"].get<std::string>().find("malformed JSON"), std::string::npos);
  EXPECT_EQ(a[51]["error"], "empty line");
  EXPECT_EQ(a[0]["method"], "two-robot");
  EXPECT_FALSE(a[0]["delivery_time"].contains("algebraic"));  // batch default: none
}

// Seconds of grid search before its vertex budget: a robot of speed 1/1000
// makes the grid fine (N = 30000 units on SD), the fast robot is 5 away.
std::string slow_grid_line() {
  return R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1},)"
         R"({"position":[0,5],"speed":3},{"position":[50,50],"speed":"1/1000"}]})";
}

// At the deadline the results finished so far are written, in order, up to
// the first line not finished; then Deadline_error names where it stopped.
TEST(Batch, DeadlineWritesTheFinishedPrefix) {
  const std::string input = instance(1) + "\n" + instance(2) + "\n" + slow_grid_line() + "\n" + instance(3) +
                            "\n" + instance(4) + "\n";
  for (unsigned threads : {1u, 2u}) {
    Batch_options o;
    o.method = Method::grid;
    o.threads = threads;
    o.solve.deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    std::istringstream in(input);
    std::ostringstream out;
    try {
      run_batch(in, out, o);
      ADD_FAILURE() << "the slow line finished within 0.5 s";
    } catch (const Deadline_error& e) {
      EXPECT_NE(std::string(e.what()).find("after 2 result lines (the last for input line 2)"), std::string::npos)
          << e.what();
    }
    std::istringstream res(out.str());
    std::vector<int> lines;
    for (std::string l; std::getline(res, l);) lines.push_back(nlohmann::json::parse(l)["line"].get<int>());
    EXPECT_EQ(lines, (std::vector<int>{1, 2})) << threads << " threads";
  }
  // A deadline already past: no line, and the error says so.
  Batch_options o;
  o.solve.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  std::istringstream in(input);
  std::ostringstream out;
  EXPECT_THROW(run_batch(in, out, o), Deadline_error);
  EXPECT_EQ(out.str(), "");
  // The deadline reaches the solvers themselves.
  const Instance slow = parse_instance(slow_grid_line());
  Solve_options past;
  past.deadline = std::chrono::steady_clock::now();
  EXPECT_THROW(solve(slow, Method::grid, past), Deadline_error);
  EXPECT_THROW(solve(slow, Method::exact, past), Deadline_error);
  EXPECT_NO_THROW(solve(slow, Method::online, past));  // microseconds: not checked
}

// A set cancel flag stops the searches with Cancelled_error (a
// Deadline_error), and batch as at a deadline; a flag never set changes
// nothing.
TEST(Batch, CancelStopsSolvesAndBatches) {
  const Instance slow = parse_instance(slow_grid_line());
  std::atomic<bool> cancel{true};
  Solve_options o;
  o.cancel = &cancel;
  EXPECT_THROW(solve(slow, Method::grid, o), Cancelled_error);
  EXPECT_THROW(solve(slow, Method::exact, o), Cancelled_error);
  Batch_options b;
  b.solve.cancel = &cancel;
  std::istringstream in(instance(1) + "\n");
  std::ostringstream out;
  EXPECT_THROW(run_batch(in, out, b), Cancelled_error);
  std::atomic<bool> never{false};
  o.cancel = &never;
  EXPECT_EQ(to_json(solve(slow, Method::exact, o)), to_json(solve(slow, Method::exact)));
}

// solve_many gives what run_batch writes, line for line, on 1 and 2
// threads; failures carry the error line's message; with the flag set,
// nothing is finished.
TEST(Batch, SolveManyMatchesRunBatch) {
  std::vector<std::string> texts;
  std::string input;
  for (int i = 0; i < 40; ++i) {
    texts.push_back(i % 9 == 4 ? "{\"source\":[0,0]}" : i % 13 == 7 ? "" : instance(i));
    input += texts.back() + "\n";
  }
  Batch_options o;
  o.threads = 1;
  const std::vector<nlohmann::json> lines = run(input, o);
  for (unsigned threads : {1u, 2u}) {
    o.threads = threads;
    const std::vector<Batch_outcome> got = solve_many(texts, o);
    ASSERT_EQ(got.size(), lines.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      nlohmann::json expected = lines[i];
      expected.erase("line");
      if (got[i].status == Batch_outcome::Status::solved)
        EXPECT_EQ(nlohmann::json::parse(to_json(got[i].result)), expected) << i;
      else {
        ASSERT_EQ(got[i].status, Batch_outcome::Status::failed) << i;
        EXPECT_EQ(got[i].error, expected["error"].get<std::string>()) << i;
      }
    }
  }
  std::atomic<bool> cancel{true};
  o.solve.cancel = &cancel;
  for (const Batch_outcome& b : solve_many(texts, o)) EXPECT_EQ(b.status, Batch_outcome::Status::unfinished);
  EXPECT_TRUE(solve_many({}, o).empty());
}

// The shards' outputs merge back into one unsharded run, byte for byte;
// repeats, gaps, disorder and foreign lines are named with file and line.
TEST(Batch, MergeRestoresOneRun) {
  std::string input;
  for (int i = 0; i < 50; ++i) input += (i == 17 ? std::string("{") : instance(i)) + "\n";
  const auto batch = [&](std::size_t index, std::size_t count) {
    Batch_options o;
    o.threads = 1;
    o.shard_index = index;
    o.shard_count = count;
    std::istringstream in(input);
    std::ostringstream out;
    run_batch(in, out, o);
    return out.str();
  };
  const std::string whole = batch(0, 1);
  const auto merge = [](std::vector<std::string> parts, std::size_t expected = 0) {
    std::vector<std::unique_ptr<std::istringstream>> streams;
    std::vector<std::istream*> inputs;
    std::vector<std::string> names;
    for (const std::string& p : parts) {
      streams.push_back(std::make_unique<std::istringstream>(p));
      inputs.push_back(streams.back().get());
      names.push_back("s" + std::to_string(names.size()));
    }
    std::ostringstream out;
    merge_batch_outputs(inputs, names, out, expected);
    return out.str();
  };
  EXPECT_EQ(merge({batch(2, 3), batch(0, 3), batch(1, 3)}), whole);
  EXPECT_EQ(merge({whole}, 50), whole);
  EXPECT_EQ(merge({}), "");
  const auto message = [&](std::vector<std::string> parts, std::size_t expected = 0) {
    try {
      merge(std::move(parts), expected);
    } catch (const Input_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({batch(0, 2)}), "line 2 is missing (the next is 3, in s0 line 2)");
  EXPECT_NE(message({whole, batch(1, 2)}).find("line 2 is in two inputs"), std::string::npos);
  EXPECT_EQ(message({whole}, 51), "the inputs hold lines 1 to 50, not 51 (--lines)");
  EXPECT_EQ(message({"{\"line\":1,\"error\":\"x\"}\n{\"line\":2,\"error\":\"x\"}\n{\"line\":1,\"error\":\"x\"}\n"}),
            "s0 line 3: line 1 after line 2 (each input must be one batch output, in its order)");
  for (const char* bad : {"{\"case\":1}", "{\"line\":0,\"x\":1}", "{\"line\":12}", "{\"line\":-1,}"})
    EXPECT_EQ(message({std::string(bad) + "\n"}),
              "s0 line 1: not a batch result line (it must start with {\"line\":N,)")
        << bad;
}

// Error lines start with "line", as result lines do.
TEST(Batch, ErrorLinesKeepTheResultLinesKeyOrder) {
  std::istringstream in(instance(1) + "\n{broken\n\n");
  std::ostringstream out;
  run_batch(in, out, Batch_options{});
  std::istringstream res(out.str());
  std::vector<std::string> lines;
  for (std::string l; std::getline(res, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("{\"line\":1,\"case\":", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind("{\"line\":2,\"error\":\"input: malformed JSON", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2], "{\"line\":3,\"error\":\"empty line\"}");
}

// An absurd thread count is refused before any thread starts (4000000001
// aborted the process: the threads already made were not joined).
TEST(Batch, AbsurdThreadCountsAreRefused) {
  Batch_options o;
  o.threads = 5000;
  std::istringstream in(instance(1) + "\n");
  std::ostringstream out;
  EXPECT_THROW(run_batch(in, out, o), Input_error);
}

TEST(Batch, InvalidUtf8GivesAnEscapedErrorLine) {
  // A lone 0xff line and an id with an invalid byte: their error messages
  // quote the bytes, which JSON cannot hold raw; the lines get error lines
  // with the bytes written \xff, and every other line is solved.
  std::string input = instance(0) + "\n\xff\n" +
                      R"({"source":[0,0],"destination":[1,0],"robots":[{"id":"a)" "\xff" R"(b","position":[0,0],"speed":1}]})" +
                      "\n" + instance(1) + "\n";
  for (unsigned threads : {1u, 2u}) {
    Batch_options o;
    o.threads = threads;
    o.chunk_lines = 2;
    Batch_stats st;
    std::vector<nlohmann::json> lines = run(input, o, &st);  // each line parses as JSON
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(st.errors, 2u);
    EXPECT_EQ(st.solved, 2u);
    for (int bad : {1, 2}) {
      ASSERT_TRUE(lines[bad].contains("error")) << lines[bad];
      EXPECT_EQ(lines[bad]["line"], bad + 1);
      EXPECT_NE(lines[bad]["error"].get<std::string>().find("\\xff"), std::string::npos) << lines[bad];
    }
    EXPECT_TRUE(lines[3].contains("delivery_time"));
  }
}

TEST(Batch, ShardsPartitionTheInput) {
  std::string input;
  for (int i = 0; i < 30; ++i) input += instance(i) + "\n";
  std::set<int> seen;
  for (std::size_t k = 0; k < 4; ++k) {
    Batch_options o;
    o.shard_index = k;
    o.shard_count = 4;
    for (const auto& j : run(input, o)) {
      int line = j["line"];
      EXPECT_EQ(static_cast<std::size_t>(line - 1) % 4, k);
      EXPECT_TRUE(seen.insert(line).second);
    }
  }
  EXPECT_EQ(seen.size(), 30u);
  Batch_options bad;
  bad.shard_index = 4;
  bad.shard_count = 4;
  EXPECT_THROW(run(input, bad), Input_error);
}

}  // namespace
}  // namespace ponyx
