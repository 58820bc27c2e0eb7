// SPDX-License-Identifier: Apache-2.0
#pragma once
// The checks of one option's value that every subcommand shares, as CLI11 validators: a value
// they refuse is a misused command line (exit 2, app/cli/exit_codes.h), with one message for
// one rule wherever the option appears.
#include <CLI/CLI.hpp>
#include <cstdint>

namespace rvr {

// A number in [0, most] (NaN is none); most may be infinity.
CLI::Validator number_up_to(double most);
// A finite number above zero (a distance, a scale).
CLI::Validator positive_number();
// A whole number of pixels or samples, no sign (CLI11 would read "-1" into a uint64_t as its
// largest value).
CLI::Validator whole_number();
// A whole number in [least, most].
CLI::Validator whole_number_in(int64_t least, int64_t most);
// A file name whose extension names an image format OpenImageIO writes (.png, .exr, .gif...).
CLI::Validator image_file_name();

}  // namespace rvr
