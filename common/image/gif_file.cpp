// SPDX-License-Identifier: Apache-2.0
// GIF89a writing (the format: "Graphics Interchange Format, Version 89a", CompuServe 1990;
// its LZW coder follows Charlie Tangora's public-domain gif.h, which OpenImageIO also uses).
#include "common/image/gif_file.h"

#include <algorithm>
#include <array>
#include <string>

#include "common/util/error.h"

namespace rvr {

namespace {

constexpr int kMinCodeSize = 8;  // 256 palette indices
constexpr int kMaxCode = 4095;   // 12-bit codes
constexpr int kClearCode = 1 << kMinCodeSize;

int channel(PackedRgb c, int k) { return int(c >> (16 - 8 * k) & 0xFF); }

// ---- the palette: kept colours, then the others or their median cut ----------------------

struct Weighted {
  PackedRgb color;
  uint64_t count;
};

// A box of colours [begin, end) of the weighted list; split where its widest channel's
// weighted median lies.
struct Box {
  size_t begin, end;
  int widest = 0, extent = 0;
};

Box measure(std::span<const Weighted> colors, size_t begin, size_t end) {
  Box box{begin, end};
  for (int k = 0; k < 3; ++k) {
    int lo = 255, hi = 0;
    for (size_t i = begin; i < end; ++i) {
      lo = std::min(lo, channel(colors[i].color, k));
      hi = std::max(hi, channel(colors[i].color, k));
    }
    if (hi - lo > box.extent) {
      box.extent = hi - lo;
      box.widest = k;
    }
  }
  return box;
}

// Cuts `colors` into at most `boxes` boxes, the widest first.
std::vector<Box> median_cut(std::vector<Weighted>& colors, size_t boxes) {
  std::vector<Box> cut{measure(colors, 0, colors.size())};
  while (cut.size() < boxes) {
    const auto widest = std::max_element(
        cut.begin(), cut.end(), [](const Box& a, const Box& b) { return a.extent < b.extent; });
    if (widest->extent == 0) break;  // every box holds one colour
    const Box box = *widest;
    const auto first = colors.begin() + std::ptrdiff_t(box.begin);
    const auto last = colors.begin() + std::ptrdiff_t(box.end);
    std::sort(first, last, [&](const Weighted& a, const Weighted& b) {
      return channel(a.color, box.widest) < channel(b.color, box.widest);
    });
    uint64_t total = 0;
    for (auto i = first; i != last; ++i) total += i->count;
    // the weighted median, kept off both ends so that each half holds a colour
    uint64_t below = 0;
    size_t split = box.begin + 1;
    for (size_t i = box.begin; i + 1 < box.end; ++i) {
      below += colors[i].count;
      split = i + 1;
      if (2 * below >= total) break;
    }
    *widest = measure(colors, box.begin, split);
    cut.push_back(measure(colors, split, box.end));
  }
  return cut;
}

// The box's colour: its pixels' mean, moved off any kept colour (a channel by one step).
PackedRgb representative(std::span<const Weighted> colors, const Box& box,
                         const std::unordered_map<PackedRgb, uint8_t>& kept) {
  std::array<uint64_t, 3> sum{};
  uint64_t count = 0;
  for (size_t i = box.begin; i < box.end; ++i) {
    for (int k = 0; k < 3; ++k)
      sum[size_t(k)] += uint64_t(channel(colors[i].color, k)) * colors[i].count;
    count += colors[i].count;
  }
  std::array<int, 3> mean{};
  for (int k = 0; k < 3; ++k)
    mean[size_t(k)] = int((sum[size_t(k)] + count / 2) / std::max<uint64_t>(count, 1));
  auto packed = [&] {
    return PackedRgb(mean[0]) << 16 | PackedRgb(mean[1]) << 8 | PackedRgb(mean[2]);
  };
  for (int step = 0; kept.count(packed()) && step < 6; ++step) {
    int& c = mean[size_t(step % 3)];
    c = c < 255 ? c + 1 : c - 1;
  }
  return packed();
}

// ---- the file: bytes, LZW codes packed into sub-blocks ------------------------------------

void put16(std::string& out, int v) {
  out += char(v & 0xFF);
  out += char(v >> 8 & 0xFF);
}

// Codes of varying width, least significant bit first, in sub-blocks of up to 255 bytes.
class CodeWriter {
 public:
  explicit CodeWriter(std::string& out) : out_(out) {}
  void put(int code, int width) {
    bits_ |= uint32_t(code) << count_;
    count_ += width;
    while (count_ >= 8) {
      byte(uint8_t(bits_ & 0xFF));
      bits_ >>= 8;
      count_ -= 8;
    }
  }
  void finish() {
    if (count_ > 0) byte(uint8_t(bits_ & 0xFF));
    if (!block_.empty()) flush();
    out_ += char(0);  // the block terminator
  }

