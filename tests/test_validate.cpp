// SPDX-License-Identifier: LGPL-3.0-or-later
// Validation runs (ctest label `validation`): the certified engine agrees with
// itself across methods, the report's numbers are right, and adversarial
// families make double solvers err measurably.
#include "reference.hpp"

#include <ponyx/batch.hpp>
#include <ponyx/io.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/two_robot.hpp>
#include <ponyx/lab/validate.hpp>

#include "fixtures.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace ponyx::test {
namespace {

TEST(Validate, EngineAgreesWithItselfAcrossMethods) {
  for (const std::string& family : validation_families()) {
    SCOPED_TRACE(family);
    for (const Instance& in : make_family(family, 6, 99)) {
      // Enclosures only (the filtered fast path where it succeeds) versus
      // the exact kernel: two proofs, so the enclosures intersect.
      Result a = solve(in, Method::two_robot, Solve_options{});
      Result b = solve(in, Method::automatic, describing(Algebraic_output::parameter));
      EXPECT_EQ(a.case_label, b.case_label);
      EXPECT_LE(a.delivery_time.lower, b.delivery_time.upper);
      EXPECT_LE(b.delivery_time.lower, a.delivery_time.upper);
      EXPECT_TRUE(a.delivery_time.relative_width_at_most(64) || a.delivery_time.exact);
      // and online never beats the optimum
      Result on = solve(in, Method::online, Solve_options{});
      EXPECT_GE(on.delivery_time.upper, a.delivery_time.lower);
    }
  }
}

TEST(Validate, ReportNumbersAreRight) {
  // Example 4.2 (sqrt 2 to 30 digits) and docs/math.md §6, checked by hand against
  // the MPFR reference: the report's error is |T_float - T| / T.
  std::vector<Instance> in = {bundled_instance("example-4-2"), bundled_instance("math-6-oval")};
  Validation_report rep = validate(in, "float-sampling", "hand-checked");
  ASSERT_EQ(rep.records.size(), 2u);
  for (const Validation_record& r : rep.records) {
    const Two_robot_configuration c = make_two_robot_configuration(r.instance);
    Reference ref = reference_two_robot(c.S, c.D, c.L, c.K, c.slow_speed, c.fast_speed);
    double rel = static_cast<double>(abs(Real(r.approx.T) - ref.T) / ref.T);
    EXPECT_NEAR(r.rel_error, rel, 1e-3 * rel + 1e-18);
    EXPECT_EQ(r.exact_case, "tangent");
    EXPECT_FALSE(r.case_mismatch);
  }
  EXPECT_NEAR(rep.records[1].approx.T, 6.720201407408502, 1e-12);
  // The report files are written.
  std::string prefix = std::string(PONYX_TEST_TMP) + "/report";
  write_report(rep, prefix);
  std::ifstream svg(prefix + ".svg"), md(prefix + ".md"), js(prefix + ".json");
  std::string s((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_EQ(s.rfind("<?xml", 0), 0u);
  EXPECT_NE(s.find("</svg>"), std::string::npos);
  EXPECT_TRUE(md.good() && js.good());
}

TEST(Validate, AdversarialFamiliesMakeDoublesErr) {
  // The paper's Algorithm 1 in double, with D near line SK beyond K: its
  // test sin(beta) <= 1/v also fires for obtuse beta, where the ray KD leaves
  // the Apollonius circle; it then returns |KD|/v, below the optimum.
  Validation_report a = validate(make_family("near-line", 40, 1), "float-closed-form", "near-line");
  EXPECT_GT(a.summary.case_mismatches, 0u);
  EXPECT_GT(a.summary.max_rel_error, 1e-3);
  // Near the slow-solo boundary, sampling in double decides the case wrong.
  Validation_report b = validate(make_family("slow-solo-boundary", 40, 1), "float-sampling", "ssb");
  EXPECT_GT(b.summary.case_mismatches, 0u);
  // Large offsets cost digits: relative errors far above 1e-12.
  Validation_report c = validate(make_family("large-offset", 20, 1), "float-sampling", "offset");
  EXPECT_GT(c.summary.above_1e12, 0u);
  // ...while on uniform instances the float solvers are good to ~1e-15.
  Validation_report d = validate(make_family("uniform", 20, 1), "float-sampling", "uniform");
  EXPECT_LT(d.summary.max_rel_error, 1e-12);
  EXPECT_EQ(d.summary.case_mismatches, 0u);
  // float-newton, the lean baseline of bench/, is as good on uniform instances.
  Validation_report e = validate(make_family("uniform", 200, 2), "float-newton", "uniform");
  EXPECT_EQ(e.summary.failures, 0u);
  EXPECT_EQ(e.summary.case_mismatches, 0u);
  EXPECT_LT(e.summary.max_rel_error, 1e-12);
}

TEST(Validate, StoredCertifiedResultsReproduce) {
  // data/validation: fixed instance sets and their certified results (made by
  // `ponyx generate` + `ponyx batch`); a run must reproduce them byte for byte.
  for (const char* family : {"uniform", "tangency", "near-line", "slow-solo-boundary", "large-offset"}) {
    SCOPED_TRACE(family);
    std::string base = std::string(PONYX_DATA_DIR) + "/validation/" + family;
    std::ifstream in(base + ".jsonl"), want(base + ".certified.jsonl");
    ASSERT_TRUE(in.good() && want.good());
    std::ostringstream out;
    run_batch(in, out, Batch_options{});
    std::istringstream got(out.str());
    std::string g, w;
    std::size_t n = 0;
    while (std::getline(want, w)) {
      ASSERT_TRUE(static_cast<bool>(std::getline(got, g)));
      EXPECT_EQ(g, w) << "line " << n + 1;  // byte for byte
      ++n;
    }
    EXPECT_EQ(n, 25u);
  }
}

}  // namespace
}  // namespace ponyx::test
