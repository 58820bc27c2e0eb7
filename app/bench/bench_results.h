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

// Who ran the sweep with what: Google Benchmark's context fields (caches and
// cpu_scaling_enabled where the machine exposes them), rvr_machine (machine_info.h) and
// rvr_build (build_info.h), whose "id" (a hash of the executable's bytes) tells results of one
// build from another's.
nlohmann::json bench_context(const std::string& executable);
// Adds to context.rvr_build.libraries what the runs reported: Mesa's version, from a
// gl:llvmpipe entry's gl_version.
void add_run_versions(nlohmann::json& context, const nlohmann::json& entries);

// Whether a renderer's build phase is made once per scene (a ray caster's acceleration
// structure) rather than redone every frame.
bool build_is_per_scene(const BenchConfig& config);

// One repetition's entry (run_type "iteration", repetition_index 0: measure.h sets it) from a
// child's `rvr render --stats` JSON and what the OS measured: real_time the mean of its timed
// frames, frame_ms every one of them, cpu_time its CPU time per timed frame.
nlohmann::json bench_entry(const BenchConfig& config, const nlohmann::json& stats,
                           const ChildResult& child);
// An entry for a configuration that failed: Google Benchmark's error_occurred and
// error_message, so the report names it instead of losing it.
nlohmann::json failed_entry(const BenchConfig& config, const std::string& message);

nlohmann::json results_document(const nlohmann::json& context, const nlohmann::json& entries);

// Every entry of the given result files in one document, each with "rvr_machine" (its
// machine's machine_line), and the context of the first file with "merged_from",
// "rvr_machines" (every machine, in order) and "allow_mixed". Throws InputError naming both
// files for an entry (by name and repetition index) found twice, for a file from another build
// than the first file's (context.rvr_build.id), and, unless allow_mixed, for a file from
// another machine than the first file's or one that measured a group with other repeat
// settings (processes, frames, warm-up, --until-stable) than another file; naming the file for
// one that is not a results file.
nlohmann::json merge_result_files(const std::vector<std::string>& paths, bool allow_mixed = false);

// Writes text to path whole or not at all (common/util/output_file.h), making its folder.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace rvr
