// SPDX-License-Identifier: LGPL-3.0-or-later
// A reproducible check of the paper's numeric claims: everything
// computed by the engine, nothing copied.
#ifndef PONYX_PAPER_CLAIMS_HPP
#define PONYX_PAPER_CLAIMS_HPP

#include <ponyx/export.hpp>

#include <ponyx/instance.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// A proved lower bound on the optimal delivery time for any number of
/// robots: the message leaves S no earlier than the first robot arrives
/// there, and then moves at most at the top speed:
/// T_opt >= min_i |p_i S| / v_i + |SD| / max_i v_i. Returns a rational <= the bound.
Rational delivery_lower_bound(const Instance& instance);

/// Theorem 4.4's construction as printed: n robots on line SD (S = 0, D = 1),
/// v_0 = 1, v_{i+1} = v_i (1 - 2^{i+2} / (2^{n+1} - 2^{i+1} - 3)), p_i = 4 v_i - 1.
Instance theorem44_instance(int n);

struct Claim {
  std::string name;      ///< e.g. "Theorem 4.4, n = 5"
  std::string paper;     ///< the paper's value
  std::string computed;  ///< the engine's (certified) value or interval
  std::string verdict;   ///< "agrees", "disagrees", "not computed yet: ..."
};

struct Paper_claims_options {
  std::size_t random_two_robot = 10000;  ///< Theorem 4.1 instances (the full run: 1e5)
  std::size_t random_n_robot = 200;      ///< Theorem 4.3 instances per n
  std::uint64_t seed = 1;
  std::size_t worst_case_trials = 5;
  std::size_t worst_case_evaluations = 300;  ///< per restart
  unsigned game_restarts = 4;            ///< Section 5 parameter searches
  unsigned helper_game_evaluations = 1500;  ///< the three-robot game's search, per start (0: not run)
  std::size_t algorithm1_per_family = 200;  ///< Algorithm 1 check: instances per family (3 families)
  int theorem44_max_n = 10;                 ///< Theorem 4.4's construction for n = 3 .. this
  /// "Theorem 4.4 revisited": directory of the search's worst instances
  /// `worst-case-n<N>.json` of N robots (data/paper/online); empty: no
  /// column. A missing file leaves its cell empty; an unreadable directory, a
  /// file that is no instance or has another robot count: Input_error.
  std::string worst_cases_dir;
  int revisited_max_n = 16;        ///< rows n = 2 .. this (the relay family's bound)
  int revisited_exact_max_n = 8;   ///< certify the family's T_opt up to this n (exact method)
};

std::vector<Claim> check_paper_claims(const Paper_claims_options& options);

/// One row of "Theorem 4.4 revisited" (docs/math.md §5.1, §5.2): for n
/// robots, the paper's claim and three certified values.
struct Theorem44_row {
  int n = 0;
  Rational claim;                            ///< 2 - 2/(2^n - 1)
  std::optional<Certified_number> printed;   ///< ratio of the construction as printed (3 <= n <= 8)
  std::optional<Certified_number> best_found;  ///< ratio of worst-case-n<N>.json
  std::string best_found_file;
  Rational family_lower;                     ///< relay family: T_on / T_opt >= this, exactly
  std::optional<Certified_number> family;    ///< its ratio with T_opt certified (n <= revisited_exact_max_n)
};

std::vector<Theorem44_row> theorem44_revisited(const Paper_claims_options& options);
/// The section "Theorem 4.4 revisited" of the report (a Markdown table).
std::string theorem44_markdown(const std::vector<Theorem44_row>& rows, const Paper_claims_options& options);
std::string paper_claims_markdown(const std::vector<Claim>& claims, const Paper_claims_options& options);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
