// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx plot FILE -o OUT.svg: solve and draw (docs/cli.md "plot").
#include "cli/cli.hpp"

#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/svg.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

namespace ponyx::cli {

namespace {
std::string text_of(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}
bool is_tikz(std::string path) {
  for (char& c : path) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const std::string ext : {".tikz", ".tex"})
    if (path.size() > ext.size() && path.compare(path.size() - ext.size(), std::string::npos, ext) == 0) return true;
  return false;
}
}  // namespace

Command add_plot(CLI::App& app) {
  struct Flags {
    Solver_flags solver;
    std::string file, out, title, style = "paper", compare;
    double width = 0, font_size = 0;
    bool no_notation = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("plot", "Solve a JSON instance and draw it: ponyx plot FILE -o OUT.svg");
  sub->add_option("FILE", f->file, "Instance file (JSON), or - for standard input")->required();
  sub->add_option("-o,--output", f->out,
                  "File to write: .svg, .png or .pdf (PNG and PDF by rsvg-convert), .tikz or .tex (a tikzpicture); - for "
                  "SVG on standard output")
      ->required();
  sub->add_option("--title", f->title, "Heading of the picture (none by default)");
  sub->add_option("--style", f->style, "paper (pt, 240 wide, 9 pt text) | screen (px, 720 wide, 13 px text)")
      ->capture_default_str();
  CLI::Option* width = sub->add_option("--width", f->width, "Canvas width in the style's unit (pt or px), 50..10000; default: the style's");
  CLI::Option* font = sub->add_option("--font-size", f->font_size, "Text size in the style's unit, 2..200; default: the style's");
  CLI::Option* compare = sub->add_option("--compare", f->compare,
                  "Also solve with this method and draw its schedule in thin lines (e.g. online against the optimum)");
  sub->add_flag("--no-notation", f->no_notation, "Leave out the paper's construction (K, L, C, R, Q, beta, alpha)");
  add_solver_options(*sub, f->solver);
  return {sub, [f, width, font, compare] {
            apply_limits(f->solver.limits, f->solver.anytime ? answer_grace(f->solver.limits) : 0);
            const Method m = method_of(f->solver, false);
            check_bits(f->solver.bits);
            Svg_options svg;
            svg.title = f->title;
            if (f->style == "paper") svg.style = Figure_style::paper;
            else if (f->style == "screen") svg.style = Figure_style::screen;
            else throw Input_error("--style: expected paper or screen, got '" + f->style + "'");
            if (width->count() && !(std::isfinite(f->width) && f->width >= 50 && f->width <= 10000))
              throw Input_error("--width: expected 50 to 10000 (pt or px), got '" + text_of(f->width) + "'");
            if (font->count() && !(std::isfinite(f->font_size) && f->font_size >= 2 && f->font_size <= 200))
              throw Input_error("--font-size: expected 2 to 200 (pt or px), got '" + text_of(f->font_size) + "'");
            if (compare->count() && f->compare.empty()) throw Input_error("--compare: expected a method, got ''");
            svg.width = f->width;
            svg.font_size = f->font_size;
            svg.notation = !f->no_notation;
            std::optional<Method> other;
            if (!f->compare.empty()) {
              Solver_flags c = f->solver;
              c.method = f->compare;
              try {
                other = method_of(c, false);
              } catch (const Input_error& e) {
                throw Input_error(std::string(e.what()).replace(0, std::string("--method").size(), "--compare"));
              }
            }
            const Instance instance = parse_instance(read_input(f->file));
            Solve_options options = solve_options_of(f->solver);
            options.algebraic = Algebraic_output::none;
            const Result r = solve(instance, m, options);
            if (other) {
              try {
                svg.compare = solve(instance, *other, options);
              } catch (const Input_error& e) {  // e.g. two-robot on three robots: say which option
                throw Input_error("--compare " + f->compare + ": " + e.what());
              }
            }
            if (is_tikz(f->out))
              write_file(f->out, render_tikz(instance, r, svg), "--output");
            else
              write_svg(f->out, render_svg(instance, r, svg), "--output");
            std::cout.flush();  // a failed write is reported, not a success
            if (!std::cout) throw Output_error(errno);
            auto time = [](const Certified_number& t) {  // any magnitude (a double overflows past 1e308)
              return std::isfinite(t.value) && (t.value == 0 || std::abs(t.value) > 1e-300)
                         ? text_of(t.value)
                         : to_directed_decimal((t.lower + t.upper) / 2, 6, true);
            };
            std::cerr << "ponyx: wrote " << (f->out == "-" ? std::string("standard output") : f->out) << " ("
                      << r.method;
            if (r.status == "budget")  // an interval that has not closed: both ends
              std::cerr << ", T in [" << to_directed_decimal(r.delivery_time.lower, 6, true) << ", "
                        << to_directed_decimal(r.delivery_time.upper, 6, false) << "], budget";
            else
              std::cerr << ", T = " << time(r.delivery_time);
            if (svg.compare) std::cerr << "; " << svg.compare->method << ", T = " << time(svg.compare->delivery_time);
            std::cerr << ")\n";
          }};
}

}  // namespace ponyx::cli
