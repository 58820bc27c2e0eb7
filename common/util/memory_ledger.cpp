// SPDX-License-Identifier: Apache-2.0
#include "common/util/memory_ledger.h"

#include <nlohmann/json.hpp>

namespace rvr {

std::string_view to_string(MemoryCategory category) {
  switch (category) {
    case MemoryCategory::SceneGeometry: return "scene_geometry";
    case MemoryCategory::AccelerationStructure: return "acceleration_structure";
    case MemoryCategory::Framebuffers: return "framebuffers";
    case MemoryCategory::Bins: return "bins";
    case MemoryCategory::Scratch: return "scratch";
  }
  return "?";
}

namespace {
void raise_to(std::atomic<int64_t>& peak, int64_t value) {
  int64_t seen = peak.load(std::memory_order_relaxed);
  while (value > seen && !peak.compare_exchange_weak(seen, value, std::memory_order_relaxed)) {
  }
}
}  // namespace

MemoryLedger& MemoryLedger::operator=(const MemoryLedger& other) {
  for (int c = 0; c < kMemoryCategoryCount; ++c) {
    current_[c] = other.current_[c].load();
    peak_[c] = other.peak_[c].load();
  }
  total_ = other.total_.load();
  peak_total_ = other.peak_total_.load();
  return *this;
}

void MemoryLedger::add(MemoryCategory category, int64_t bytes) {
  const int c = int(category);
  raise_to(peak_[c], current_[c].fetch_add(bytes, std::memory_order_relaxed) + bytes);
  raise_to(peak_total_, total_.fetch_add(bytes, std::memory_order_relaxed) + bytes);
}

int64_t MemoryLedger::current(MemoryCategory category) const { return current_[int(category)]; }
int64_t MemoryLedger::peak(MemoryCategory category) const { return peak_[int(category)]; }
int64_t MemoryLedger::current_total() const { return total_; }
int64_t MemoryLedger::peak_total() const { return peak_total_; }

void MemoryLedger::merge_peaks_from(const MemoryLedger& other) {
  for (int c = 0; c < kMemoryCategoryCount; ++c) raise_to(peak_[c], other.peak_[c]);
  raise_to(peak_total_, other.peak_total_);
}

nlohmann::json MemoryLedger::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (int c = 0; c < kMemoryCategoryCount; ++c)
    j[std::string(to_string(MemoryCategory(c)))] = {{"current_bytes", current_[c].load()},
                                                    {"peak_bytes", peak_[c].load()}};
  j["total"] = {{"current_bytes", total_.load()}, {"peak_bytes", peak_total_.load()}};
  return j;
}

}  // namespace rvr
