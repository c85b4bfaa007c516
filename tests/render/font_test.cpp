// The HUD font beyond ASCII (font.hpp): UTF-8 decoded, accented Latin from DejaVu Sans,
// kana and kanji from Noto Sans CJK baked on first use, a box for what no font has, the
// atlas re-uploaded only when it grew, and Japanese wrapped without spaces.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "render/font.hpp"
#include "render/painter.hpp"

namespace pourlab::render {
namespace {

class FontText : public ::testing::Test {
 protected:
  Font font{default_font_paths(), 18.0f, 40.0f};
  // Fails, saying why, where fonts-noto-cjk is not installed (tools/packages.txt installs it).
  bool cjk() {
    if (font.fonts_loaded() >= 2) return true;
    ADD_FAILURE() << "Noto Sans CJK is not installed (apt install fonts-noto-cjk): Japanese shows as boxes";
    return false;
  }
  // The atlas texels under the quads of `text` that are inked.
  int inked_texels(const std::string& text, int size) {
    std::vector<Vertex2D> quads;
    const float white[4] = {1, 1, 1, 1};
    font.add_text(text, 0, 0, size, white, quads);
    int inked = 0;
    const auto& a = font.atlas();
    for (std::size_t q = 0; q + 5 < quads.size(); q += 6) {
      const int x0 = static_cast<int>(quads[q].u * 1024), y0 = static_cast<int>(quads[q].v * 1024);
      const int x1 = static_cast<int>(quads[q + 2].u * 1024), y1 = static_cast<int>(quads[q + 2].v * 1024);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) inked += a[static_cast<std::size_t>(y * 1024 + x)] > 128;
    }
    return inked;
  }
};

TEST_F(FontText, AccentedNamesAreTheirOwnGlyphsNotQuestionMarks) {
  EXPECT_TRUE(font.covers(U'ë'));
  EXPECT_TRUE(font.covers(U'ñ'));
  const float q = font.width("Zo?", 0);
  EXPECT_NE(font.width("Zoë", 0), q) << "'ë' is drawn as itself, not as '?'";
  EXPECT_NEAR(font.width("Zoë", 0), font.width("Zoe", 0), 0.01) << "an e with a diaeresis is as wide as an e";
  EXPECT_GT(inked_texels("ë", 0), inked_texels("e", 0)) << "the dots are inked";
}

TEST_F(FontText, KanaAndKanjiComeFromTheCjkFontAndAreWide) {
  if (!cjk()) return;
  EXPECT_TRUE(font.covers(U'か'));
  EXPECT_TRUE(font.covers(U'注'));
  const float kana = font.width("さくら", 0);
  // A kana is a full em: about the pixel height, wider than two narrow Latin letters.
  EXPECT_GT(kana, 3 * 13.0f) << kana;
  EXPECT_LT(kana, 3 * 19.0f) << kana;
  EXPECT_GT(font.width("注", 1), 1.6f * font.width("a", 1));
  EXPECT_GT(inked_texels("注ぐ", 1), 150) << "the glyphs are really in the atlas";
}

TEST_F(FontText, AGlyphNoFontHasIsAVisibleBoxAndBadBytesDoNotCrash) {
  const char32_t missing = 0x10FFFD;  // a private-use code point no font draws
  EXPECT_FALSE(font.covers(missing));
  const std::string box = "\xF4\x8F\xBF\xBD";
  EXPECT_GT(font.width(box, 0), 4.0f) << "the box takes room";
  EXPECT_GT(inked_texels(box, 0), 20) << "and is inked";
  // Cut, stray and overlong bytes are each one replacement character (U+FFFD), drawn.
  EXPECT_GT(font.width("a\xE3\x81", 0), font.width("a", 0));
  EXPECT_GT(font.width("\x80\xC0\xAF", 0), 0.0f);
}

TEST_F(FontText, TheRevisionMovesOnlyWhenANewGlyphIsBaked) {
  const unsigned r0 = font.revision();
  font.width("plain ASCII", 0);
  EXPECT_EQ(font.revision(), r0) << "ASCII is baked up front";
  font.width("é", 0);
  const unsigned r1 = font.revision();
  EXPECT_EQ(r1, r0 + 1);
  font.width("éé", 0);
  font.width("é", 0);
  EXPECT_EQ(font.revision(), r1) << "a glyph is baked once per size";
  font.width("é", 1);
  EXPECT_EQ(font.revision(), r1 + 1);
}

TEST_F(FontText, AFullAtlasDrawsBoxesRatherThanFailing) {
  if (!cjk()) return;
  // Thousands of distinct large kanji: far more than any screen shows.
  std::string many;
  for (char32_t c = 0x4E00; c < 0x4E00 + 3000; ++c) {
    many += static_cast<char>(0xE0 | (c >> 12));
    many += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    many += static_cast<char>(0x80 | (c & 0x3F));
  }
  const float w = font.width(many, 1);
  EXPECT_GT(w, 0.0f);
  const unsigned baked = font.revision();
  EXPECT_GT(baked, 300u) << "room for hundreds of large glyphs";
  EXPECT_LT(baked, 3000u) << "the atlas filled (else this test tests nothing)";
  EXPECT_FALSE(font.covers(0x10FFFD));
  EXPECT_GT(font.width("\xE9\xBE\xA0", 1), 4.0f) << "a kanji asked for after the atlas filled is still drawn (as a box)";
  std::cout << "atlas holds " << baked << " large CJK glyphs beside ASCII\n";
}

TEST_F(FontText, JapaneseWrapsBetweenCharactersAndKeepsPunctuationWithItsWord) {
  if (!cjk()) return;
  const std::string text = "二つの蛇口が交互に出ます。出ている方の下にカップを置き、150 cc 以上受けてください。";
  const auto lines = wrap_pixels(font, text, 0, 160);
  ASSERT_GT(lines.size(), 2u);
  std::string joined;
  for (const auto& l : lines) {
    EXPECT_LE(font.width(l, 0), 160) << l;
    EXPECT_NE(l.rfind("。", 0), 0u) << "a line never starts with a full stop: " << l;
    EXPECT_NE(l.rfind("、", 0), 0u) << l;
    joined += l;
  }
  std::string expected = text;  // the two spaces around "150 cc" may become line ends
  auto strip = [](std::string s) {
    std::erase(s, ' ');
    return s;
  };
  EXPECT_EQ(strip(joined), strip(expected)) << "nothing lost, nothing cut inside a character";
}

}  // namespace
}  // namespace pourlab::render
