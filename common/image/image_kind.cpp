// SPDX-License-Identifier: Apache-2.0
#include "common/image/image_kind.h"

#include <cctype>
#include <string_view>

namespace rvr {

std::string image_kind(const OIIO::ImageInput& in) {
  const OIIO::ImageSpec& spec = in.spec();
  // One type when every channel shares it, else each channel's after its name.
  bool one_type = true;
  for (int c = 1; c < spec.nchannels; ++c)
    one_type = one_type && spec.channelformat(c) == spec.channelformat(0);
  std::string kind = std::to_string(spec.nchannels) + " " +
                     (one_type ? std::string(spec.channelformat(0).c_str()) + " " : "") +
                     (spec.nchannels == 1 ? "channel" : "channels") + " (";
  for (int c = 0; c < spec.nchannels; ++c) {
    if (c > 0) kind += ", ";
    if (c == 8 && spec.nchannels > 9) {
      kind += "...";
      break;
    }
    kind += spec.channel_name(c);
    if (!one_type) kind += std::string(" ") + spec.channelformat(c).c_str();
  }
  // The format as its files are known: "openexr" is EXR.
  std::string format = in.format_name();
  if (format == "openexr") format = "exr";
  for (char& ch : format) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  // "an" before a letter whose name starts with a vowel sound (an EXR, an HDR, a PNG)
  const bool an =
      !format.empty() && std::string_view("AEFHILMNORSX").find(format[0]) != std::string_view::npos;
  return kind + ") in " + (an ? "an " : "a ") + format;
}

bool has_float_channels(const OIIO::ImageSpec& spec) {
  for (int c = 0; c < spec.nchannels; ++c)
    if (!spec.channelformat(c).is_floating_point()) return false;
  return spec.nchannels > 0;
}

bool has_uint32_channels(const OIIO::ImageSpec& spec) {
  for (int c = 0; c < spec.nchannels; ++c)
    if (spec.channelformat(c) != OIIO::TypeDesc::UINT32) return false;
  return spec.nchannels > 0;
}

bool has_wide_integer_channel(const OIIO::ImageSpec& spec) {
  for (int c = 0; c < spec.nchannels; ++c) {
    const OIIO::TypeDesc t = spec.channelformat(c);
    if (t == OIIO::TypeDesc::UINT32 || t == OIIO::TypeDesc::INT32 || t == OIIO::TypeDesc::UINT64 ||
        t == OIIO::TypeDesc::INT64)
      return true;
  }
  return false;
}

}  // namespace rvr
