// SPDX-License-Identifier: Apache-2.0
#include "common/render/stats.h"

#include <nlohmann/json.hpp>

namespace rvr {

std::string_view to_string(Phase phase) {
  switch (phase) {
    case Phase::Load: return "load";
    case Phase::Build: return "build";
    case Phase::Render: return "render";
    case Phase::Shade: return "shade";
    case Phase::Write: return "write";
  }
  return "?";
}

void Stats::add(std::string_view name, uint64_t n) {
  auto it = counters.find(name);
  if (it == counters.end()) it = counters.emplace(std::string(name), 0).first;
  it->second += n;
}

uint64_t Stats::count(std::string_view name) const {
  auto it = counters.find(name);
  return it == counters.end() ? 0 : it->second;
}

nlohmann::json Stats::to_json() const {
  nlohmann::json phases = nlohmann::json::object();
  for (int p = 0; p < kPhaseCount; ++p) phases[std::string(to_string(Phase(p)))] = seconds[p];
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& [name, value] : counters) counts[name] = value;
  nlohmann::json j = {{"seconds", phases}, {"counters", counts}, {"memory", memory.to_json()}};
  if (!text.empty()) j["text"] = text;
  return j;
}

PhaseTimer::PhaseTimer(Stats& stats, Phase phase)
    : stats_(stats), phase_(phase), start_ns_(monotonic_ns()) {}
PhaseTimer::~PhaseTimer() { stats_.time(phase_) += double(monotonic_ns() - start_ns_) * 1e-9; }

}  // namespace rvr
