#pragma once

// Internal to kage_geometry (included by ObjFormat.cpp and MeshImport.cpp only): what makes bytes
// a text mesh file (OBJ, OFF, ASCII PLY), checked before any reader sees them.

#include "runtime/core/Error.h"
#include "runtime/core/Text.h"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace kage::geometry::detail {

/** The text without a leading UTF-8 byte-order mark (editors on Windows add one). */
inline std::string_view withoutByteOrderMark(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    return text;
}

/**
 * Refuses bytes that are not a text mesh, with the place of the first bad byte: a UTF-16 or
 * UTF-32 byte-order mark, a NUL or other control byte (tab, CR, form feed and vertical tab are
 * spaces), or invalid UTF-8 outside a comment (`#` to the end of the line; with `plyHeader`,
 * also header lines that start with `comment` or `obj_info`). Old exporters write Latin-1 in
 * comments, which no reader looks at; a name in the geometry has to be UTF-8 to be reported.
 *
 * `text` is the whole file, its UTF-8 byte-order mark included (columns on line 1 count from
 * after it); only bytes [from, to) are checked. Linear in the bytes checked.
 */
inline bool checkMeshText(std::string_view text, const std::string& file, core::Diagnostics& d,
                          std::size_t from = 0, std::size_t to = std::string_view::npos,
                          bool plyHeader = false) {
    const std::string prefix = "not a text mesh file: ";
    if (text.substr(0, 2) == "\xFF\xFE" || text.substr(0, 2) == "\xFE\xFF" ||
        text.substr(0, 4) == std::string_view("\0\0\xFE\xFF", 4)) {
        d.error({file, 1, 1}, prefix + "it is UTF-16 or UTF-32 (save it as UTF-8 or ASCII)");
        return false;
    }
    const std::size_t start = text.size() - withoutByteOrderMark(text).size();
    to = std::min(to, text.size());
    from = std::min(std::max(from, start), to);
    int line = 1;
    std::size_t lineStart = start;
    for (std::size_t i = start; i < from; ++i)
        if (text[i] == '\n') ++line, lineStart = i + 1;
    bool comment = false;
    auto fail = [&](std::size_t i, const std::string& why) {
        d.error({file, line, static_cast<int>(i - lineStart) + 1}, prefix + why);
        return false;
    };
    auto startsComment = [&](std::size_t i) {
        std::string_view rest = text.substr(i, 9);
        return plyHeader && (rest.substr(0, 8) == "comment " || rest.substr(0, 9) == "obj_info ");
    };
    comment = from == lineStart && startsComment(from);
    for (std::size_t i = from; i < to;) {
        unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == '\n') {
            ++line;
            lineStart = ++i;
            comment = startsComment(i);
            continue;
        }
        if (c == 0) return fail(i, "it contains a NUL byte (is it binary, or UTF-16?)");
        if (c < 0x20 && c != '\t' && c != '\r' && c != '\f' && c != '\v') {
            char code[8];
            std::snprintf(code, sizeof code, "%02X", c);
            return fail(i, std::string("it contains the control byte 0x") + code +
                               " (is it a binary file?)");
        }
        if (c == '#') comment = true;
        if (c < 0x80) {
            ++i;
            continue;
        }
        std::size_t n = core::utf8SequenceLength(text, i);
        if (n == 0) {
            if (!comment) return fail(i, "it is not valid UTF-8 (save it as UTF-8 or ASCII)");
            n = 1;
        }
        i += n;
    }
    return true;
}

/** A number a 32-bit float holds: finite and within ±FLT_MAX (`nan`, `inf`, `1e39` are not). */
inline bool isFiniteFloat(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double value = 0;
    auto r = std::from_chars(s.data(), s.data() + s.size(), value);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(value) &&
           std::abs(value) <= double(FLT_MAX);
}

} // namespace kage::geometry::detail
