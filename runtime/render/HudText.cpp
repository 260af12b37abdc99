#include "runtime/render/HudText.h"

#include <array>
#include <cctype>
#include <string>

namespace kage::render {

namespace {

/** One glyph: its character and its rows top to bottom, `#` lit, `.` not, rows split by spaces. */
struct Glyph {
    char c;
    const char* rows;
};

constexpr std::array kGlyphs{
    Glyph{'A', ".###. #...# #...# ##### #...# #...# #...#"},
    Glyph{'B', "####. #...# #...# ####. #...# #...# ####."},
    Glyph{'C', ".###. #...# #.... #.... #.... #...# .###."},
    Glyph{'D', "####. #...# #...# #...# #...# #...# ####."},
    Glyph{'E', "##### #.... #.... ####. #.... #.... #####"},
    Glyph{'F', "##### #.... #.... ####. #.... #.... #...."},
    Glyph{'G', ".###. #...# #.... #.### #...# #...# .####"},
    Glyph{'H', "#...# #...# #...# ##### #...# #...# #...#"},
    Glyph{'I', ".###. ..#.. ..#.. ..#.. ..#.. ..#.. .###."},
    Glyph{'J', "..### ...#. ...#. ...#. ...#. #..#. .##.."},
    Glyph{'K', "#...# #..#. #.#.. ##... #.#.. #..#. #...#"},
    Glyph{'L', "#.... #.... #.... #.... #.... #.... #####"},
    Glyph{'M', "#...# ##.## #.#.# #.#.# #...# #...# #...#"},
    Glyph{'N', "#...# #...# ##..# #.#.# #..## #...# #...#"},
    Glyph{'O', ".###. #...# #...# #...# #...# #...# .###."},
    Glyph{'P', "####. #...# #...# ####. #.... #.... #...."},
    Glyph{'Q', ".###. #...# #...# #...# #.#.# #..#. .##.#"},
    Glyph{'R', "####. #...# #...# ####. #.#.. #..#. #...#"},
    Glyph{'S', ".#### #.... #.... .###. ....# ....# ####."},
    Glyph{'T', "##### ..#.. ..#.. ..#.. ..#.. ..#.. ..#.."},
    Glyph{'U', "#...# #...# #...# #...# #...# #...# .###."},
    Glyph{'V', "#...# #...# #...# #...# #...# .#.#. ..#.."},
    Glyph{'W', "#...# #...# #...# #.#.# #.#.# #.#.# .#.#."},
    Glyph{'X', "#...# #...# .#.#. ..#.. .#.#. #...# #...#"},
    Glyph{'Y', "#...# #...# .#.#. ..#.. ..#.. ..#.. ..#.."},
    Glyph{'Z', "##### ....# ...#. ..#.. .#... #.... #####"},
    Glyph{'0', ".###. #...# #..## #.#.# ##..# #...# .###."},
    Glyph{'1', "..#.. .##.. ..#.. ..#.. ..#.. ..#.. .###."},
    Glyph{'2', ".###. #...# ....# ...#. ..#.. .#... #####"},
    Glyph{'3', "##### ...#. ..#.. ...#. ....# #...# .###."},
    Glyph{'4', "...#. ..##. .#.#. #..#. ##### ...#. ...#."},
    Glyph{'5', "##### #.... ####. ....# ....# #...# .###."},
    Glyph{'6', "..##. .#... #.... ####. #...# #...# .###."},
    Glyph{'7', "##### ....# ...#. ..#.. .#... .#... .#..."},
    Glyph{'8', ".###. #...# #...# .###. #...# #...# .###."},
    Glyph{'9', ".###. #...# #...# .#### ....# ...#. .##.."},
    Glyph{' ', "..... ..... ..... ..... ..... ..... ....."},
    Glyph{'.', "..... ..... ..... ..... ..... .##.. .##.."},
    Glyph{',', "..... ..... ..... ..... .##.. ..#.. .#..."},
    Glyph{':', "..... .##.. .##.. ..... .##.. .##.. ....."},
    Glyph{'-', "..... ..... ..... ##### ..... ..... ....."},
    Glyph{'=', "..... ..... ##### ..... ##### ..... ....."},
    Glyph{'+', "..... ..#.. ..#.. ##### ..#.. ..#.. ....."},
    Glyph{'!', "..#.. ..#.. ..#.. ..#.. ..#.. ..... ..#.."},
    Glyph{'?', ".###. #...# ....# ...#. ..#.. ..... ..#.."},
    Glyph{'\'', "..#.. ..#.. .#... ..... ..... ..... ....."},
    Glyph{'/', "..... ....# ...#. ..#.. .#... #.... ....."},
    Glyph{'(', "...#. ..#.. .#... .#... .#... ..#.. ...#."},
    Glyph{')', ".#... ..#.. ...#. ...#. ...#. ..#.. .#..."},
    Glyph{'%', "##... ##..# ...#. ..#.. .#... #..## ...##"},
};

constexpr bool wellFormed() {
    for (const Glyph& g : kGlyphs)
        if (std::char_traits<char>::length(g.rows) != kGlyphRows * (kGlyphColumns + 1) - 1)
            return false;
    return true;
}
static_assert(wellFormed(), "each glyph is 7 rows of 5 cells, separated by spaces");

const Glyph& glyphOf(char c) {
    char upper = char(std::toupper(static_cast<unsigned char>(c)));
    for (const Glyph& g : kGlyphs)
        if (g.c == upper) return g;
    for (const Glyph& g : kGlyphs)
        if (g.c == '?') return g;
    return kGlyphs.front();
}

constexpr int kAdvance = kGlyphColumns + 1;

} // namespace

std::vector<OverlayQuad> textQuads(std::string_view text, glm::vec2 topLeft, float pixel,
                                   glm::vec4 colour) {
    std::vector<OverlayQuad> quads;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char* rows = glyphOf(text[i]).rows;
        const float x0 = topLeft.x + float(i) * float(kAdvance) * pixel;
        for (int row = 0; row < kGlyphRows; ++row) {
            const char* cells = rows + row * (kGlyphColumns + 1);
            // Each run of lit cells in the row is one quad.
            for (int column = 0; column < kGlyphColumns;) {
                if (cells[column] != '#') {
                    ++column;
                    continue;
                }
                int end = column;
                while (end < kGlyphColumns && cells[end] == '#')
                    ++end;
                OverlayQuad q;
                q.position = {x0 + float(column) * pixel, topLeft.y + float(row) * pixel};
                q.size = {float(end - column) * pixel, pixel};
                q.material = "Base/materials/Unlit.kmaterial";
                q.colour = colour;
                quads.push_back(q);
                column = end;
            }
        }
    }
    return quads;
}

float textWidth(std::string_view text, float pixel) {
    if (text.empty()) return 0;
    return (float(text.size()) * float(kAdvance) - 1) * pixel;
}

} // namespace kage::render
