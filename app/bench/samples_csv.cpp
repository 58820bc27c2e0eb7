// SPDX-License-Identifier: Apache-2.0
#include "app/bench/samples_csv.h"

#include <sstream>

namespace rvr {

namespace {

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string samples_csv(const nlohmann::json& entries) {
  std::ostringstream csv;
  csv.precision(17);  // every bit of the double: the rows read back to the same values
  csv << "name,group,renderer,n,pixels,spp,process,frame,order_index,ms\n";
  for (const nlohmann::json& e : entries) {
    if (e.value("run_type", "") != "iteration" || e.value("error_occurred", false) ||
        !e.contains("frame_ms") || !e["frame_ms"].is_array())
      continue;
    const nlohmann::json& c = e.at("rvr_config");
    const std::string prefix =
        field(e.at("name")) + "," + field(c.at("group")) + "," + field(e.value("label", "")) + "," +
        std::to_string(c.at("n").get<uint64_t>()) + "," +
        std::to_string(e.value("pixels", uint64_t(0))) + "," + std::to_string(e.value("spp", 1)) +
        "," + std::to_string(e.value("repetition_index", 0)) + ",";
    int frame = 0;
    for (const nlohmann::json& ms : e["frame_ms"])
      csv << prefix << frame++ << "," << e.value("order_index", -1) << "," << ms.get<double>()
          << "\n";
  }
  return csv.str();
}

}  // namespace rvr