 private:
  void byte(uint8_t b) {
    block_ += char(b);
    if (block_.size() == 255) flush();
  }
  void flush() {
    out_ += char(block_.size());
    out_ += block_;
    block_.clear();
  }
  std::string& out_;
  std::string block_;
  uint32_t bits_ = 0;
  int count_ = 0;
};

// One frame's indices, LZW-coded (codes of 9 to 12 bits, the table cleared when full).
void write_lzw(std::string& out, std::span<const uint8_t> indices) {
  out += char(kMinCodeSize);
  CodeWriter writer(out);
  // next[code * 256 + index]: the code for the string `code` followed by `index`, 0 if none
  std::vector<uint16_t> next(size_t(kMaxCode + 1) * kGifPaletteSize, 0);
  int width = kMinCodeSize + 1, last = kClearCode + 1;  // clear and end-of-information codes
  writer.put(kClearCode, width);
  int current = indices[0];
  for (size_t i = 1; i < indices.size(); ++i) {
    uint16_t& extended = next[size_t(current) * kGifPaletteSize + indices[i]];
    if (extended) {
      current = extended;
      continue;
    }
    writer.put(current, width);
    extended = uint16_t(++last);
    if (last >= 1 << width) ++width;
    if (last == kMaxCode) {
      writer.put(kClearCode, width);
      std::fill(next.begin(), next.end(), 0);
      width = kMinCodeSize + 1;
      last = kClearCode + 1;
    }
    current = indices[i];
  }
  writer.put(current, width);
  writer.put(kClearCode + 1, width);
  writer.finish();
}

}  // namespace

GifPalette make_gif_palette(std::span<const std::vector<PackedRgb>> frames,
                            std::span<const glm::u8vec3> kept) {
  GifPalette palette;
  for (const glm::u8vec3 c : kept) {
    const PackedRgb p = pack_rgb(c);
    if (palette.index_of.count(p)) continue;
    if (palette.colors.size() == kGifPaletteSize)
      throw_input_error("a GIF keeps at most 256 colours exactly, got " +
                        std::to_string(kept.size()));
    palette.index_of[p] = uint8_t(palette.colors.size());
    palette.colors.push_back(p);
  }
  const std::unordered_map<PackedRgb, uint8_t> kept_index = palette.index_of;
  // the other colours, with their pixel counts, in a fixed order (the palette must not
  // depend on the hash map's)
  std::unordered_map<PackedRgb, uint64_t> counts;
  for (const auto& frame : frames)
    for (const PackedRgb c : frame)
      if (!kept_index.count(c)) ++counts[c];
  std::vector<Weighted> others;
  for (const auto& [c, n] : counts) others.push_back({c, n});
  std::sort(others.begin(), others.end(),
            [](const Weighted& a, const Weighted& b) { return a.color < b.color; });
  const size_t room = kGifPaletteSize - palette.colors.size();
  if (others.empty()) return palette;
  if (room == 0)
    throw_input_error("a GIF keeping 256 colours has no room for the picture's others");
  for (const Box& box : median_cut(others, room)) {
    const auto index = uint8_t(palette.colors.size());
    palette.colors.push_back(representative(others, box, kept_index));
    for (size_t i = box.begin; i < box.end; ++i) palette.index_of[others[i].color] = index;
  }
  return palette;
}

void write_gif(OutputFile& file, const std::vector<Image>& frames,
               std::span<const int> delays_centiseconds, std::span<const glm::u8vec3> kept) {
  if (frames.empty()) file.fail("an animation needs at least one frame");
  if (delays_centiseconds.size() != frames.size())
    file.fail("one delay per frame: " + std::to_string(frames.size()) + " frames, " +
              std::to_string(delays_centiseconds.size()) + " delays");
  const int width = frames[0].width, height = frames[0].height;
  if (width < 1 || height < 1 || width > 65535 || height > 65535)
    file.fail("a GIF is 1 to 65535 pixels a side, got " + std::to_string(width) + "x" +
              std::to_string(height));
  // Step 1: every frame as packed 8-bit sRGB, and the palette over all of them.
  std::vector<std::vector<PackedRgb>> packed(frames.size());
  for (size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].width != width || frames[f].height != height)
      file.fail("the frames of an animation have one size");
    if (delays_centiseconds[f] < 1 || delays_centiseconds[f] > 65535)
      file.fail("a frame's delay is 1 to 65535 centiseconds, got " +
                std::to_string(delays_centiseconds[f]));
    packed[f].reserve(frames[f].pixels.size());
    for (const glm::vec3& p : frames[f].pixels)
      packed[f].push_back(
          pack_rgb({linear_to_srgb8(p.x), linear_to_srgb8(p.y), linear_to_srgb8(p.z)}));
  }
  const GifPalette palette = make_gif_palette(packed, kept);

  // Step 2: the header, the logical screen with the global palette, and the loop.
  std::string out = "GIF89a";
  put16(out, width);
  put16(out, height);
  out += char(0xF7);  // a global palette of 2^(7+1) entries, 8 bits per primary
  out += char(0);     // background: entry 0
  out += char(0);     // square pixels
  for (int i = 0; i < kGifPaletteSize; ++i) {
    const PackedRgb c = size_t(i) < palette.colors.size() ? palette.colors[size_t(i)] : 0;
    for (int k = 0; k < 3; ++k) out += char(channel(c, k));
  }
  out += "\x21\xFF\x0BNETSCAPE2.0\x03\x01";  // the application extension that loops
  put16(out, 0);                             // forever
  out += char(0);

  // Step 3: per frame its delay, its descriptor and its coded indices.
  std::vector<uint8_t> indices;
  for (size_t f = 0; f < frames.size(); ++f) {
    out += "\x21\xF9\x04";
    out += char(0x04);  // disposal: leave the frame in place; no transparency
    put16(out, delays_centiseconds[f]);
    out += char(0);
    out += char(0);
    out += char(0x2C);
    put16(out, 0);
    put16(out, 0);
    put16(out, width);
    put16(out, height);
    out += char(0);  // no local palette, not interlaced
    indices.clear();
    for (const PackedRgb c : packed[f]) indices.push_back(palette.index_of.at(c));
    write_lzw(out, indices);
  }
  out += char(0x3B);
  file.write(out);
  file.close();
}

}  // namespace rvr
