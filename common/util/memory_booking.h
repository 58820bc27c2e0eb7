// SPDX-License-Identifier: Apache-2.0
#pragma once
// Bytes booked in a ledger for as long as the booking lives: released when it goes, so that
// an object whose construction throws halfway leaves the ledger as it found it.
#include <cstdint>
#include <utility>

#include "common/util/memory_ledger.h"

namespace rvr {

class MemoryBooking {
 public:
  MemoryBooking() = default;  // books nothing
  MemoryBooking(MemoryLedger& ledger, MemoryCategory category, int64_t bytes)
      : ledger_(&ledger), category_(category), bytes_(bytes) {
    ledger.add(category, bytes);
  }
  ~MemoryBooking() {
    if (ledger_) ledger_->release(category_, bytes_);
  }
  MemoryBooking(MemoryBooking&& other) noexcept
      : ledger_(std::exchange(other.ledger_, nullptr)),
        category_(other.category_),
        bytes_(std::exchange(other.bytes_, 0)) {}
  MemoryBooking& operator=(MemoryBooking&& other) noexcept {
    std::swap(ledger_, other.ledger_);
    std::swap(category_, other.category_);
    std::swap(bytes_, other.bytes_);
    return *this;
  }
  MemoryBooking(const MemoryBooking&) = delete;
  MemoryBooking& operator=(const MemoryBooking&) = delete;

  int64_t bytes() const { return bytes_; }

 private:
  MemoryLedger* ledger_ = nullptr;
  MemoryCategory category_ = MemoryCategory::Scratch;
  int64_t bytes_ = 0;
};

}  // namespace rvr
