// SPDX-License-Identifier: Apache-2.0
// Numbers in the JSON rvr writes (common/util/json_number.h): finite ones as themselves,
// infinity and NaN as null with a field that names them, and the text parses as strict JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "common/util/json_number.h"

namespace rvr {
namespace {

TEST(PutNumber, FiniteValuesAreThemselvesWithNoReason) {
  nlohmann::json j = nlohmann::json::object();
  put_number(j, "fail", 0.008);
  put_number(j, "zero", -0.0);
  EXPECT_EQ(j["fail"], 0.008);
  EXPECT_EQ(j["zero"], 0.0);
  EXPECT_EQ(j.size(), 2u) << j.dump();
}

TEST(PutNumber, InfinityAndNanAreNullBesideTheirName) {
  const double inf = std::numeric_limits<double>::infinity();
  nlohmann::json j = nlohmann::json::object();
  put_number(j, "hardfail", inf);
  put_number(j, "floor", -inf);
  put_number(j, "ratio", std::nan(""));
  EXPECT_EQ(j.dump(), R"({"floor":null,"floor_is":"-inf","hardfail":null,"hardfail_is":"inf",)"
                      R"("ratio":null,"ratio_is":"nan"})");
  // What is written reads back as the same document.
  EXPECT_EQ(nlohmann::json::parse(j.dump()), j);
}

TEST(PutNumber, AFiniteValueReplacesAnEarlierInfiniteOne) {
  nlohmann::json j = nlohmann::json::object();
  put_number(j, "psnr_db", std::numeric_limits<double>::infinity());
  put_number(j, "psnr_db", 42.0);
  EXPECT_EQ(j["psnr_db"], 42.0);
  EXPECT_FALSE(j.contains("psnr_db_is")) << j.dump();
}

}  // namespace
}  // namespace rvr
