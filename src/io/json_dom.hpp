// SPDX-License-Identifier: LGPL-3.0-or-later
// The result schema as nlohmann::json values (docs/cli.md "Result"): the
// building blocks of to_json, for the layers above io that print objects
// containing results (the lab's ratio and worst-case reports).
#ifndef PONYX_IO_JSON_DOM_HPP
#define PONYX_IO_JSON_DOM_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>
#include <ponyx/result.hpp>

#include <nlohmann/json.hpp>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// {"value", "lower", "upper"[, "algebraic"]} of one certified number.
nlohmann::json certified_json(const Certified_number& c);
/// A whole result object (keys in nlohmann's sorted order).
nlohmann::json result_json(const Result& r);
/// An instance with every number as an exact string.
nlohmann::json instance_json(const Instance& in);

}  // namespace ponyx::internal

PONYX_END_EXPORTS
#endif
