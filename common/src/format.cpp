#include "common/format.hpp"

#include <cstdio>

namespace common {

namespace {

// Wide enough for any "%.*g" up to 17 digits and "%.*f" of magnitudes to 1e300 with a few decimals; a longer
// text is written again into a string of the length snprintf reports.
constexpr std::size_t kBufferBytes = 64;

template <typename Out>
void print(Out& out, const char* format, int digits, double value) {
  char buffer[kBufferBytes];
  const int length = std::snprintf(buffer, sizeof buffer, format, digits, value);
  if (length < 0) return;
  const auto size = static_cast<std::size_t>(length);
  if (size < sizeof buffer) {
    out.append(buffer, size);
    return;
  }
  std::string wide(size + 1, '\0');
  std::snprintf(wide.data(), wide.size(), format, digits, value);
  out.append(wide.data(), size);
}

}  // namespace

std::string format_g(double value, int significant_digits) {
  std::string text;
  print(text, "%.*g", significant_digits, value);
  return text;
}

void append_g(std::string& out, double value, int significant_digits) {
  print(out, "%.*g", significant_digits, value);
}

std::string format_fixed(double value, int decimals) {
  std::string text;
  print(text, "%.*f", decimals, value);
  return text;
}

}  // namespace common
