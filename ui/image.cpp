#include "ui/image.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/output_file.h"

namespace attache::ui {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors by longjmp; the message is kept to throw after unwinding to setjmp.
struct PngErrorState {
  char message[256] = "unknown libpng error";
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof(state->message), "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

}  // namespace

namespace {

// libpng write callbacks: the encoded bytes go to a string, so the file itself is written once,
// complete, by write_file_atomically. Nothing may throw through libpng's C frames.
void append_to_string(png_structp png, png_bytep data, png_size_t length) {
  auto* bytes = static_cast<std::string*>(png_get_io_ptr(png));
  bool out_of_memory = false;
  try {
    bytes->append(reinterpret_cast<const char*>(data), length);
  } catch (const std::bad_alloc&) {
    out_of_memory = true;  // png_error longjmps: not from inside the handler
  }
  if (out_of_memory) png_error(png, "out of memory");
}

void flush_nothing(png_structp) {}

/// The PNG file of `image`, encoded in memory. Throws OutputError naming `path` on failure.
std::string encode_png(const Image& image, const std::string& path) {
  PngErrorState state;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw OutputError(path, "out of memory in libpng");
  }
  std::string bytes;
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw OutputError(path, state.message);
  }
  png_set_write_fn(png, &bytes, append_to_string, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) rows[y] = const_cast<png_bytep>(image.pixel(0, y));
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

}  // namespace

void write_png(const Image& image, const std::string& path) {
  if (image.empty()) throw OutputError(path, "empty image");
  // Like every other output: a temporary file beside the target (a unique name, so concurrent
  // writers of one path cannot clobber each other's half-written file) renamed into place.
  write_file_atomically(path, encode_png(image, path));
}

Image read_png(const std::string& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw FileNotFoundError(path, std::strerror(errno));
  png_byte signature[8] = {};
  if (std::fread(signature, 1, sizeof(signature), file.get()) != sizeof(signature) ||
      png_sig_cmp(signature, 0, sizeof(signature)) != 0) {
    throw ParseError(SourceLocation{path, 0, 0}, "not a PNG file");
  }
  PngErrorState state;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw ParseError(SourceLocation{path, 0, 0}, "out of memory in libpng");
  }
  Image image;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw ParseError(SourceLocation{path, 0, 0}, std::string("corrupt PNG: ") + state.message);
  }
  png_init_io(png, file.get());
  png_set_sig_bytes(png, sizeof(signature));
  png_read_info(png, info);
  // Normalize every colour type and depth to RGBA8.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  image = Image(static_cast<int>(png_get_image_width(png, info)),
                static_cast<int>(png_get_image_height(png, info)));
  if (png_get_rowbytes(png, info) != static_cast<std::size_t>(image.width) * 4) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw ParseError(SourceLocation{path, 0, 0}, "unsupported PNG pixel layout");
  }
  rows.resize(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) rows[y] = image.pixel(0, y);
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

ImageComparison compare_images(const Image& actual, const Image& expected, int channel_tolerance) {
  ImageComparison result;
  result.same_size =
      actual.width == expected.width && actual.height == expected.height && !actual.empty();
  if (!result.same_size) return result;
  result.diff = Image(expected.width, expected.height);
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const std::uint8_t* a = actual.pixel(x, y);
      const std::uint8_t* e = expected.pixel(x, y);
      int worst = 0;
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(a[c]) - int(e[c])));
      result.max_channel_difference = std::max(result.max_channel_difference, worst);
      std::uint8_t* d = result.diff.pixel(x, y);
      if (worst > channel_tolerance) {
        ++result.differing_pixels;
        d[0] = 255;
        d[1] = 0;
        d[2] = 0;
      } else {
        // Faded luminance of the expected image keeps the context recognisable.
        const auto grey =
            static_cast<std::uint8_t>(128 + (e[0] * 77 + e[1] * 150 + e[2] * 29) / 512);
        d[0] = d[1] = d[2] = grey;
      }
      d[3] = 255;
    }
  }
  result.differing_fraction =
      double(result.differing_pixels) / (double(expected.width) * expected.height);
  return result;
}

}  // namespace attache::ui
