// SPDX-License-Identifier: Apache-2.0
#pragma once
// Text for the views' titles, labels and legends, drawn from a TrueType font through FreeType:
// DejaVu Sans (Debian's fonts-dejavu-core) at the path fixed when CMake configured the build
// (RVR_FONT). Each glyph is rendered antialiased and its coverage blended over the canvas;
// descenders ("g", "p", "y") reach below the baseline. A block of text occupies a box from its
// top (y) down one line height per line, as wide as its widest line: draw_text records that box
// on the canvas (Canvas::texts), so that a test can check that no two labels overlap. Text is
// UTF-8; a character the font lacks draws as its missing-glyph box.
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "app/viz/canvas.h"

namespace rvr::viz {

// Sizes in pixels to the em, for a picture about 1280 pixels wide projected on a slide.
inline constexpr int kSmallText = 16, kBodyText = 20, kTitleText = 28;

// One TrueType face at any pixel size, its glyphs rendered once and kept. Thread-safe.
class Font {
 public:
  // Throws InputError naming `path` when it is missing or not a font.
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  struct Glyph {
    int width = 0, height = 0;  // the coverage bitmap
    int left = 0, top = 0;      // its top-left corner from the pen on the baseline (top: up)
    int advance = 0;            // to the next pen position
    std::vector<uint8_t> coverage;
  };
  struct Metrics {
    int ascent = 0, descent = 0;  // above and below the baseline, both >= 0
    int line_height = 0;          // baseline to baseline
  };
  const Glyph& glyph(char32_t code, int size) const;
  Metrics metrics(int size) const;

 private:
  struct Face;
  std::unique_ptr<Face> face_;
  mutable std::mutex mutex_;
  mutable std::map<std::pair<int, char32_t>, Glyph> glyphs_;
  mutable std::map<int, Metrics> metrics_;
};

// The font the views draw with (RVR_FONT), loaded on first use; throws InputError when missing.
const Font& view_font();
const char* view_font_path();

// UTF-8 to code points; a malformed byte reads as U+FFFD.
std::u32string decode_utf8(std::string_view text);

// Draws `text` with its box's top-left corner at (x, y); '\n' starts a new line. Returns the x
// after the last character of the last line.
int draw_text(Canvas& canvas, int x, int y, std::string_view text, Rgb color, int size = kBodyText);
// The box draw_text's text occupies.
int text_width(std::string_view text, int size = kBodyText);
int text_height(std::string_view text, int size = kBodyText);
int line_height(int size = kBodyText);
// The longest prefix of whole words of `text` that fits in `width` pixels, then the rest on
// further lines, joined by '\n' (a word longer than the width stands alone on its line).
std::string wrap_text(std::string_view text, int width, int size = kBodyText);

}  // namespace rvr::viz
