// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx serve: a local HTTP server with the explorer page and a JSON API
// (docs/cli.md "serve"): the same JSON in and out as solve, ratio, plot.
#include "cli/cli.hpp"
#include "cli/serve_page.hpp"

#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/lab/json.hpp>
#include <ponyx/lab/ratio.hpp>
#include <ponyx/svg.hpp>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>

namespace ponyx::cli {

namespace {

struct Serve_flags {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::size_t max_body = 1 << 20, max_robots = 1000;
  int max_bits = 2000;
  double request_timeout = 5;
};

// The options of a request from its query: the names of solve's options
// without the dashes (method, bits, algebraic, gap, max-nodes, epsilon,
// neighbours, anytime=true|false); checked as the command line checks them.
Solver_flags flags_of(const httplib::Request& req, std::string& algebraic, const Serve_flags& s) {
  Solver_flags f;
  // The query string only: a form-encoded body (curl --data) is the
  // instance, not options.
  httplib::Params query;
  if (const auto q = req.target.find('?'); q != std::string::npos)
    httplib::detail::parse_query_text(req.target.substr(q + 1), query);
  for (const auto& [key, value] : query) {
    const auto number = [&, &key = key, &value = value](auto& out) {
      char* end = nullptr;
      const double x = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !std::isfinite(x) || x != std::floor(x) || x < 0 || x > 4e9)
        throw Input_error("--" + key + ": expected a whole number, got '" + value + "'");
      out = static_cast<std::decay_t<decltype(out)>>(x);
    };
    if (key == "method") f.method = value;
    else if (key == "bits") number(f.bits);
    else if (key == "algebraic") algebraic = value;
    else if (key == "gap") {
      char* end = nullptr;
      f.gap = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !(f.gap >= 1e-300 && f.gap <= 0.5))
        throw Input_error("--gap: expected a number from 1e-300 to 0.5, got '" + value + "'");
    } else if (key == "max-nodes") number(f.max_nodes);
    else if (key == "epsilon") f.epsilon = value;
    else if (key == "neighbours") number(f.neighbours);
    else if (key == "anytime") {
      if (value != "true" && value != "false")
        throw Input_error("--anytime: expected true or false, got '" + value + "'");
      f.anytime = value == "true";
    } else throw Input_error("unknown option '" + key + "' (method, bits, algebraic, gap, max-nodes, epsilon, neighbours, anytime)");
  }
  check_bits(f.bits);
  if (f.bits > s.max_bits)
    throw Input_error("--bits: at most " + std::to_string(s.max_bits) + " here (ponyx serve --max-bits)");
  if (f.neighbours != 4 && f.neighbours != 8) throw Input_error("--neighbours: must be 4 or 8");
  if (algebraic != "all" && algebraic != "parameter" && algebraic != "none")
    throw Input_error("--algebraic: expected all, parameter or none, got '" + algebraic + "'");
  return f;
}

Instance instance_of(const httplib::Request& req, const Serve_flags& s) {
  Parse_limits limits;
  limits.max_robots = s.max_robots;
  return parse_instance(req.body, limits);
}

void reply_error(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(nlohmann::json{{"error", message}}.dump() + "\n", "application/json");
}

// Runs a handler; Input_error and its kind -> 400 with the exit-2 message.
template <class F>
httplib::Server::Handler guarded(F f) {
  return [f](const httplib::Request& req, httplib::Response& res) {
    try {
      f(req, res);
    } catch (const Input_error& e) {
      reply_error(res, 400, e.what());
    } catch (const std::bad_alloc&) {
      reply_error(res, 500, "internal error: out of memory");
    } catch (const std::exception& e) {
      reply_error(res, 500, std::string("internal error: ") + e.what());
    }
  };
}

}  // namespace

