#pragma once
// RGBA8 images, PNG files (libpng) and the per-pixel comparison behind the screenshot tests.

#include <cstdint>
#include <string>
#include <vector>

namespace attache::ui {

/// Row-major RGBA8, row 0 at the top (as PNG files store them).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  bool empty() const { return width <= 0 || height <= 0; }
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

/// Writes an 8-bit RGBA PNG atomically: encoded in memory, then write_file_atomically
/// (core/output_file.h) puts it in place through a uniquely named temporary file and a rename.
/// Throws OutputError (exit 73) when the file cannot be written; then an existing file keeps its
/// content, and no file (partial or temporary) is left. Thread-safe, also for the same path.
void write_png(const Image& image, const std::string& path);
/// Reads any PNG libpng understands, converted to RGBA8. Throws FileNotFoundError for a
/// missing file and ParseError for one that is not a readable PNG.
Image read_png(const std::string& path);

struct ImageComparison {
  bool same_size = false;
  /// Pixels where some channel differs by more than the tolerance.
  std::size_t differing_pixels = 0;
  int max_channel_difference = 0;
  /// differing_pixels / pixel count (1 when sizes differ).
  double differing_fraction = 1.0;
  /// Visual diff: the expected image greyed out, differing pixels in red (empty on size
  /// mismatch).
  Image diff;
};

/// Compares two images channel by channel (alpha included).
ImageComparison compare_images(const Image& actual, const Image& expected, int channel_tolerance);

}  // namespace attache::ui
