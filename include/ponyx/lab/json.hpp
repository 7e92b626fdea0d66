// SPDX-License-Identifier: LGPL-3.0-or-later
// JSON output of the lab's objects (docs/cli.md: `solve --method float-…`,
// `ratio`, `worst-case`).
#ifndef PONYX_LAB_JSON_HPP
#define PONYX_LAB_JSON_HPP

#include <ponyx/export.hpp>

#include <ponyx/lab/float_solvers.hpp>
#include <ponyx/lab/ratio.hpp>

#include <string>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// A float baseline's answer: `"certified": false`, plain doubles only.
std::string to_json(const Float_result& result, const std::string& method, int indent = 2);

/// `ponyx ratio` / `ponyx worst-case` output objects.
std::string to_json(const Ratio_result& ratio, int indent = 2);
std::string to_json(const Worst_case_result& worst, int indent = 2);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
