// SPDX-License-Identifier: Apache-2.0
#pragma once
// Every timed frame of a results document's repetitions as CSV, one row per frame, for a
// reader's own statistics (R, pandas, a spreadsheet):
//   name,group,renderer,n,pixels,spp,process,frame,order_index,ms
// `process` is the repetition_index, `frame` the frame's place in its process (after the
// warm-up), `order_index` the process's place in the run's order. Entries without frame_ms
// (failed ones, the aggregates, the peers measured outside rvr) give no row.
#include <nlohmann/json.hpp>
#include <string>

namespace rvr {

std::string samples_csv(const nlohmann::json& entries);

}  // namespace rvr
