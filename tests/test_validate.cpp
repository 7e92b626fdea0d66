// SPDX-License-Identifier: LGPL-3.0-or-later
// Validation runs (ctest label `validation`): the certified engine agrees with
// itself across methods, the report's numbers are right, and adversarial
// families make double solvers err measurably.
#include "reference.hpp"

#include <ponyx/batch.hpp>
#include <ponyx/error.hpp>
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

// The counts on answers built to be right, wrong, missing and not
// applicable: each lands in its own count, and the worst answers are the
// wrong ones, by their real error.
TEST(Validate, NotApplicableFailuresAndWrongAnswersAreCountedApart) {
  const std::vector<Instance> in = make_family("uniform", 40, 3);
  std::vector<Float_result> answers;
  for (std::size_t i = 0; i < in.size(); ++i) {
    Float_result a;
    const Result r = solve(in[i], Method::two_robot, Solve_options{});
    a.ok = true;
    a.case_label = r.case_label;
    a.T = r.delivery_time.value;                       // right to the last bit or so
    if (i == 5 || i == 9 || i == 30) a.T *= 1 + 1e-6 * static_cast<double>(i);  // wrong: 5e-6, 9e-6, 3e-5
    if (i == 11 || i == 12) a = Float_result{};        // no answer: a failure
    if (i >= 36) a.applicable = false, a.ok = false;   // not covered by the method
    answers.push_back(a);
  }
  const Validation_report rep = validate_answers(in, answers, "mine", "test", 1e-9);
  EXPECT_EQ(rep.summary.instances, 40u);
  EXPECT_EQ(rep.summary.not_applicable, 4u);
  EXPECT_EQ(rep.summary.failures, 2u);
  EXPECT_EQ(rep.summary.wrong, 3u);
  EXPECT_EQ(rep.summary.case_mismatches, 0u);
  EXPECT_NEAR(rep.summary.max_rel_error, 3e-5, 1e-9);
  const std::string prefix = std::string(PONYX_TEST_TMP) + "/counts";
  write_report(rep, prefix);
  std::ifstream md(prefix + ".md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  const auto worst = text.find("## Worst answers");
  ASSERT_NE(worst, std::string::npos);
  // rows in the order of their error: #30, #9, #5
  const auto r30 = text.find("| 30 |", worst), r9 = text.find("| 9 |", worst), r5 = text.find("| 5 |", worst);
  EXPECT_LT(r30, r9);
  EXPECT_LT(r9, r5);
  EXPECT_NE(text.find("## Failures (first 10 of 2)"), std::string::npos);
  EXPECT_THROW(validate_answers(in, std::vector<Float_result>(3), "mine", "test"), Input_error);
  // Algorithm 1 without the slow robot at S is not applicable, not failed.
  const Validation_report alg1 = validate(make_family("uniform", 40, 1), "float-closed-form", "uniform");
  EXPECT_GT(alg1.summary.not_applicable, 0u);
  EXPECT_EQ(alg1.summary.failures, 0u);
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
