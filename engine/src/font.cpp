#include "engine/font.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>

#include "core/log.hpp"

namespace ts::gfx {

struct FontAtlas::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

char32_t decodeNextUtf8(std::string_view s, std::size_t& i) {
  const auto c = static_cast<unsigned char>(s[i]);
  int len = 0;
  char32_t cp = 0;
  if (c < 0x80) {
    cp = c;
    len = 1;
  } else if ((c & 0xE0) == 0xC0) {
    cp = c & 0x1F;
    len = 2;
  } else if ((c & 0xF0) == 0xE0) {
    cp = c & 0x0F;
    len = 3;
  } else if ((c & 0xF8) == 0xF0) {
    cp = c & 0x07;
    len = 4;
  } else {
    ++i;
    return 0xFFFD;
  }
  if (i + static_cast<std::size_t>(len) > s.size()) {  // truncated at the end: consume the rest
    i = s.size();
    return 0xFFFD;
  }
  for (int k = 1; k < len; ++k) {
    const auto cc = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
    if ((cc & 0xC0) != 0x80) {
      ++i;
      return 0xFFFD;
    }
    cp = (cp << 6) | (cc & 0x3F);
  }
  const bool overlong = (len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000);
  if (overlong || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
    ++i;
    return 0xFFFD;
  }
  i += static_cast<std::size_t>(len);
  return cp;
}

std::vector<char32_t> decodeUtf8(std::string_view s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) out.push_back(decodeNextUtf8(s, i));
  return out;
}

std::filesystem::path FontAtlas::defaultFont() { return TOOLSIGHT_FONT_PATH; }

FontAtlas::~FontAtlas() = default;

Result<std::unique_ptr<FontAtlas>> FontAtlas::load(const std::filesystem::path& ttf, int atlasSize) {
  std::unique_ptr<FontAtlas> a(new FontAtlas());
  a->impl_ = std::make_unique<Impl>();
  if (FT_Init_FreeType(&a->impl_->library) != 0) return makeError("FreeType: initialisation failed");
  if (FT_New_Face(a->impl_->library, ttf.c_str(), 0, &a->impl_->face) != 0) {
    return makeError(ttf.string() + ": cannot load font (Debian package fonts-dejavu-core)");
  }
  a->size_ = atlasSize;
  a->pixels_.assign(kChannels * static_cast<std::size_t>(atlasSize) * static_cast<std::size_t>(atlasSize), 0);
  return a;
}

const FontAtlas::Glyph& FontAtlas::glyph(char32_t cp, int px) {
  const std::uint64_t key = (static_cast<std::uint64_t>(px) << 32) | cp;
  if (auto it = glyphs_.find(key); it != glyphs_.end()) return it->second;
  Glyph g;
  FT_Face face = impl_->face;
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px));
  FT_UInt index = FT_Get_Char_Index(face, cp);
  if (index == 0) index = FT_Get_Char_Index(face, 0xFFFD);
  if (FT_Load_Glyph(face, index, FT_LOAD_DEFAULT) == 0 &&
      FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL) == 0) {
    const FT_Bitmap& bm = face->glyph->bitmap;
    g.w = static_cast<int>(bm.width);
    g.h = static_cast<int>(bm.rows);
    g.left = face->glyph->bitmap_left;
    g.top = face->glyph->bitmap_top;
    g.advance = static_cast<float>(face->glyph->advance.x) / 64.0f;
    const int pad = kPad + 1;
    if (shelfX_ + g.w + 2 * pad > size_) {
      shelfX_ = 0;
      shelfY_ += shelfH_;
      shelfH_ = 0;
    }
    if (shelfY_ + g.h + 2 * pad > size_) {
      log::warn("font atlas full; glyph not drawn");
      g.w = g.h = 0;
    } else {
      g.x = shelfX_ + pad;
      g.y = shelfY_ + pad;
      for (int r = 0; r < g.h; ++r) {
        const unsigned char* src = bm.buffer + static_cast<std::ptrdiff_t>(r) * bm.pitch;
        for (int c = 0; c < g.w; ++c)
          pixels_[kChannels * static_cast<std::size_t>((g.y + r) * size_ + g.x + c)] = src[c];
      }
      dilateOutline(g);
      shelfX_ += g.w + 2 * pad;
      shelfH_ = std::max(shelfH_, g.h + 2 * pad);
      dirty_ = true;
    }
  }
  return glyphs_.emplace(key, g).first->second;
}

