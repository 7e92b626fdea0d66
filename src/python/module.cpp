// SPDX-License-Identifier: LGPL-3.0-or-later
// The native half of the Python module `ponyx` (docs/python.md): JSON text
// in, the library's objects out, the GIL released while solving. The Python
// half (ponyx/__init__.py) turns them into Python objects with Fractions.
//
// Interrupts: a long solve runs on a worker thread while the calling thread
// waits with the GIL released and checks for signals every 20 ms; on
// Ctrl-C (KeyboardInterrupt) it sets Solve_options::cancel, waits for the
// solve to stop at its next check and raises.
#include <ponyx/batch.hpp>
#include <ponyx/error.hpp>
#include <ponyx/graph_delivery.hpp>
#include <ponyx/graph_io.hpp>
#include <ponyx/io.hpp>
#include <ponyx/lab/json.hpp>
#include <ponyx/lab/ratio.hpp>
#include <ponyx/lab/relay_family.hpp>
#include <ponyx/number.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/svg.hpp>
#include <ponyx/version.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cfloat>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

namespace py = pybind11;

namespace ponyx::python {

namespace {

/// A solved instance: what to_json and render_svg need.
struct Solution {
  Instance instance;
  Result result;
};

/// Runs f(cancel) so that Ctrl-C interrupts it: on a worker thread when
/// `long_running`, else on this thread; the GIL is released either way.
template <class F>
auto interruptible(bool long_running, F f) -> decltype(f(static_cast<const std::atomic<bool>*>(nullptr))) {
  using R = decltype(f(static_cast<const std::atomic<bool>*>(nullptr)));
  if (!long_running) {
    py::gil_scoped_release release;
    return f(nullptr);
  }
  std::atomic<bool> cancel{false};
  std::optional<R> value;
  std::exception_ptr error;
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::thread worker;
  {
    py::gil_scoped_release release;
    worker = std::thread([&] {
      try {
        value.emplace(f(&cancel));
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(m);
      done = true;
      cv.notify_one();
    });
  }
  for (;;) {
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(m);
      if (cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; })) break;
    }
    if (PyErr_CheckSignals() != 0) {  // a Python exception (KeyboardInterrupt) is set
      cancel = true;
      {
        py::gil_scoped_release release;
        worker.join();
      }
      throw py::error_already_set();
    }
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  if (error) std::rethrow_exception(error);
  return std::move(*value);
}

struct Options {
  std::string method = "auto";
  int bits = 64;
  std::string algebraic = "none";
  bool statistics = false;
  double gap = 1e-9;
  std::size_t max_nodes = 0;  // 0: the method's default
  std::string epsilon = "1/10";
  int neighbours = 4;
  double timeout = 0;  // seconds; 0: none
  bool anytime = false;
};

Solve_options solve_options(const Options& o) {
  Solve_options s;
  s.bits = o.bits;
  if (o.algebraic == "none")
    s.algebraic = Algebraic_output::none;
  else if (o.algebraic == "parameter")
    s.algebraic = Algebraic_output::parameter;
  else if (o.algebraic == "all")
    s.algebraic = Algebraic_output::all;
  else
    throw Input_error("--algebraic: expected all, parameter or none, got '" + o.algebraic + "'");
  s.statistics = o.statistics;
  if (!(o.gap >= 1e-300 && o.gap <= 0.5)) throw Input_error("--gap: expected a number from 1e-300 to 0.5");
  s.exact.gap = o.gap;
  if (o.max_nodes > 4000000000u) throw Input_error("--max-nodes: must be between 1 and 4000000000");
  if (o.max_nodes) s.exact.max_nodes = s.grid.max_nodes = o.max_nodes;
  s.exact.anytime = o.anytime;
  if (o.neighbours != 4 && o.neighbours != 8) throw Input_error("--neighbours: must be 4 or 8");
  std::string why;
  if (!parse_rational(o.epsilon, s.grid.epsilon_prime, why) || s.grid.epsilon_prime <= 0)
    throw Input_error("--epsilon: expected a positive number, got '" + o.epsilon + "'");
  s.grid.neighbours = o.neighbours;
  if (!(o.timeout >= 0 && o.timeout <= 1e7)) throw Input_error("--timeout: expected seconds from 0 to 10^7");
  if (o.timeout > 0)
    s.deadline = std::chrono::steady_clock::now() +
                 std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(o.timeout));
  return s;
}

Method method_of(const std::string& name) {
  try {
    return parse_method(name);
  } catch (const Input_error&) {
    throw Input_error("--method: unknown method '" + name + "' (expected auto, two-robot, exact, grid or online)");
  }
}

