// SPDX-License-Identifier: LGPL-3.0-or-later
// Pictures of an instance and its solution, as SVG or as TikZ for LaTeX
// (docs/cli.md "plot"). Drawing only: the geometry is sampled in double;
// the numbers shown are the certified ones, rounded for display (the JSON
// result keeps them exact).
#ifndef PONYX_SVG_HPP
#define PONYX_SVG_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>
#include <ponyx/result.hpp>

#include <optional>
#include <string>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// `paper`: sizes in pt (the SVG's width and height say so), a canvas of
/// 240 pt with 9 pt text, made to be printed at its size or a little below;
/// `screen`: 720 px with 13 px text.
enum class Figure_style { paper, screen };

struct Svg_options {
  std::string title;  ///< a heading above the picture (none by default)
  Figure_style style = Figure_style::paper;
  double width = 0;      ///< canvas width in the style's unit (pt or px); 0: the style's default
  double font_size = 0;  ///< text size in the same unit; 0: the style's default
  /// The paper's construction where it applies (two robots, v > 1): K and L,
  /// the Apollonius circle's centre C and radius R (slow robot at S) with
  /// the angles β = ∠SKD and α = ∠KCM; for a slow robot off S the circle
  /// (K, v|LS|), the point Q on it, the circle of S and Q with centre C_β
  /// through M, and S as the centre of similitude of the circles (K, v|LS|)
  /// and (C, v|LS|/(v² − 1)) (paper Section 2; docs/math.md §2).
  bool notation = true;
  /// A second schedule of the same instance, drawn in thin lines over the
  /// first (e.g. the online algorithm against the optimum); its handover
  /// points are M′.
  std::optional<Result> compare{};
};

/// What every picture draws: S, D, the robots (hollow circles in the robot's
/// colour), the trajectories with arrows, the handover points (white
/// diamonds) and, for two robots, the boundary of F (Apollonius circle or
/// Cartesian oval) and in the tangent case the ellipse with foci K and D
/// through M; for the grid method its grid. Each robot keeps one colour and
/// one dash pattern in every picture of an instance (robot_colour).
/// Labels are placed where they overlap neither each other nor a point.
/// SVG elements carry classes (`source`, `destination`, `robot`,
/// `boundary-F`, `ellipse`, `trajectory`, `compare`, `handover`, `label`,
/// `notation`, `grid`, `legend`, `caption`, `title`); trajectories and
/// robots `data-robot`, handover points `data-x`/`data-y`.
std::string render_svg(const Instance& instance, const Result& result, const Svg_options& options = {});

/// The same picture as a `tikzpicture` (PGF/TikZ; needs
/// \usetikzlibrary{arrows.meta}), in pt, with the SVG's layout; labels in
/// math mode where they are the paper's notation.
std::string render_tikz(const Instance& instance, const Result& result, const Svg_options& options = {});

/// A placed label: its text (UTF-8; `_` starts a subscript in the paper's
/// notation), what it names, and its box on the canvas (x right, y down) in
/// the picture's unit, as the layout reserves it.
struct Figure_label {
  std::string text;
  std::string role;  ///< source, destination, robot, handover, notation, legend, caption, title
  double x0, y0, x1, y1;
  double font_size;
};
/// A drawn point (S, D, a robot, a handover point, a construction point):
/// its SVG class, centre and radius on the canvas.
struct Figure_mark {
  std::string cls;
  double x, y, r;
};
struct Figure_layout {
  double width = 0, height = 0, font_size = 0;
  std::vector<Figure_label> labels;
  std::vector<Figure_mark> marks;
};
/// The layout render_svg and render_tikz draw (for tests and front ends).
Figure_layout layout_figure(const Instance& instance, const Result& result, const Svg_options& options = {});

/// The colour (#rrggbb) and SVG dash pattern ("" for solid) of the robot at
/// `index` of an instance's robot list: the same in every picture.
struct Robot_style {
  std::string colour, dash;
};
Robot_style robot_style(std::size_t index);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