Command add_serve(CLI::App& app) {
  auto f = std::make_shared<Serve_flags>();
  CLI::App* sub = app.add_subcommand("serve", "A local HTTP server: the explorer page and a JSON API (/solve, /ratio, /plot)");
  sub->add_option("--host", f->host, "Address to listen on (127.0.0.1: this machine only)")->capture_default_str();
  sub->add_option("--port", f->port, "Port (0: any free port, printed on standard error)")
      ->check(ranged(0, 65535))
      ->capture_default_str();
  sub->add_option("--max-body", f->max_body, "Largest request body in bytes (larger: 413)")
      ->check(ranged(std::size_t{1}, std::size_t{1} << 30))
      ->capture_default_str();
  sub->add_option("--max-robots", f->max_robots, "Most robots of a request's instance")
      ->check(ranged(std::size_t{1}, std::size_t{1000000}))
      ->capture_default_str();
  sub->add_option("--max-bits", f->max_bits, "Largest --bits a request may ask")
      ->check(ranged(1, 10000))
      ->capture_default_str();
  sub->add_option("--request-timeout", f->request_timeout, "Seconds a solve may take (then 400, time limit exceeded)")
      ->check(ranged(0.001, 3600.0))
      ->capture_default_str();
  return {sub, [f] {
            const Serve_flags& s = *f;
            httplib::Server server;
            server.set_payload_max_length(s.max_body);
            // A reply is written as headers, then body: without TCP_NODELAY the
            // body waits for the client's delayed ACK of the headers (about
            // 40 ms on Linux) on every request of a kept-alive connection.
            server.set_tcp_nodelay(true);
            server.set_keep_alive_max_count(1000);
            server.set_read_timeout(10, 0);
            server.set_write_timeout(10, 0);
            const auto options_for = [&s](const Solver_flags& flags) {
              Solve_options o = solve_options_of(flags);
              o.deadline = std::chrono::steady_clock::now() +
                           std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(s.request_timeout));
              return o;
            };
            server.Get("/", [](const httplib::Request&, httplib::Response& res) {
              res.set_content(serve_page, "text/html; charset=utf-8");
            });
            server.Post("/solve", guarded([&](const httplib::Request& req, httplib::Response& res) {
              std::string algebraic = "all";
              const Solver_flags flags = flags_of(req, algebraic, s);
              const Method m = method_of(flags, false);
              Solve_options o = options_for(flags);
              o.algebraic = algebraic_level(algebraic);
              res.set_content(to_json(solve(instance_of(req, s), m, o)) + "\n", "application/json");
            }));
            server.Post("/ratio", guarded([&](const httplib::Request& req, httplib::Response& res) {
              std::string algebraic = "none";
              const Solver_flags flags = flags_of(req, algebraic, s);
              Solve_options o = options_for(flags);
              o.algebraic = Algebraic_output::none;
              res.set_content(to_json(competitive_ratio(instance_of(req, s), o)) + "\n", "application/json");
            }));
            server.Post("/plot", guarded([&](const httplib::Request& req, httplib::Response& res) {
              std::string algebraic = "none";
              const Solver_flags flags = flags_of(req, algebraic, s);
              const Method m = method_of(flags, false);
              Solve_options o = options_for(flags);
              o.algebraic = Algebraic_output::none;
              const Instance in = instance_of(req, s);
              res.set_content(render_svg(in, solve(in, m, o)), "image/svg+xml");
            }));
            server.set_error_handler([](const httplib::Request&, httplib::Response& res) {
              if (res.status == 413)
                reply_error(res, 413, "request body larger than --max-body");
              else if (res.status == 404)
                reply_error(res, 404, "no such page (GET /, POST /solve, /ratio, /plot)");
            });
            const int port = s.port == 0 ? server.bind_to_any_port(s.host) : (server.bind_to_port(s.host, s.port) ? s.port : -1);
            if (port < 0) throw Input_error("--port: cannot listen on " + s.host + ":" + std::to_string(s.port));
            std::cerr << "ponyx serve: listening on http://" << s.host << ":" << port << "/" << std::endl;
            server.listen_after_bind();
          }};
}

}  // namespace ponyx::cli