Options options_from(const py::kwargs& kw) {
  Options o;
  for (auto item : kw) {
    const std::string key = py::str(item.first);
    py::handle v = item.second;
    if (key == "method") o.method = v.cast<std::string>();
    else if (key == "bits") o.bits = v.cast<int>();
    else if (key == "algebraic") o.algebraic = v.cast<std::string>();
    else if (key == "statistics") o.statistics = v.cast<bool>();
    else if (key == "gap") o.gap = v.cast<double>();
    else if (key == "max_nodes") o.max_nodes = v.is_none() ? 0 : v.cast<std::size_t>();
    else if (key == "epsilon") o.epsilon = v.cast<std::string>();
    else if (key == "neighbours") o.neighbours = v.cast<int>();
    else if (key == "timeout") o.timeout = v.is_none() ? 0 : v.cast<double>();
    else if (key == "anytime") o.anytime = v.cast<bool>();
    else throw Input_error("unknown option '" + key + "'");
  }
  return o;
}

// Text from the library as a Python str; bytes that are no UTF-8 (quoted
// input) shown as \xHH, as the command line's batch writes them. Null with
// the Python error set when even that fails.
PyObject* decoded(std::string_view text) {
  return PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "backslashreplace");
}

Batch_options batch_options(const py::kwargs& kw, unsigned threads) {
  const Options o = options_from(kw);
  Batch_options bo;
  bo.method = method_of(o.method);
  bo.solve = solve_options(o);
  bo.threads = threads;
  return bo;
}

// Outward rounding of an exact bound to a double.
// (beyond the double range: the largest double below, infinity above)
double down(const Rational& q) {
  double d = to_nearest_double(q);
  if (std::isinf(d) && d > 0) return DBL_MAX;
  if (std::isfinite(d) && exact_rational(d) > q) d = std::nextafter(d, -INFINITY);
  return d;
}
double up(const Rational& q) {
  double d = to_nearest_double(q);
  if (std::isinf(d) && d < 0) return -DBL_MAX;
  if (std::isfinite(d) && exact_rational(d) < q) d = std::nextafter(d, INFINITY);
  return d;
}

}  // namespace

}  // namespace ponyx::python

