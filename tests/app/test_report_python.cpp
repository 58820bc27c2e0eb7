// SPDX-License-Identifier: Apache-2.0
// The performance report's own tests (tests/report/test_*.py: its statistics against known
// values, the rounding to intervals, the prose against contradicting figures, make_report.py
// end to end on synthetic results), run by the Python `rvr report` runs.
#include <gtest/gtest.h>

#include <string>

#include "app/bench/child_process.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

TEST(ReportPython, ItsUnitTestsPass) {
  const testing::TempFolder dir;
  const std::string tests = std::string(RVR_SOURCE_DIR) + "/tests/report";
  const std::string log = dir.path("unittest.log");
  const ChildResult r =
      run_child({"/usr/bin/env", "PYTHONDONTWRITEBYTECODE=1", "MPLBACKEND=Agg", "/usr/bin/python3",
                 "-m", "unittest", "discover", "-s", tests, "-t", tests},
                log, 600.0);
  const std::string text = testing::read_file(log);
  EXPECT_EQ(r.exit_code, 0) << text;
  EXPECT_NE(text.find("\nOK"), std::string::npos) << text;
  EXPECT_EQ(text.find("Ran 0 tests"), std::string::npos) << text;
}

}  // namespace
}  // namespace rvr
