#pragma once
// Glyph atlas: FreeType rasterises each (glyph, pixel size) once into an RGBA8
// atlas (R: coverage; G, B: the coverage dilated for the outline, computed once
// here instead of 21 fetches per fragment; shelf-packed, 3 px of empty padding);
// text is laid out on whole pixels so atlas texels map 1:1 to screen pixels.
// A pixel size's first use rasterises the whole printable ASCII block at that
// size, so text that changes every frame (figures on a status line) adds no
// glyph, and the atlas is re-uploaded only when a size or a glyph outside
// ASCII first appears.
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/result.hpp"

namespace ts::gfx {

struct GlyphQuad {
  glm::vec2 p0, p1;    // pixel-centre coordinates of the quad's top-left and bottom-right corners
  glm::vec2 uv0, uv1;  // atlas texel coordinates
};

class FontAtlas {
 public:
  static constexpr int kPad = 2;  // quads extend this far beyond the glyph for the outline
  static Result<std::unique_ptr<FontAtlas>> load(const std::filesystem::path& ttf, int atlasSize = 1024);
  static std::filesystem::path defaultFont();  // DejaVu Sans (fonts-dejavu-core)
  ~FontAtlas();
  FontAtlas(const FontAtlas&) = delete;
  FontAtlas& operator=(const FontAtlas&) = delete;

  // Appends quads for UTF-8 text starting at `baseline` (invalid bytes render as U+FFFD).
  void layout(std::string_view utf8, float sizePx, glm::vec2 baseline, std::vector<GlyphQuad>& out);
  // Advance width of the text in px.
  float measure(std::string_view utf8, float sizePx);

  int size() const { return size_; }
  static constexpr std::size_t kChannels = 4;
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }  // RGBA8, size() x size()
  bool dirty() const { return dirty_; }
  void clearDirty() { dirty_ = false; }

 private:
  struct Glyph {
    int x = 0, y = 0, w = 0, h = 0;  // atlas rect
    int left = 0, top = 0;           // bearing
    float advance = 0;
  };
  FontAtlas() = default;
  const Glyph& glyph(char32_t cp, int px);
  void prepareSize(int px);  // the printable ASCII block at `px`, once
  void dilateOutline(const Glyph& g);

  struct Impl;
  std::unique_ptr<Impl> impl_;
  int size_ = 0;
  std::vector<std::uint8_t> pixels_;
  std::unordered_map<std::uint64_t, Glyph> glyphs_;
  std::vector<int> preparedSizes_;
  int shelfX_ = 0, shelfY_ = 0, shelfH_ = 0;
  bool dirty_ = true;
};

// Decodes the code point at s[i] and advances i; invalid sequences yield U+FFFD.
char32_t decodeNextUtf8(std::string_view s, std::size_t& i);
// Decodes a whole string (tests, tools); the renderer uses decodeNextUtf8.
std::vector<char32_t> decodeUtf8(std::string_view s);

}  // namespace ts::gfx
