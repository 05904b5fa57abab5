#pragma once
// A small 5x7 pixel font for labels drawn by the renderer itself (distance values, names),
// identical in the Qt view and off-screen, with no font library. Covers printable ASCII;
// other bytes draw as '?'.

#include <cstdint>
#include <string>
#include <vector>

namespace attache::ui {

struct BitmapFont {
  static constexpr int kGlyphWidth = 5;
  static constexpr int kGlyphHeight = 7;
  static constexpr int kAdvance = 6;  ///< glyph width plus one column of spacing
  static constexpr int kFirstChar = 32;
  static constexpr int kLastChar = 126;
  static constexpr int kAtlasColumns = 16;
  /// Atlas cell: glyph plus one empty column and row, so neighbours never bleed.
  static constexpr int kCellWidth = kGlyphWidth + 1;
  static constexpr int kCellHeight = kGlyphHeight + 1;

  /// True if pixel (x, y) of character c is inked; y = 0 is the top row.
  static bool ink(char c, int x, int y);
  /// Atlas image, one byte per texel (0 or 255), row 0 at the top; width()*height() bytes.
  static std::vector<std::uint8_t> atlas();
  static int atlas_width() { return kAtlasColumns * kCellWidth; }
  static int atlas_height();
  /// Top-left texel of character c's cell in the atlas.
  static void atlas_origin(char c, int& x, int& y);
  /// Width in font pixels of a one-line string (no trailing spacing).
  static int text_width(const std::string& text);
};

}  // namespace attache::ui
