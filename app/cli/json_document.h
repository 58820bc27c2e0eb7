// SPDX-License-Identifier: Apache-2.0
#pragma once
// The JSON documents rvr writes, each described by a JSON Schema in docs/schemas/, and the
// fields every one of them carries at its top level:
//   "rvr_version"       the version of the rvr that wrote it (app/cli/version.h)
//   "rvr_git_describe"  the git describe of that rvr's build
//   "schema_version"    the version of its schema, below
// A schema's version goes up when a field changes its meaning or goes away (a new field keeps
// it); tests/app/test_json_schemas.cpp validates real outputs against the schemas.
#include <nlohmann/json.hpp>

namespace rvr {

// Each document's schema version, and its schema in docs/schemas/:
inline constexpr int kInfoSchemaVersion = 1;           // info.schema.json: rvr info --json
inline constexpr int kRenderStatsSchemaVersion = 1;    // render-stats.schema.json: --stats
inline constexpr int kCompareReportSchemaVersion = 1;  // compare-report.schema.json
inline constexpr int kBenchResultsSchemaVersion = 1;   // bench-results.schema.json

// Adds rvr_version, rvr_git_describe and schema_version to a document's top level.
void add_document_header(nlohmann::json& document, int schema_version);

}  // namespace rvr
