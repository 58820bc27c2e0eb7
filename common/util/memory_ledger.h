// SPDX-License-Identifier: Apache-2.0
#pragma once
// Bytes by category, current and peak: what every allocation of a render books, so that its
// memory can be reported by kind and checked against the operating system's figure.
#include <array>
#include <atomic>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string_view>

namespace rvr {

enum class MemoryCategory { SceneGeometry, AccelerationStructure, Framebuffers, Bins, Scratch };
inline constexpr int kMemoryCategoryCount = 5;
std::string_view to_string(MemoryCategory category);

// Bytes by category, current and peak. Thread-safe: Embree's memory monitor callback reports
// from its build threads.
class MemoryLedger {
 public:
  MemoryLedger() = default;
  MemoryLedger(const MemoryLedger& other) { *this = other; }
  MemoryLedger& operator=(const MemoryLedger& other);  // a snapshot; not atomic as a whole
  void add(MemoryCategory category, int64_t bytes);    // negative to release
  void release(MemoryCategory category, int64_t bytes) { add(category, -bytes); }
  int64_t current(MemoryCategory category) const;
  int64_t peak(MemoryCategory category) const;
  int64_t current_total() const;
  int64_t peak_total() const;  // the peak of the sum, not the sum of peaks
  nlohmann::json to_json() const;
  void merge_peaks_from(const MemoryLedger& other);

 private:
  std::array<std::atomic<int64_t>, kMemoryCategoryCount> current_{};
  std::array<std::atomic<int64_t>, kMemoryCategoryCount> peak_{};
  std::atomic<int64_t> total_{0};
  std::atomic<int64_t> peak_total_{0};
};

}  // namespace rvr
