// PNG input/output through libpng with fixed settings, and the golden-image comparison.
#include "render/image.hpp"

#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>

#include "common/file.hpp"

namespace render {

namespace {

// Closes a FILE* on scope exit.
struct FileCloser {
  std::FILE* file = nullptr;
  ~FileCloser() {
    if (file != nullptr) std::fclose(file);
  }
};

[[noreturn]] void png_fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error("PNG " + path.string() + ": " + what);
}

void png_error_handler(png_structp png, png_const_charp message) {
  // Carry libpng's message out through longjmp's replacement: a C++ exception thrown from the handler is
  // unsafe across C frames, so store it and longjmp.
  auto* text = static_cast<std::string*>(png_get_error_ptr(png));
  if (text != nullptr) *text = message;
  png_longjmp(png, 1);
}

void png_warning_handler(png_structp, png_const_charp) {}

// libpng's output callback: appends to the std::string given to png_set_write_fn.
void append_bytes(png_structp png, png_bytep data, png_size_t size) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}
void flush_nothing(png_structp) {}  // (a null flush callback would be libpng's fflush of the io pointer)

}  // namespace

void write_png(const Image& image, const std::filesystem::path& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    png_fail(path, "image has no pixels or a wrong buffer size");
  }
  // Encoded in memory, then written whole (common/file.hpp).
  std::string error, bytes;
  {
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, png_error_handler, png_warning_handler);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (png == nullptr || info == nullptr) {
      png_destroy_write_struct(&png, &info);
      png_fail(path, "libpng could not start");
    }
    std::vector<png_const_bytep> rows(static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y) rows[static_cast<std::size_t>(y)] = image.pixel(0, y);
    if (setjmp(png_jmpbuf(png)) == 0) {
      png_set_write_fn(png, &bytes, append_bytes, flush_nothing);
      // Fixed compression settings; no tIME, gAMA or text chunks, so the bytes depend on the pixels only.
      // zlib level 1 with no row filter: libpng's adaptive filter choice is most of the time at 1280x720
      // (a demo frame: about 24 ms at level 3 with adaptive filters, 5 ms here, 69 KB instead of 66 KB).
      png_set_compression_level(png, 1);
      png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
      png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height),
                   8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                   PNG_FILTER_TYPE_DEFAULT);
      png_write_info(png, info);
      png_write_image(png, const_cast<png_bytepp>(rows.data()));
      png_write_end(png, nullptr);
    } else if (error.empty()) {
      error = "libpng failed";
    }
    png_destroy_write_struct(&png, &info);
  }
  if (!error.empty()) png_fail(path, error);
  try {
    common::write_file_atomically(path, bytes);
  } catch (const common::FileError& e) {
    png_fail(path, e.reason());
  }
}

Image read_png(const std::filesystem::path& path) {
  FileCloser in{std::fopen(path.c_str(), "rb")};
  if (in.file == nullptr) png_fail(path, "cannot open for reading");
  std::string error;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, png_error_handler, png_warning_handler);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_read_struct(&png, &info, nullptr);
    png_fail(path, "libpng could not start");
  }
  Image image;
  std::vector<png_bytep> rows;  // outside the setjmp block: longjmp must not skip a destructor
  if (setjmp(png_jmpbuf(png)) == 0) {
    png_init_io(png, in.file);
    png_read_info(png, info);
    // Normalise to 8-bit RGB: expand palettes and grey, strip 16-bit and alpha.
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_strip_alpha(png);
    png_set_gray_to_rgb(png);
    png_read_update_info(png, info);
    const int width = static_cast<int>(png_get_image_width(png, info));
    const int height = static_cast<int>(png_get_image_height(png, info));
    if (png_get_rowbytes(png, info) != static_cast<std::size_t>(width) * 3) {
      error = "unsupported pixel format";
    } else {
      image = Image(width, height);
      rows.resize(static_cast<std::size_t>(height));
      for (int y = 0; y < height; ++y) rows[static_cast<std::size_t>(y)] = image.pixel(0, y);
      png_read_image(png, rows.data());
    }
  } else if (error.empty()) {
    error = "libpng failed";
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!error.empty()) png_fail(path, error);
  return image;
}

double fraction_within(const Image& a, const Image& b, int tolerance) {
  if (a.width != b.width || a.height != b.height || a.rgb.empty()) return 0.0;
  std::size_t within = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    if (std::abs(static_cast<int>(a.rgb[i]) - static_cast<int>(b.rgb[i])) <= tolerance) ++within;
  }
  return static_cast<double>(within) / static_cast<double>(a.rgb.size());
}

}  // namespace render
