// SPDX-License-Identifier: Apache-2.0
// app/bench/repetitions.h: Google Benchmark's statistics and aggregates over a
// configuration's repetitions, and what flags an entry noisy.
#include <gtest/gtest.h>

#include <cmath>

#include "app/bench/repetitions.h"

namespace rvr {
namespace {

// A repetition of configuration "g/r" with its frame mean, its CPU time and a counter.
nlohmann::json repetition(int k, double real_ms, double cpu_ms, double rays) {
  return {{"name", "g/r"},
          {"run_name", "g/r"},
          {"run_type", "iteration"},
          {"repetitions", 4},
          {"repetition_index", k},
          {"threads", 1},
          {"iterations", 3},
          {"real_time", real_ms},
          {"cpu_time", cpu_ms},
          {"time_unit", "ms"},
          {"label", "raster:tiled"},
          {"rays", rays},
          {"order_index", 10 + k},
          {"frame_ms", {real_ms, real_ms, real_ms}},
          {"rvr_config", {{"group", "g"}}},
          {"pair", "g/p"}};
}

TEST(Repetitions, StatisticsAreGoogleBenchmarks) {
  const std::vector<double> v = {10, 12, 11, 15};
  EXPECT_DOUBLE_EQ(mean_of(v), 12.0);
  EXPECT_DOUBLE_EQ(median_of(v), 11.5) << "the mean of the two middle values";
  EXPECT_DOUBLE_EQ(median_of({3, 1, 2}), 2.0);
  // sample standard deviation: squares 4 + 0 + 1 + 9 = 14, over n - 1 = 3
  EXPECT_DOUBLE_EQ(stddev_of(v), std::sqrt(14.0 / 3.0));
  EXPECT_DOUBLE_EQ(cv_of(v), std::sqrt(14.0 / 3.0) / 12.0);
  EXPECT_EQ(stddev_of({5}), 0.0);
  EXPECT_EQ(cv_of({5}), 0.0);
  EXPECT_EQ(mean_of({}), 0.0);
}

TEST(Repetitions, AggregatesAreTheStatisticsOfEachFigure) {
  const std::vector<nlohmann::json> reps = {repetition(0, 10, 20, 100), repetition(1, 12, 22, 100),
                                            repetition(2, 11, 21, 100), repetition(3, 15, 25, 104)};
  const nlohmann::json a = aggregate_entries(reps);
  ASSERT_EQ(a.size(), 4u);
  const char* names[] = {"mean", "median", "stddev", "cv"};
  for (size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(names[i]);
    EXPECT_EQ(a[i]["name"], std::string("g/r_") + names[i]);
    EXPECT_EQ(a[i]["run_name"], "g/r");
    EXPECT_EQ(a[i]["run_type"], "aggregate");
    EXPECT_EQ(a[i]["aggregate_name"], names[i]);
    EXPECT_EQ(a[i]["aggregate_unit"], i == 3 ? "percentage" : "time");
    EXPECT_EQ(a[i]["repetitions"], 4);
    EXPECT_EQ(a[i]["iterations"], 4) << "Google Benchmark counts the repetitions";
    EXPECT_EQ(a[i]["time_unit"], "ms");
    EXPECT_EQ(a[i]["label"], "raster:tiled");
    EXPECT_EQ(a[i]["pair"], "g/p");
    EXPECT_EQ(a[i]["rvr_config"]["group"], "g");
    EXPECT_FALSE(a[i].contains("repetition_index"));
    EXPECT_FALSE(a[i].contains("frame_ms")) << "the samples stay in the repetitions";
    EXPECT_FALSE(a[i].contains("order_index"));
  }
  const std::vector<double> real = {10, 12, 11, 15}, cpu = {20, 22, 21, 25},
                            rays = {100, 100, 100, 104};
  EXPECT_DOUBLE_EQ(a[0]["real_time"].get<double>(), mean_of(real));
  EXPECT_DOUBLE_EQ(a[1]["real_time"].get<double>(), 11.5);
  EXPECT_DOUBLE_EQ(a[2]["real_time"].get<double>(), stddev_of(real));
  EXPECT_DOUBLE_EQ(a[3]["real_time"].get<double>(), cv_of(real));
  EXPECT_DOUBLE_EQ(a[1]["cpu_time"].get<double>(), 21.5);
  EXPECT_DOUBLE_EQ(a[0]["rays"].get<double>(), mean_of(rays));
  EXPECT_DOUBLE_EQ(a[3]["rays"].get<double>(), cv_of(rays));
  // their CV of 18% is over 5%: every aggregate says so
  for (const nlohmann::json& e : a) {
    EXPECT_EQ(e["noisy"], true);
    EXPECT_NE(e["noise_reason"].get<std::string>().find("4 processes"), std::string::npos);
  }
}

TEST(Repetitions, AQuietConfigurationIsNotFlaggedUnlessARepetitionIs) {
  std::vector<nlohmann::json> reps = {repetition(0, 10, 20, 1), repetition(1, 10.1, 20, 1)};
  EXPECT_FALSE(aggregate_entries(reps)[1].contains("noisy"));
  reps[1]["noisy"] = true;
  const nlohmann::json a = aggregate_entries(reps);
  EXPECT_EQ(a[1]["noisy"], true);
  EXPECT_EQ(a[1]["noise_reason"], "1 of its 2 processes noisy");
}

TEST(Repetitions, ARepetitionIsNoisyWhenItsFramesVaryOrOthersTookItsCpus) {
  nlohmann::json e = repetition(0, 10, 20, 1);
  e["render_threads"] = 2;
  e["cpu_utilisation"] = 1.9;
  e["noise"] = {{"other_cpus", 0.1}};
  EXPECT_EQ(noise_reason(e), "");
  e["frame_ms"] = {10.0, 10.0, 12.0};  // CV 11%
  EXPECT_NE(noise_reason(e).find("3 frames vary by"), std::string::npos) << noise_reason(e);
  e["frame_ms"] = {10.0, 10.1, 10.0};
  // A serial loop on a quiet machine is not noise; the same with others busy is.
  e["cpu_utilisation"] = 0.9;
  EXPECT_EQ(noise_reason(e), "");
  e["noise"]["other_cpus"] = 1.5;
  EXPECT_NE(noise_reason(e).find("other processes kept 1.5 busy"), std::string::npos)
      << noise_reason(e);
}

}  // namespace
}  // namespace rvr
