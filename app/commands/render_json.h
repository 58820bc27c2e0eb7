// SPDX-License-Identifier: Apache-2.0
#pragma once
// A render's settings and phase times as JSON, written alike by `rvr render --stats` and
// `rvr compare`'s report.json.
#include <array>
#include <nlohmann/json.hpp>

#include "common/render/renderer.h"
#include "common/render/stats.h"

namespace rvr {

nlohmann::json settings_json(const RenderSettings& settings);
nlohmann::json phases_json(const std::array<double, kPhaseCount>& seconds);  // {"build": s, ...}

}  // namespace rvr
