// SPDX-License-Identifier: Apache-2.0
#pragma once
// A number that counts the arithmetic done on it, for the line view's operation counts: the
// algorithms of raster/lines.h run on Counted<double> or Counted<int> exactly as they run on
// double or int, and every operation on their values adds to this thread's counts, so a
// count is of the code that runs, not of a formula beside it.
#include <cstdint>

#include "raster/lines.h"

namespace rvr::viz {

struct OperationCounts {
  uint64_t multiplies = 0;   // * and /
  uint64_t additions = 0;    // + and -
  uint64_t comparisons = 0;  // <, >, <=, >=, ==, !=
  uint64_t roundings = 0;    // to the nearest pixel
  uint64_t total() const { return multiplies + additions + comparisons + roundings; }
  OperationCounts& operator+=(const OperationCounts& o) {
    multiplies += o.multiplies;
    additions += o.additions;
    comparisons += o.comparisons;
    roundings += o.roundings;
    return *this;
  }
  bool operator==(const OperationCounts&) const = default;
};

// This thread's counts of every Counted operation since it was last reset.
inline OperationCounts& operation_counts() {
  thread_local OperationCounts counts;
  return counts;
}

template <class T>
class Counted {
 public:
  Counted() = default;
  explicit Counted(T value) : value_(value) {}
  explicit operator T() const { return value_; }

  friend Counted operator+(Counted a, Counted b) { return add(a.value_ + b.value_); }
  friend Counted operator-(Counted a, Counted b) { return add(a.value_ - b.value_); }
  friend Counted operator*(Counted a, Counted b) { return multiply(a.value_ * b.value_); }
  friend Counted operator/(Counted a, Counted b) { return multiply(a.value_ / b.value_); }
  Counted& operator+=(Counted b) { return *this = *this + b; }
  Counted& operator-=(Counted b) { return *this = *this - b; }
  friend bool operator<(Counted a, Counted b) { return compare(a.value_ < b.value_); }
  friend bool operator>(Counted a, Counted b) { return compare(a.value_ > b.value_); }
  friend bool operator<=(Counted a, Counted b) { return compare(a.value_ <= b.value_); }
  friend bool operator>=(Counted a, Counted b) { return compare(a.value_ >= b.value_); }
  friend bool operator==(Counted a, Counted b) { return compare(a.value_ == b.value_); }
  friend bool operator!=(Counted a, Counted b) { return compare(a.value_ != b.value_); }
  // found by argument-dependent lookup where raster/lines.h rounds a Real
  friend int round_to_pixel(Counted a) {
    ++operation_counts().roundings;
    return raster::round_to_pixel(double(a.value_));
  }

 private:
  static Counted add(T v) {
    ++operation_counts().additions;
    return Counted(v);
  }
  static Counted multiply(T v) {
    ++operation_counts().multiplies;
    return Counted(v);
  }
  static bool compare(bool b) {
    ++operation_counts().comparisons;
    return b;
  }
  T value_{};
};

}  // namespace rvr::viz