PYBIND11_MODULE(_ponyx, m) {
  using namespace ponyx;
  using namespace ponyx::python;
  m.doc() = "Native part of ponyx (use the package `ponyx`, not this module)";

  // Most general first: pybind11 tries the last registered translator first.
  static py::exception<Input_error> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<Unsupported_error> unsupported_error(m, "UnsupportedError", input_error.ptr());
  static py::exception<Budget_error> budget_error(m, "BudgetError", unsupported_error.ptr());
  static py::exception<Deadline_error> deadline_error(m, "DeadlineError", budget_error.ptr());
  static py::exception<Internal_error> internal_error(m, "InternalError", PyExc_RuntimeError);
  // Messages may quote input bytes that are no UTF-8: shown as \xHH, as
  // the command line's batch writes them.
  py::register_exception_translator([](std::exception_ptr p) {
    const auto raise = [](PyObject* type, const char* what) {
      PyObject* text = decoded(what);
      if (!text) return;  // the decoding error stays set
      PyErr_SetObject(type, text);
      Py_DECREF(text);
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Cancelled_error& e) {
      raise(PyExc_KeyboardInterrupt, e.what());
    } catch (const Deadline_error& e) {
      raise(deadline_error.ptr(), e.what());
    } catch (const Budget_error& e) {
      raise(budget_error.ptr(), e.what());
    } catch (const Unsupported_error& e) {
      raise(unsupported_error.ptr(), e.what());
    } catch (const Input_error& e) {
      raise(input_error.ptr(), e.what());
    } catch (const Internal_error& e) {
      raise(internal_error.ptr(), e.what());
    }
  });

  py::class_<Solution>(m, "Solution")
      .def("json", [](const Solution& s, int indent) { return to_json(s.result, indent); }, py::arg("indent") = 2)
      .def("instance_json", [](const Solution& s, int indent) { return to_json(s.instance, indent); },
           py::arg("indent") = -1)
      .def("svg",
           [](const Solution& s, const std::string& title, const std::string& style, bool tikz) {
             Svg_options o;
             o.title = title;
             if (style == "screen") o.style = Figure_style::screen;
             else if (style != "paper") throw Input_error("style: expected paper or screen, got '" + style + "'");
             return tikz ? render_tikz(s.instance, s.result, o) : render_svg(s.instance, s.result, o);
           },
           py::arg("title") = "", py::arg("style") = "paper", py::arg("tikz") = false);

  m.def("version", [] { return std::string(version()); });
  m.def("dependency_versions", [] { return dependency_versions(); });
  // An instance text checked by the parser, written back with exact strings.
  m.def("normalise", [](const std::string& text) { return to_json(parse_instance(text), -1); });

  m.def("solve", [](const std::string& text, const py::kwargs& kw) {
    const Options o = options_from(kw);
    const Method method = method_of(o.method);
    Solve_options so = solve_options(o);
    // Parsing a large instance and the searches take long: interruptible.
    // (The two-robot and online solvers do not read the cancel flag: a
    // solve of theirs that runs long is waited for.)
    const bool long_running = method == Method::exact || method == Method::grid || method == Method::automatic ||
                              text.size() > (1u << 16);
    return interruptible(long_running, [&](const std::atomic<bool>* cancel) {
      so.cancel = cancel;
      Solution s{parse_instance(text), {}};
      s.result = solve(s.instance, method, so);
      return s;
    });
  });

  // Outcomes in input order: a Solution, an error message (str), or None
  // (not finished before the timeout).
  m.def("batch", [](const std::vector<std::string>& texts, unsigned threads, const py::kwargs& kw) {
    Batch_options bo = batch_options(kw, threads);
    std::vector<Batch_outcome> out = interruptible(true, [&](const std::atomic<bool>* cancel) {
      bo.solve.cancel = cancel;
      return solve_many(texts, bo);
    });
    py::list list;
    for (Batch_outcome& b : out) {
      if (b.status == Batch_outcome::Status::solved)
        list.append(py::cast(Solution{std::move(b.instance), std::move(b.result)}));
      else if (b.status == Batch_outcome::Status::failed) {
        const char* kind = b.error_kind == Batch_outcome::Error_kind::budget        ? "budget"
                           : b.error_kind == Batch_outcome::Error_kind::unsupported ? "unsupported"
                           : b.error_kind == Batch_outcome::Error_kind::internal    ? "internal"
                                                                                    : "input";
        py::object message = py::reinterpret_steal<py::object>(decoded(b.error));
        if (!message) throw py::error_already_set();
        list.append(py::make_tuple(kind, message));
      }
      else
        list.append(py::none());
    }
    return list;
  });

  // value, lower, upper of every delivery time as doubles (lower and upper
  // rounded outward, so [lower, upper] still encloses T), and a status:
  // 0 solved, 1 failed, 2 unfinished. In chunks: memory stays bounded.
  m.def("batch_values", [](const std::vector<std::string>& texts, unsigned threads, const py::kwargs& kw) {
    Batch_options bo = batch_options(kw, threads);
    const std::size_t n = texts.size();
    py::array_t<double> value(n), lower(n), upper(n);
    py::array_t<std::int8_t> status(n);
    double* pv = value.mutable_data();
    double* pl = lower.mutable_data();
    double* pu = upper.mutable_data();
    std::int8_t* ps = status.mutable_data();
    interruptible(true, [&](const std::atomic<bool>* cancel) {
      bo.solve.cancel = cancel;
      const std::size_t chunk = 8192;
      for (std::size_t begin = 0; begin < n; begin += chunk) {
        const std::size_t end = std::min(n, begin + chunk);
        std::vector<std::string> part(texts.begin() + static_cast<std::ptrdiff_t>(begin),
                                      texts.begin() + static_cast<std::ptrdiff_t>(end));
        std::vector<Batch_outcome> out = solve_many(part, bo);
        for (std::size_t i = 0; i < out.size(); ++i) {
          const std::size_t k = begin + i;
          if (out[i].status == Batch_outcome::Status::solved) {
            const Certified_number& t = out[i].result.delivery_time;
            pv[k] = t.value;
            pl[k] = down(t.lower);
            pu[k] = up(t.upper);
            ps[k] = 0;
          } else {
            pv[k] = pl[k] = pu[k] = NAN;
            ps[k] = out[i].status == Batch_outcome::Status::failed ? 1 : 2;
          }
        }
      }
      return 0;
    });
    return py::make_tuple(value, lower, upper, status);
  });

  m.def("ratio", [](const std::string& text, const py::kwargs& kw) {
    const Options o = options_from(kw);
    Solve_options so = solve_options(o);
    return interruptible(true, [&](const std::atomic<bool>* cancel) {
      so.cancel = cancel;
      const Ratio_result r = competitive_ratio(parse_instance(text), so);
      return std::make_pair(to_json(r, -1), to_json(r, 2));
    });
  });

  m.def("worst_case", [](std::size_t robots, std::size_t trials, std::uint64_t seed, std::size_t evaluations,
                         const std::string& algorithm, const std::string& start) {
    // The ranges are checked by worst_case_search (and before, with the
    // option names, by the Python wrapper).
    Worst_case_options o;
    o.robots = robots;
    o.trials = trials;
    o.seed = seed;
    o.evaluations = evaluations;
    o.algorithm = search_algorithm_named(algorithm);
    o.start = search_start_named(start);
    // NLopt's search cannot be cancelled: it runs with the GIL released.
    py::gil_scoped_release release;
    const Worst_case_result r = worst_case_search(o);
    return std::make_pair(to_json(r, -1), to_json(r, 2));
  });

  // The relay family (docs/math.md §5.1): (instance JSON, relay time, its
  // handover times and points) as exact strings.
  m.def("relay_family", [](std::size_t robots, int digits) {
    Relay_family_result r;
    {
      py::gil_scoped_release release;
      r = optimise_relay_family(robots, digits);
    }
    std::vector<std::pair<std::string, std::string>> handovers;
    for (std::size_t i = 0; i < r.schedule.handover_time.size(); ++i)
      handovers.emplace_back(to_exact_string(r.schedule.handover_time[i]), to_exact_string(r.schedule.handover_x[i]));
    return py::make_tuple(to_json(r.instance, -1), to_exact_string(r.schedule.time), handovers);
  });

  // A graph file as `ponyx graph` reads it: (compact, indented) result JSON.
  m.def("graph", [](const std::string& text, const std::string& path, const std::string& agents,
                    bool nodes_only, const std::string& format) {
    Graph_instance g;
    Graph_delivery d;
    {
      py::gil_scoped_release release;
      if (format == "json") {
        g = parse_graph_json(text);
      } else {
        std::ifstream file(path, std::ios::binary);
        if (!file) throw Input_error("FILE: cannot open '" + path + "'");
        g = format == "dot"       ? parse_dot(file, path, agents)
            : format == "graphml" ? parse_graphml(file, path, agents)
                                  : parse_dimacs(file, path, agents);
      }
      Graph_delivery_options o;
      o.inside_edges = !nodes_only;
      d = fast_delivery(g.node_ids.size(), g.edges, g.agents, g.source, g.target, o);
    }
    return std::make_pair(to_json(g, d, -1), to_json(g, d, 2));
  });

  // Graphs: numbers as exact strings (decimal or p/q) both ways.
  m.def("fast_delivery", [](std::size_t nodes, const std::vector<std::tuple<std::size_t, std::size_t, std::string>>& edges,
                            const std::vector<std::tuple<std::string, std::size_t, std::string, std::string>>& agents,
                            std::size_t s, std::size_t y, bool inside_edges) {
    auto exact = [](const std::string& text, const std::string& field) {
      Rational q;
      std::string why;
      if (!parse_rational(text, q, why)) throw Input_error(field + ": " + why);
      return q;
    };
    std::vector<Graph_edge> es;
    for (std::size_t i = 0; i < edges.size(); ++i)
      es.push_back({std::get<0>(edges[i]), std::get<1>(edges[i]),
                    exact(std::get<2>(edges[i]), "edges[" + std::to_string(i) + "].length")});
    std::vector<Graph_agent> as;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const std::string f = "agents[" + std::to_string(i) + "]";
      as.push_back({std::get<0>(agents[i]), std::get<1>(agents[i]), exact(std::get<2>(agents[i]), f + ".speed"),
                    exact(std::get<3>(agents[i]), f + ".release")});
    }
    Graph_delivery_options o;
    o.inside_edges = inside_edges;
    Graph_delivery d;
    {
      py::gil_scoped_release release;
      d = fast_delivery(nodes, es, as, s, y, o);
    }
    py::dict r;
    r["reachable"] = d.reachable;
    r["time"] = to_exact_string(d.time);
    r["chain"] = d.chain;
    py::list hs;
    for (const Graph_handover& h : d.handovers) {
      py::dict e;
      e["from"] = h.from;
      e["to"] = h.to;
      e["u"] = h.u;
      e["v"] = h.v;
      e["offset"] = to_exact_string(h.offset);
      e["time"] = to_exact_string(h.time);
      hs.append(e);
    }
    r["handovers"] = hs;
    py::list ls;
    for (const Graph_leg& l : d.legs) {
      py::dict e;
      e["agent"] = l.agent;
      e["u"] = l.u;
      e["v"] = l.v;
      e["length"] = to_exact_string(l.length);
      e["enter_offset"] = to_exact_string(l.enter_offset);
      e["exit_offset"] = to_exact_string(l.exit_offset);
      e["depart"] = to_exact_string(l.depart);
      e["arrive"] = to_exact_string(l.arrive);
      ls.append(e);
    }
    r["legs"] = ls;
    r["settled"] = d.settled;
    return r;
  });
}
