// SPDX-License-Identifier: LGPL-3.0-or-later
// libFuzzer: parse, then solve instances of one or two robots whose numbers
// are of moderate size (huge numbers are the parser fuzzer's business; here
// they would only make each run slow). Every solve must succeed with sound
// output: lower <= upper for every number, or throw Input_error; the fast
// path (enclosures only) must agree with the exact kernel.
#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/solve.hpp>

#include <cstdint>
#include <string_view>

namespace {
bool moderate(const ponyx::Rational& q) {
  return mpz_sizeinbase(q.get_num().get_mpz_t(), 2) < 200 &&
         mpz_sizeinbase(q.get_den().get_mpz_t(), 2) < 200;
}
bool moderate(const ponyx::Point_2& p) { return moderate(p.x) && moderate(p.y); }
void check(const ponyx::Certified_number& c) {
  if (c.lower > c.upper) __builtin_trap();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ponyx::Instance in;
  try {
    in = ponyx::parse_instance(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const ponyx::Input_error&) {
    return 0;
  }
  if (in.robots.size() > 2 || !moderate(in.source) || !moderate(in.destination)) return 0;
  for (const ponyx::Robot& r : in.robots)
    if (!moderate(r.position) || !moderate(r.speed)) return 0;
  ponyx::Solve_options options;
  options.bits = 32;
  options.algebraic = ponyx::Algebraic_output::parameter;
  try {
    ponyx::Result r = ponyx::solve(in, ponyx::Method::automatic, options);
    check(r.delivery_time);
    if (r.delivery_time.lower < 0) __builtin_trap();
    for (const ponyx::Handover& h : r.handovers) {
      check(h.time);
      check(h.x);
      check(h.y);
      if (h.time.lower > r.delivery_time.upper) __builtin_trap();  // handover before delivery
    }
    // Differential: enclosures only (the filtered fast path) against the
    // exact kernel above; both are proofs, so they must intersect.
    options.algebraic = ponyx::Algebraic_output::none;
    ponyx::Result fast = ponyx::solve(in, ponyx::Method::automatic, options);
    check(fast.delivery_time);
    if (fast.case_label != r.case_label) __builtin_trap();
    if (fast.delivery_time.lower > r.delivery_time.upper ||
        r.delivery_time.lower > fast.delivery_time.upper)
      __builtin_trap();
  } catch (const ponyx::Input_error&) {
  }
  return 0;
}
