#pragma once
// An 8-bit RGB image (top row first) and deterministic PNG input/output.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace render {

// An RGB image, 3 bytes per pixel, row-major with the TOP row first (the GL read-back is flipped once).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes

  Image() = default;
  Image(int width_px, int height_px)
      : width(width_px), height(height_px), rgb(static_cast<std::size_t>(width_px) * height_px * 3, 0) {}

  std::uint8_t* pixel(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
  }
};

// Writes an 8-bit RGB PNG with fixed settings (no timestamp, no gamma chunk, zlib level 3), so equal images
// give equal files. Written to a temporary file beside `path` and renamed: the file is whole or absent.
// Throws std::runtime_error naming the path on failure.
void write_png(const Image& image, const std::filesystem::path& path);

// Reads an 8-bit RGB or RGBA PNG (alpha dropped). Throws std::runtime_error naming the path on failure.
Image read_png(const std::filesystem::path& path);

// The share of channel values (0..1) whose absolute difference is at most `tolerance` (images of equal size;
// differing sizes give 0). The golden-image comparison: pass when >= 0.99 at tolerance 2.
double fraction_within(const Image& a, const Image& b, int tolerance);

}  // namespace render
