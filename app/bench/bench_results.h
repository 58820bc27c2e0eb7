// SPDX-License-Identifier: Apache-2.0
#pragma once
// The sweep's result files, in Google Benchmark's JSON schema (so its tools read them too):
//   {"context": {date, host_name, executable, num_cpus, mhz_per_cpu, ..., "rvr_build": {...}},
//    "benchmarks": [{name, run_name, run_type, iterations, real_time, cpu_time, time_unit,
//                    counters..., "rvr_config": {...}}]}
// real_time is one frame's wall time in ms: render + shade, plus build for a rasterizer, whose
// build (transform, clipping, setup, binning) is redone every frame; a ray caster's build is
// its acceleration structure, made once per scene, and is the counter build_ms. Every
// counter's meaning: bench/README.md.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/bench/bench_config.h"
#include "app/bench/child_process.h"

namespace rvr {

// Who ran the sweep with what: Google Benchmark's context fields, and rvr_build, whose "id"
// (a hash of the executable's bytes) tells results of one build from another's.
nlohmann::json bench_context(const std::string& executable);

// Whether a renderer's build phase is made once per scene (a ray caster's acceleration
// structure) rather than redone every frame.
bool build_is_per_scene(const BenchConfig& config);

// One benchmark entry from a child's `rvr render --stats` JSON and what the OS measured.
nlohmann::json bench_entry(const BenchConfig& config, const nlohmann::json& stats,
                           const ChildResult& child);
// An entry for a configuration that failed: Google Benchmark's error_occurred and
// error_message, so the report names it instead of losing it.
nlohmann::json failed_entry(const BenchConfig& config, const std::string& message);

nlohmann::json results_document(const nlohmann::json& context, const nlohmann::json& entries);

// Every entry of the given result files in one document. Throws InputError naming both files
// for an entry (by name and repetition index) found twice, and naming the file for one from another
// build than the first file's (context.rvr_build.id) or one that is not a results file.
nlohmann::json merge_result_files(const std::vector<std::string>& paths);

// Writes text to path whole or not at all (common/util/output_file.h), making its folder.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace rvr
