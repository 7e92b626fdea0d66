// SPDX-License-Identifier: LGPL-3.0-or-later
// SVG pictures of an instance and its solution. Drawing only: the
// geometry is sampled in double; the numbers in the caption are the
// certified ones.
#ifndef PONYX_SVG_HPP
#define PONYX_SVG_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>
#include <ponyx/result.hpp>

#include <string>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// S, D, the robots (labelled with id and speed), for two robots the boundary
/// of F (Apollonius circle or Cartesian oval) and, in the tangent case, the
/// ellipse with foci K and D through the handover point; the trajectories with
/// arrows, the handover point with its time, a legend and a caption with the
/// delivery time and the case. Elements carry classes (`source`,
/// `destination`, `robot`, `boundary-F`, `ellipse`, `trajectory`,
/// `handover`) and the handover point `data-x`/`data-y` attributes.
/// For n robots the relay chain, for the grid method the robots' grid routes.
std::string render_svg(const Instance& instance, const Result& result);

struct Svg_options {
  std::string title;  ///< a heading above the picture (e.g. the paper's figure)
};
std::string render_svg(const Instance& instance, const Result& result, const Svg_options& options);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
