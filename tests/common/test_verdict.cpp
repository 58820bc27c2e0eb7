// SPDX-License-Identifier: Apache-2.0
// The verdict of a comparison: each threshold deciding on its own, and every limit exactly
// met (passes) versus just exceeded (fails or warns), as idiff's rule has it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/compare/compare.h"
#include "common/compare/verdict.h"

namespace rvr {
namespace {

// 200 pixels, one sample each, all covered, all agreeing and identical: a pass under any
// thresholds. Each test spoils one figure.
VerdictFigures agreeing() {
  VerdictFigures f;
  f.covered_samples = 200;
  f.pixels_judged = 200;
  return f;
}

// Thresholds that judge nothing but the one a test sets.
Thresholds lenient() {
  Thresholds t;
  t.fail = 1.0;
  t.warn = 1.0;
  t.max_mismatch_percent = 100.0;
  t.max_unexplained = 1000;
  return t;
}

VerdictLevel level(const VerdictFigures& f, const Thresholds& t) { return judge(f, t).level; }

TEST(Verdict, AgreeingFramesPassUnderTheDefaults) {
  const Verdict v = judge(agreeing(), Thresholds{});
  EXPECT_EQ(v.level, VerdictLevel::Pass);
  EXPECT_EQ(v.line().rfind("PASS: 0% of covered samples see another triangle (limit 0%, the "
                           "share within reach of an edge)",
                           0),
            0u)
      << v.line();
}

// By default the mismatches may be as many as the covered samples within the tie distance of
// an edge (measured), the coplanar and crossing depth ties aside; a given limit replaces it.
TEST(Verdict, DefaultMismatchLimitIsTheShareNearAnEdge) {
  Thresholds t = lenient();
  t.max_mismatch_percent.reset();
  VerdictFigures f = agreeing();
  f.near_edge_samples = 3;
  f.id_mismatches = 3;  // 1.5%, as many as may tie on an edge
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);
  f.id_mismatches = 4;
  Verdict v = judge(f, t);
  EXPECT_EQ(v.level, VerdictLevel::Fail);
  EXPECT_EQ(v.reason,
            "2% of covered samples see another triangle (limit 1.5%, the share within reach of "
            "an edge)");
  EXPECT_EQ(v.mismatch_limit_percent, 1.5);
  f.id_mismatches = 150;  // 147 of them depth ties of triangles in one plane or crossing
  f.coplanar_ties = 140;
  f.crossing_ties = 7;
  v = judge(f, t);
  EXPECT_EQ(v.level, VerdictLevel::Pass) << v.line();
  EXPECT_EQ(v.reason.rfind("1.5% of covered samples see another triangle, 140 coplanar and 7 "
                           "crossing ties aside (limit 1.5%, the share within reach of an edge)",
                           0),
            0u)
      << v.reason;
  t.max_mismatch_percent = 1.0;
  EXPECT_EQ(level(f, t), VerdictLevel::Fail);
}

TEST(Verdict, MaxUnexplainedDecides) {
  Thresholds t = lenient();
  t.max_unexplained = 2;
  VerdictFigures f = agreeing();
  f.id_mismatches = f.unexplained = 2;
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);  // exactly at the limit
  f.id_mismatches = f.unexplained = 3;
  f.first_unexplained = "pixel (1, 2) sample 0: triangle 4 vs 5";
  const Verdict v = judge(f, t);
  EXPECT_EQ(v.level, VerdictLevel::Fail);
  EXPECT_NE(v.reason.find("3 samples see another triangle with no edge or depth tie"),
            std::string::npos)
      << v.reason;
  EXPECT_NE(v.reason.find("(limit 2)"), std::string::npos) << v.reason;
  EXPECT_NE(v.reason.find("pixel (1, 2)"), std::string::npos) << v.reason;
}

TEST(Verdict, MaxMismatchPercentDecides) {
  Thresholds t = lenient();
  t.max_mismatch_percent = 0.5;
  VerdictFigures f = agreeing();
  f.id_mismatches = 1;  // 1 of 200 samples: exactly 0.5%
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);
  f.covered_samples = 199;  // just above
  const Verdict v = judge(f, t);
  EXPECT_EQ(v.level, VerdictLevel::Fail);
  EXPECT_EQ(v.line(), "FAIL: 0.503% of covered samples see another triangle (limit 0.5%)");
}

