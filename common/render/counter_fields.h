// SPDX-License-Identifier: Apache-2.0
#pragma once
// A renderer's counters as a struct of uint64_t fields (a worker's or a chunk's), each named
// once beside the Stats counter it adds to, in the struct's fields() table: merging two and
// publishing one walk that table, so that a counter is declared, merged and published by
// one listing.
//
//   struct alignas(64) Counters {
//     uint64_t rays = 0, tests = 0;
//     static constexpr auto fields() {
//       return std::array{CounterField<Counters>{&Counters::rays, counter::kRays},
//                         CounterField<Counters>{&Counters::tests, counter::kRayTriangleTests}};
//     }
//   };
#include <cstdint>
#include <string_view>

#include "common/render/stats.h"

namespace rvr {

template <class Counters>
struct CounterField {
  uint64_t Counters::*member;
  std::string_view name;  // the Stats counter (common/render/stats.h)
};

// Adds each of `from`'s counts to `into`'s.
template <class Counters>
void merge_counters(Counters& into, const Counters& from) {
  for (const CounterField<Counters>& f : Counters::fields()) into.*f.member += from.*f.member;
}

// Adds each count to its Stats counter.
template <class Counters>
void publish_counters(Stats& stats, const Counters& counters) {
  for (const CounterField<Counters>& f : Counters::fields()) stats.add(f.name, counters.*f.member);
}

}  // namespace rvr