void FontAtlas::prepareSize(int px) {
  if (std::find(preparedSizes_.begin(), preparedSizes_.end(), px) != preparedSizes_.end()) return;
  preparedSizes_.push_back(px);
  constexpr char32_t kFirstPrintable = 0x20, kLastPrintable = 0x7E;
  for (char32_t cp = kFirstPrintable; cp <= kLastPrintable; ++cp) glyph(cp, px);
}

// The outline channels over the glyph's quad (its rect and kPad around it): the coverage
// dilated within 2 px with weight clamp(2.5 - r, 0, 1), which is 1 out to r = sqrt(2) (G) and
// 0.5 at r = 2 (B holds that ring's maximum; the shader halves it, so no level is rounded).
// The 2·(kPad + 1) px between glyphs keep the 4 px reach inside this glyph's padding.
void FontAtlas::dilateOutline(const Glyph& g) {
  const auto at = [&](int x, int y) { return kChannels * static_cast<std::size_t>(y * size_ + x); };
  const auto cov = [&](int x, int y) {  // outside the atlas: empty (a glyph at its left or top edge)
    if (x < 0 || y < 0 || x >= size_ || y >= size_) return std::uint8_t{0};
    return pixels_[at(x, y)];
  };
  for (int y = g.y - kPad; y < g.y + g.h + kPad; ++y) {
    for (int x = g.x - kPad; x < g.x + g.w + kPad; ++x) {
      std::uint8_t full = 0, half = 0;
      for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
          const int r2 = dx * dx + dy * dy;
          if (r2 > 4) continue;
          std::uint8_t& m = r2 == 4 ? half : full;
          m = std::max(m, cov(x + dx, y + dy));
        }
      }
      pixels_[at(x, y) + 1] = full;
      pixels_[at(x, y) + 2] = half;
    }
  }
}

void FontAtlas::layout(std::string_view utf8, float sizePx, glm::vec2 baseline, std::vector<GlyphQuad>& out) {
  const int px = std::max(1, static_cast<int>(std::lround(sizePx)));
  prepareSize(px);
  float pen = std::round(baseline.x);
  const float by = std::round(baseline.y);
  for (std::size_t i = 0; i < utf8.size();) {  // decoded in place: no allocation per frame
    const Glyph& g = glyph(decodeNextUtf8(utf8, i), px);
    if (g.w > 0 && g.h > 0) {
      const float x0 = pen + static_cast<float>(g.left - kPad), y0 = by - static_cast<float>(g.top + kPad);
      const float w = static_cast<float>(g.w + 2 * kPad), h = static_cast<float>(g.h + 2 * kPad);
      GlyphQuad q;
      q.p0 = {x0 - 0.5f, y0 - 0.5f};
      q.p1 = {x0 + w - 0.5f, y0 + h - 0.5f};
      q.uv0 = {static_cast<float>(g.x - kPad), static_cast<float>(g.y - kPad)};
      q.uv1 = q.uv0 + glm::vec2(w, h);
      out.push_back(q);
    }
    pen += std::round(g.advance);
  }
}

float FontAtlas::measure(std::string_view utf8, float sizePx) {
  const int px = std::max(1, static_cast<int>(std::lround(sizePx)));
  prepareSize(px);
  float pen = 0;
  for (std::size_t i = 0; i < utf8.size();) pen += std::round(glyph(decodeNextUtf8(utf8, i), px).advance);
  return pen;
}

}  // namespace ts::gfx
