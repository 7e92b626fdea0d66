// Batch mode: order, error lines, shards, and the same output on 1 and 2 threads.
#include <ponyx/batch.hpp>
#include <ponyx/error.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