TEST(Verdict, DepthToleranceDecides) {
  Thresholds t = lenient();
  t.depth_tolerance = 0.01;
  VerdictFigures f = agreeing();
  f.depth_compared = 200;
  f.max_depth_difference = 0.01;  // exactly at the limit
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);
  f.max_depth_difference = 0.0125;
  f.worst_depth = "pixel (3, 4) sample 0: depth 2 vs 2.025";
  const Verdict v = judge(f, t);
  EXPECT_EQ(v.level, VerdictLevel::Fail);
  EXPECT_EQ(v.line(),
            "FAIL: a sample's depth differs by 0.0125 of itself (limit 0.01) at pixel (3, 4) "
            "sample 0: depth 2 vs 2.025");
  EXPECT_EQ(judge(f, Thresholds{}).level, VerdictLevel::Fail) << "the default is 1%";
  f.max_depth_difference = 0.009;
  EXPECT_EQ(judge(f, Thresholds{}).level, VerdictLevel::Pass);
}

TEST(Verdict, ZeroMismatchPercentFailsOnAnyMismatch) {
  Thresholds t = lenient();
  t.max_mismatch_percent = 0.0;
  VerdictFigures f = agreeing();
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);
  f.id_mismatches = 1;
  EXPECT_EQ(level(f, t), VerdictLevel::Fail);
  f.covered_samples = f.id_mismatches = 0;  // nothing covered: nothing to disagree on
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);
}

TEST(Verdict, FailDecidesWhichPixelsFail) {
  Thresholds t = lenient();
  t.fail = 2.0 / 255.0;
  VerdictFigures f = agreeing();
  f.pixels_failing = 0;  // what verdict_figures counts for pixels at exactly 2/255
  f.max_difference = 2.0 / 255.0;
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);
  f.pixels_failing = 1;
  const Verdict v = judge(f, t);
  EXPECT_EQ(v.level, VerdictLevel::Fail);
  EXPECT_NE(v.reason.find("1 of 200 pixels (0.5%) differ by more than 0.00784314"),
            std::string::npos)
      << v.reason;
}

TEST(Verdict, FailPercentDecides) {
  Thresholds t = lenient();
  t.fail = 0.0;
  t.fail_percent = 1.0;
  VerdictFigures f = agreeing();
  f.pixels_failing = 2;  // exactly 1%
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);
  f.pixels_failing = 3;
  EXPECT_EQ(level(f, t), VerdictLevel::Fail);
}

TEST(Verdict, AllowFailuresDecides) {
  // Both conditions must hold: more than allowfailures pixels and more than failpercent.
  Thresholds t = lenient();
  t.fail = 0.0;
  t.allow_failures = 4;
  VerdictFigures f = agreeing();
  f.pixels_failing = 4;
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);
  f.pixels_failing = 5;
  EXPECT_EQ(level(f, t), VerdictLevel::Fail);
  t.fail_percent = 5.0;  // 5 of 200 is 2.5%: within the percent, so allowed after all
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);
}

TEST(Verdict, HardFailDecidesWhateverTheCounts) {
  Thresholds t = lenient();
  t.hard_fail = 10.0 / 255.0;
  t.fail_percent = 100.0;
  VerdictFigures f = agreeing();
  f.pixels_failing = 1;
  f.max_difference = 10.0 / 255.0;
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);
  f.max_difference = 11.0 / 255.0;
  const Verdict v = judge(f, t);
  EXPECT_EQ(v.level, VerdictLevel::Fail);
  EXPECT_NE(v.reason.find("a pixel differs by 0.0431373 (11/255) (hardfail 0.0392157)"),
            std::string::npos)
      << v.reason;
}

TEST(Verdict, WarnDecidesWhichPixelsWarn) {
  Thresholds t = lenient();
  t.warn = 1.0 / 255.0;
  VerdictFigures f = agreeing();
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);
  f.pixels_warning = 1;
  const Verdict v = judge(f, t);
  EXPECT_EQ(v.level, VerdictLevel::Warn);
  EXPECT_EQ(v.line().rfind("WARN: 1 of 200 pixels (0.5%) differ by more than 0.00392157", 0), 0u)
      << v.line();
}

