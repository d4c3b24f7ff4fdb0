#include "common/parse.hpp"

#include <stdexcept>
#include <string>

namespace common {

std::pair<int, int> parse_size(std::string_view text, const SizeLimits& limits) {
  const auto x = text.find('x');
  int w = 0, h = 0;
  bool ok = x != std::string_view::npos && x > 0 && x + 1 < text.size();
  // Digits only (no sign, no space), accumulated with a bound so that no int overflows.
  for (std::size_t i = 0; ok && i < text.size(); ++i) {
    if (i == x) continue;
    int& side = i < x ? w : h;
    ok = text[i] >= '0' && text[i] <= '9' && side < 100000;
    if (ok) side = side * 10 + (text[i] - '0');
  }
  if (!ok || w < limits.min_width_px || h < limits.min_height_px || w > limits.max_width_px ||
      h > limits.max_height_px) {
    throw std::invalid_argument(
        "size '" + std::string(text) + "': expected WIDTHxHEIGHT in pixels, e.g. 1280x720 (" +
        std::to_string(limits.min_width_px) + "x" + std::to_string(limits.min_height_px) + ".." +
        std::to_string(limits.max_width_px) + "x" + std::to_string(limits.max_height_px) + ")");
  }
  return {w, h};
}

}  // namespace common
