#pragma once
// Internal: FreeType text drawn straight into an RGB image (HUD, plot labels).

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "render/image.hpp"
#include "render/snapshot.hpp"

namespace render::detail {

// Horizontal anchor of a text run.
enum class Anchor { kLeft, kCentre, kRight };

// Rasterises UTF-8 text with one TrueType face at any pixel size; glyph bitmaps are cached per size.
class TextRenderer {
 public:
  // Throws std::runtime_error naming the font path when FreeType cannot load it.
  explicit TextRenderer(const std::string& font_path);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  // Width of `text` in pixels at `size_px`.
  int measure(std::string_view text, int size_px);
  // Ascender and line height at `size_px`, pixels.
  int ascent(int size_px);
  int line_height(int size_px);
  // Draws `text` with its baseline at y_baseline; x is the left, centre or right end per anchor.
  // Coverage is blended over the image (alpha from colour.a times glyph coverage).
  void draw(Image& image, int x, int y_baseline, std::string_view text, int size_px, const Rgba& colour,
            Anchor anchor = Anchor::kLeft);

 private:
  struct Glyph {
    int width = 0, height = 0, left = 0, top = 0, advance = 0;
    std::vector<std::uint8_t> coverage;
  };
  const Glyph& glyph(std::uint32_t codepoint, int size_px);
  void set_size(int size_px);

  void* library_ = nullptr;  // FT_Library
  void* face_ = nullptr;     // FT_Face
  int current_size_ = -1;
  std::map<std::pair<int, std::uint32_t>, Glyph> cache_;
};

// UTF-8 to code points (invalid bytes become U+FFFD).
std::vector<std::uint32_t> decode_utf8(std::string_view text);

// Blends `colour` at coverage `alpha` (0..1) into pixel (x, y) if inside the image.
void blend_pixel(Image& image, int x, int y, const Rgba& colour, float alpha);
// Fills a rectangle, blended with colour.a.
void fill_rect(Image& image, int x, int y, int width, int height, const Rgba& colour);

}  // namespace render::detail
