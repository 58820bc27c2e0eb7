// SPDX-License-Identifier: Apache-2.0
// `rvr --version`: the project's version (project(VERSION) in CMakeLists.txt, handed to this
// test as RVR_PROJECT_VERSION) and the git describe of the build, and exit 0.
#include <gtest/gtest.h>

#include <regex>

#include "app/cli/version.h"
#include "tests/common/run_rvr.h"

namespace rvr {
namespace {

TEST(Version, NamesTheProjectVersionAndTheBuildAndExitsZero) {
  const testing::CommandResult r = testing::run_rvr(RVR_BINARY, "--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output,
            "rvr " RVR_PROJECT_VERSION " (git " + std::string(rvr_git_describe()) + ")\n");
  // A describe is an abbreviated hash, a tag and its distance, or "unknown"; -dirty for edits.
  EXPECT_TRUE(std::regex_match(std::string(rvr_git_describe()),
                               std::regex("(unknown|([-.A-Za-z0-9_]+-)?g?[0-9a-f]{7,}(-dirty)?)")))
      << rvr_git_describe();
  EXPECT_EQ(rvr_version(), RVR_PROJECT_VERSION);
}

TEST(Version, HelpNamesTheOption) {
  const testing::CommandResult r = testing::run_rvr(RVR_BINARY, "--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("--version"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace rvr
