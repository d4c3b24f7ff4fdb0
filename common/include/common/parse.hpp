#pragma once
// Command-line values parsed once.

#include <string_view>
#include <utility>

namespace common {

// Inclusive pixel bounds of a "WIDTHxHEIGHT" size.
struct SizeLimits {
  int min_width_px = 1, min_height_px = 1;
  int max_width_px = 8192, max_height_px = 8192;
};

// "1280x720" -> {1280, 720}: decimal digits only, each side within limits. Throws std::invalid_argument
// "size 'TEXT': expected WIDTHxHEIGHT in pixels, e.g. 1280x720 (W0xH0..W1xH1)" otherwise.
std::pair<int, int> parse_size(std::string_view text, const SizeLimits& limits);

}  // namespace common
