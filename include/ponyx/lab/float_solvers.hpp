// SPDX-License-Identifier: LGPL-3.0-or-later
// Floating-point two-robot solvers: foils for validation and the
// speed anchor for benchmarks. Never used for a certified answer; every
// number here is a plain double.
#ifndef PONYX_FLOAT_SOLVERS_HPP
#define PONYX_FLOAT_SOLVERS_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>

#include <string>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

struct Float_result {
  bool ok = false;
  std::string failure;     ///< why not ok (not applicable, no convergence)
  std::string case_label;  ///< the solver's own case decision (docs/math.md §2 names)
  double T = 0;            ///< delivery time
  bool has_handover = false;
  double x = 0, y = 0, t = 0;  ///< handover point and time
  bool applicable = true;  ///< false: the method does not cover the instance (not a failure)
};

/// float-closed-form: the paper's Algorithm 1 (slow robot at the source) in
/// double: sin(beta) <= 1/v test, alpha = pi - beta - asin(v sin beta), and for
/// the bisector point a golden-section search over the Apollonius circle.
/// Not applicable (ok = false) when the slow robot does not start at S.
Float_result float_closed_form(const Instance& instance);

/// float-sampling: dense sampling of the handover locus (the boundary of F
/// in polar angle around S) plus golden-section refinement, in double.
Float_result float_sampling(const Instance& instance, int samples = 720);

/// float-nlopt: min over M of max((a + |SM|)/u_s, |KM|/u_f) + |MD|/u_f
/// (Nelder–Mead, NLopt) against both solos, in double.
Float_result float_nlopt(const Instance& instance);

/// float-newton: the lean double solver (the speed anchor of bench/): the
/// case tests of docs/math.md §2 in double, the straight case's quadratic, and
/// for the tangent case the certified fast path's first phase (49 samples of
/// f(s) on the oval, golden section, Newton on f') without its proof.
Float_result float_newton(const Instance& instance);

/// The names above, for --method / --solver.
std::vector<std::string> float_solver_names();
Float_result solve_float(const std::string& name, const Instance& instance);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
