// SPDX-License-Identifier: LGPL-3.0-or-later
// One entry point for every method (docs/cli.md "Commands").
//
// Contracts (docs/architecture.md "Contracts of the library"): solve() may
// be called from several threads at once on different arguments; it works
// in any floating-point rounding mode and restores it; every certified
// number's relative width is at most 2^-options.bits, except the `exact`
// method's delivery time (width set by options.exact.gap) and a value that
// is exactly 0 without a proof of it (a tiny absolute width around 0).
// Bad input throws Input_error (Unsupported_error, Budget_error) naming the
// field; Internal_error means a proof step failed.
#ifndef PONYX_SOLVE_HPP
#define PONYX_SOLVE_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>
#include <ponyx/result.hpp>
#include <ponyx/options.hpp>

#include <string>

PONYX_BEGIN_EXPORTS
namespace ponyx {

enum class Method { automatic, two_robot, exact, grid, online };

/// Parses a method name of docs/cli.md; throws Input_error on an unknown one.
Method parse_method(const std::string& name);

/// The checks of validate_instance (instance.hpp); solve calls it first.
inline void validate(const Instance& instance) { validate_instance(instance); }

/// Solves with the given method. `automatic` picks the best certified method
/// available: the one-robot walk, the two-robot solver (n = 2) and the exact
/// n-robot solver (n >= 3). Unavailable methods throw Unsupported_error.
Result solve(const Instance& instance, Method method, const Solve_options& options = {});

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
