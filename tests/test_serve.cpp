// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx serve over HTTP: the tool is started on a free port; every bundled
// instance solved through POST /solve, /ratio and /plot must be byte for
// byte what the command line prints; malformed requests get 400 with the
// exit-2 message, oversized ones 413.
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// The command line's standard output (and exit status) for `args`.
std::pair<int, std::string> cli(const std::string& args) {
  const std::string out = std::string(PONYX_TEST_TMP) + "/serve-cli" + std::to_string(getpid()) + ".out";
  const std::string err = out + ".err";
  const int raw = std::system((std::string(PONYX_CLI) + " " + args + " >" + out + " 2>" + err).c_str());
  const int status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::string text = slurp(status == 0 ? out : err);
  return {status, text};
}

class Server {
 public:
  explicit Server(const std::string& extra = "") {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ == 0) {
      dup2(fds[1], 2);
      close(fds[0]);
      const std::string cmd = "exec " + std::string(PONYX_CLI) + " serve --port 0 " + extra;
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    FILE* err = fdopen(fds[0], "r");
    char line[512] = {};
    if (!std::fgets(line, sizeof line, err)) throw std::runtime_error("ponyx serve printed nothing");
    std::fclose(err);
    const std::string l = line;  // "ponyx serve: listening on http://127.0.0.1:PORT/"
    const auto colon = l.rfind(':');
    port_ = std::stoi(l.substr(colon + 1));
  }
  ~Server() {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
  int port() const { return port_; }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
};

std::string data(const std::string& name) { return std::string(PONYX_DATA_DIR) + "/" + name; }

TEST(Serve, BundledInstancesAsTheCommandLinePrintsThem) {
  Server server;
  httplib::Client client("127.0.0.1", server.port());
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("ponyx explorer"), std::string::npos);
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(data("instances"))) {
    const std::string path = entry.path().string();
    const std::string body = slurp(path);
    for (const char* method : {"auto", "online", "exact"}) {
      for (const char* algebraic : {"none", "all"}) {
        const auto r = client.Post((std::string("/solve?method=") + method + "&algebraic=" + algebraic).c_str(), body,
                                   "application/json");
        ASSERT_TRUE(r);
        const auto [status, text] = cli("solve " + path + " --method " + method + " --algebraic " + algebraic);
        ASSERT_EQ(status, 0) << path;
        EXPECT_EQ(r->status, 200) << path << " " << r->body;
        EXPECT_EQ(r->body, text) << path << " " << method << " " << algebraic;
        ++compared;
      }
    }
    const auto ratio = client.Post("/ratio", body, "application/json");
    const auto [rs, rtext] = cli("ratio " + path);
    if (rs == 0) {
      EXPECT_EQ(ratio->body, rtext) << path;
    } else {
      EXPECT_EQ(ratio->status, 400);
      EXPECT_EQ("ponyx: error: " + nlohmann::json::parse(ratio->body)["error"].get<std::string>() + "\n", rtext);
    }
    const auto plot = client.Post("/plot", body, "application/json");
    const auto [ps, ptext] = cli("plot " + path + " -o -");
    EXPECT_EQ(plot->body, ptext) << path;
  }
  EXPECT_GE(compared, 30);
}

TEST(Serve, AnytimeAnswersAsTheCommandLine) {
  // a search cut short by its node budget: the interval reached, status
  // budget, byte for byte what `ponyx solve --anytime` prints (which solves
  // on every core, the server on one: the same result)
  Server server("");
  httplib::Client client("127.0.0.1", server.port());
  const std::string path = data("paper/online/relay-family-n12.json");
  const auto r = client.Post("/solve?method=exact&max-nodes=5&anytime=true&algebraic=none", slurp(path), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const auto [status, text] = cli("solve " + path + " --method exact --max-nodes 5 --anytime --algebraic none");
  EXPECT_EQ(status, 0);
  EXPECT_EQ(r->body, text);
  EXPECT_EQ(nlohmann::json::parse(r->body)["status"], "budget");
}

TEST(Serve, BadRequestsGetTheExitTwoMessages) {
  Server server("--max-body 100000 --max-robots 5");
  httplib::Client client("127.0.0.1", server.port());
  const std::string example = slurp(data("instances/example-4-2.json"));
  const auto message = [&](const std::string& target, const std::string& body, int expected_status = 400) {
    const auto r = client.Post(target.c_str(), body, "application/json");
    EXPECT_TRUE(r);
    if (!r) return std::string();
    EXPECT_EQ(r->status, expected_status) << target << " " << r->body;
    return nlohmann::json::parse(r->body)["error"].get<std::string>();
  };
  // the same words as the command line's exit-2 messages
  const auto same_as_cli = [&](const std::string& method, const std::string& body) {
    const std::string file = std::string(PONYX_TEST_TMP) + "/serve-bad" + std::to_string(getpid()) + ".json";
    std::ofstream(file) << body;
    const auto [status, err] = cli("solve " + file + " --method " + method);
    EXPECT_EQ(status, 2) << body;
    EXPECT_EQ("ponyx: error: " + message("/solve?method=" + method, body) + "\n", err) << body;
  };
  same_as_cli("auto", R"({"source": [0, 0], "destination": [1, 0], "robots": [{"id": "a", "position": [0, 0], "speed": -2}]})");
  same_as_cli("auto", "{");
  same_as_cli("auto", R"({"source": [0, 0]})");
  same_as_cli("two-robot", R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1}]})");
  EXPECT_EQ(message("/solve?bits=0", example), "--bits: must be between 1 and 10000");
  EXPECT_EQ(message("/solve?method=fast", example).rfind("--method: unknown method 'fast'", 0), 0u);
  EXPECT_EQ(message("/solve?colour=red", example).rfind("unknown option 'colour'", 0), 0u);
  EXPECT_EQ(message("/solve?bits=12x", example), "--bits: expected a whole number, got '12x'");
  EXPECT_EQ(message("/solve?anytime=yes", example), "--anytime: expected true or false, got 'yes'");
  std::string six = R"({"source":[0,0],"destination":[1,0],"robots":[)";
  for (int i = 0; i < 6; ++i) six += std::string(i ? "," : "") + R"({"position":[)" + std::to_string(i) + R"(,1],"speed":1})";
  six += "]}";
  EXPECT_EQ(message("/solve", six), "robots: more than 5 robots");
  EXPECT_EQ(message("/solve", std::string(200000, ' '), 413), "request body larger than --max-body");
  const auto missing = client.Get("/nothing");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  // still serving after all that
  const auto ok = client.Post("/solve", example, "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
}

}  // namespace