TEST(Verdict, WarnPercentDecides) {
  Thresholds t = lenient();
  t.warn = 0.0;
  t.warn_percent = 1.0;
  VerdictFigures f = agreeing();
  f.pixels_warning = 2;  // exactly 1%
  EXPECT_EQ(level(f, t), VerdictLevel::Pass);
  f.pixels_warning = 3;
  EXPECT_EQ(level(f, t), VerdictLevel::Warn);
}

TEST(Verdict, FailOutranksWarnAndVisibilityOutranksColour) {
  Thresholds t;
  VerdictFigures f = agreeing();
  f.pixels_warning = f.pixels_failing = 10;
  f.max_difference = 0.5;
  Verdict v = judge(f, t);
  EXPECT_EQ(v.level, VerdictLevel::Fail);
  EXPECT_NE(v.reason.find("differ by more than 0.008"), std::string::npos) << v.reason;
  f.id_mismatches = 100;
  v = judge(f, t);
  EXPECT_EQ(v.level, VerdictLevel::Fail);
  EXPECT_EQ(v.reason,
            "50% of covered samples see another triangle (limit 0%, the share within reach of an "
            "edge)");
}

TEST(Verdict, WorstOfSeveralIsTheFirstWorst) {
  std::vector<Verdict> v(3);
  EXPECT_EQ(worst_verdict(v), 0u);
  v[1].level = VerdictLevel::Warn;
  v[2].level = VerdictLevel::Warn;
  EXPECT_EQ(worst_verdict(v), 1u);
  v[2].level = VerdictLevel::Fail;
  EXPECT_EQ(worst_verdict(v), 2u);
}

TEST(Verdict, JsonHoldsLevelReasonThresholdsAndFigures) {
  VerdictFigures f = agreeing();
  f.id_mismatches = 100;
  f.near_edge_samples = 2;
  const nlohmann::json j = judge(f, Thresholds{}).to_json();
  EXPECT_EQ(j["level"], "FAIL");
  EXPECT_EQ(j["reason"],
            "50% of covered samples see another triangle (limit 1%, the share within reach of an "
            "edge)");
  EXPECT_EQ(j["thresholds"]["fail"], 0.008);
  // No hard limit: JSON has no infinity, so null and the field that says so.
  EXPECT_TRUE(j["thresholds"]["hardfail"].is_null());
  EXPECT_EQ(j["thresholds"]["hardfail_is"], "inf");
  EXPECT_EQ(j["figures"]["max_depth_difference"], 0.0);
  EXPECT_FALSE(j["figures"].contains("max_depth_difference_is"));
  EXPECT_TRUE(j["thresholds"]["max_mismatch_percent"].is_null());
  EXPECT_EQ(j["thresholds"]["max_mismatch_percent_is"], "share within reach of an edge");
  EXPECT_EQ(j["mismatch_limit_percent"], 1.0);
  EXPECT_EQ(j["figures"]["near_edge_samples"], 2);
  EXPECT_EQ(j["figures"]["id_mismatches"], 100);
  EXPECT_EQ(j["figures"]["mismatch_percent"], 50.0);
}

// The figures from a comparison: colour is judged on the pixels where visibility agrees.
TEST(VerdictFigures, JudgeColourOnlyWhereVisibilityAgrees) {
  FrameComparison c;
  c.covered = 4;
  c.id_mismatches = 1;
  c.pixel_agreement = {PixelAgreement::Agree, PixelAgreement::Agree, PixelAgreement::Agree,
                       PixelAgreement::EdgeTie};
  c.pixel_difference = {0, 1, 3, 255};  // the edge tie's 255 is not judged
  Thresholds t;
  t.fail = 2.0 / 255.0;
  t.warn = 0.0;
  const VerdictFigures f = verdict_figures(c, t);
  EXPECT_EQ(f.pixels_judged, 3u);
  EXPECT_EQ(f.pixels_failing, 1u);  // 3 steps; 2 would not fail
  EXPECT_EQ(f.pixels_warning, 2u);  // a failing pixel warns too
  EXPECT_DOUBLE_EQ(f.max_difference, 3.0 / 255.0);
  EXPECT_EQ(f.id_mismatches, 1u);
  EXPECT_EQ(f.covered_samples, 4u);
}

}  // namespace
}  // namespace rvr
