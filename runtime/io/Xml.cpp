#include "runtime/io/Xml.h"

#include "runtime/core/Text.h"
#include "runtime/io/File.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace kage::io {

using core::Diagnostics;
using core::SourceLocation;

// ---- XmlElement -------------------------------------------------------------------------------

const XmlAttribute* XmlElement::attribute(std::string_view attributeName) const {
    for (const XmlAttribute& a : attributes)
        if (a.name == attributeName) return &a;
    return nullptr;
}

std::optional<std::string> XmlElement::get(std::string_view attributeName) const {
    if (const XmlAttribute* a = attribute(attributeName)) return a->value;
    return std::nullopt;
}

std::string XmlElement::get(std::string_view attributeName, std::string_view fallback) const {
    if (const XmlAttribute* a = attribute(attributeName)) return a->value;
    return std::string(fallback);
}

void XmlElement::set(std::string_view attributeName, std::string value) {
    for (XmlAttribute& a : attributes) {
        if (a.name == attributeName) {
            a.value = std::move(value);
            return;
        }
    }
    attributes.push_back({std::string(attributeName), std::move(value), 0, 0});
}

bool XmlElement::remove(std::string_view attributeName) {
    for (auto it = attributes.begin(); it != attributes.end(); ++it) {
        if (it->name == attributeName) {
            attributes.erase(it);
            return true;
        }
    }
    return false;
}

std::vector<const XmlElement*> XmlElement::childrenNamed(std::string_view childName) const {
    std::vector<const XmlElement*> result;
    for (const XmlElement& c : children)
        if (!c.isComment && c.name == childName) result.push_back(&c);
    return result;
}

const XmlElement* XmlElement::firstChild(std::string_view childName) const {
    for (const XmlElement& c : children)
        if (!c.isComment && c.name == childName) return &c;
    return nullptr;
}

XmlElement& XmlElement::addChild(std::string childName) {
    XmlElement& child = children.emplace_back();
    child.name = std::move(childName);
    return child;
}

// ---- pre-parse checks -------------------------------------------------------------------------

namespace {

struct Position {
    int line = 1;
    int column = 1;
};

/** Line and column (1-based, columns in bytes) of a byte offset. */
class LineIndex {
public:
    explicit LineIndex(std::string_view text) : m_text(text) {
        m_starts.push_back(0);
        for (std::size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') m_starts.push_back(i + 1);
    }
    Position at(std::size_t offset) const {
        auto it = std::upper_bound(m_starts.begin(), m_starts.end(), offset);
        std::size_t line = std::size_t(it - m_starts.begin());
        return {int(line), int(offset - m_starts[line - 1] + 1)};
    }
    std::string_view lineText(int line) const {
        if (line < 1 || std::size_t(line) > m_starts.size()) return {};
        std::size_t start = m_starts[std::size_t(line) - 1];
        std::size_t end =
            std::size_t(line) < m_starts.size() ? m_starts[std::size_t(line)] : m_text.size();
        return m_text.substr(start, end - start);
    }
    int lineCount() const { return int(m_starts.size()); }

private:
    std::string_view m_text;
    std::vector<std::size_t> m_starts;
};

bool startsWith(std::string_view text, std::size_t at, std::string_view prefix) {
    return text.substr(at, prefix.size()) == prefix;
}

/** A comment or processing instruction outside the root element, as the scan found it. */
struct OutsideItem {
    std::size_t begin = 0, end = 0; // the whole `<!--...-->` or `<?...?>`
    bool comment = false;
    bool afterRoot = false;
};

/**
 * Checks what tinyxml2 would let through: bytes that are not UTF-8 text (anywhere, comments
 * included), DTD declarations, entity references it does not know, `<` inside attribute values,
 * nesting deeper than the limit (tinyxml2 9 parses recursively with no depth limit) and elements
 * with more attributes than the limit (both parsers are quadratic in them). A small tokenizer
 * (text, tags with quoted values, comments, CDATA, processing instructions), linear in the
 * input.
 */
bool checkText(std::string_view text, const std::string& path, const LineIndex& lines,
               const XmlLimits& limits, Diagnostics& diagnostics,
               std::vector<OutsideItem>& outside) {
    const int maxDepth = limits.maxDepth;
    auto fail = [&](std::size_t offset, const std::string& message) {
        Position p = lines.at(offset);
        diagnostics.error({path, p.line, p.column}, message);
        return false;
    };
    // Checks one character at i (NUL, UTF-8); returns its length, 0 after reporting a problem.
    auto character = [&](std::size_t i) -> std::size_t {
        if (text[i] == '\0')
            return fail(i, "the file contains a NUL byte: it is not a text file"), 0;
        unsigned char byte = static_cast<unsigned char>(text[i]);
        if (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r') {
            char code[8];
            std::snprintf(code, sizeof code, "%04X", byte);
            return fail(i, std::string("control character U+") + code + " is not allowed in XML"),
                   0;
        }
        std::size_t n = core::utf8SequenceLength(text, i);
        if (n == 0) return fail(i, "the file is not valid UTF-8"), 0;
        return n;
    };
    // Checks the characters of [from, to).
    auto span = [&](std::size_t from, std::size_t to) {
        for (std::size_t k = from; k < to;) {
            std::size_t n = character(k);
            if (n == 0) return false;
            k += n;
        }
        return true;
    };
    auto entity = [&](std::size_t i) {
        static const char* known[] = {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"};
        for (const char* k : known)
            if (startsWith(text, i, k)) return true;
        if (startsWith(text, i, "&#")) {
            std::size_t k = i + 2;
            bool hex = k < text.size() && (text[k] == 'x' || text[k] == 'X');
            if (hex) ++k;
            std::size_t digits = 0;
            std::size_t first = k;
            while (k < text.size() && digits < 8 &&
                   (std::isdigit(static_cast<unsigned char>(text[k])) ||
                    (hex && std::isxdigit(static_cast<unsigned char>(text[k]))))) {
                ++k;
                ++digits;
            }
            if (digits > 0 && k < text.size() && text[k] == ';') {
                // XML 1.0 characters only: no control characters, surrogates or non-characters.
                unsigned long code =
                    std::stoul(std::string(text.substr(first, digits)), nullptr, hex ? 16 : 10);
                bool allowed =
                    code == 0x9 || code == 0xA || code == 0xD || (code >= 0x20 && code <= 0xD7FF) ||
                    (code >= 0xE000 && code <= 0xFFFD) || (code >= 0x10000 && code <= 0x10FFFF);
                if (allowed) return true;
                return fail(i, "`" + std::string(text.substr(i, k - i + 1)) +
                                   "` is not a character XML allows");
            }
        }
        std::size_t end = text.find_first_of("; \t\r\n<\"'", i);
        std::size_t length =
            end == std::string_view::npos ? 16 : end - i + (text[end] == ';' ? 1 : 0);
        std::string name(text.substr(i, std::min<std::size_t>(length, 32)));
        return fail(
            i, "unknown entity reference `" + name +
                   "` (only &amp; &lt; &gt; &quot; &apos; and numeric references are allowed)");
    };
    auto skipTo = [&](std::size_t i, std::string_view close, const char* what) -> std::size_t {
        std::size_t end = text.find(close, i);
        if (end == std::string_view::npos)
            return fail(i, std::string(what) + " is never closed"), 0;
        if (!span(i, end)) return 0;
        return end + close.size();
    };

    int depth = 0;
    bool rootSeen = false;
    std::size_t i = 0;
    while (i < text.size()) {
        char c = text[i];
        if (c == '&') {
            if (!entity(i)) return false;
            ++i;
            continue;
        }
        if (c != '<') {
            std::size_t n = character(i);
            if (n == 0) return false;
            i += n;
            continue;
        }
        if (startsWith(text, i, "<!--")) {
            std::size_t begin = i;
            if (!(i = skipTo(i + 4, "-->", "comment"))) return false;
            if (depth == 0) outside.push_back({begin, i, true, rootSeen});
            continue;
        }
        if (startsWith(text, i, "<![CDATA[")) {
            if (!(i = skipTo(i + 9, "]]>", "CDATA section"))) return false;
            continue;
        }
        if (startsWith(text, i, "<!"))
            return fail(i,
                        "DTD declarations (`<!DOCTYPE`, `<!ENTITY`) are not allowed in Kage files");
        if (startsWith(text, i, "<?")) {
            std::size_t begin = i;
            if (!(i = skipTo(i + 2, "?>", "processing instruction"))) return false;
            if (depth == 0) outside.push_back({begin, i, false, rootSeen});
            continue;
        }
        // A tag: walk to its '>' honouring quotes; stop early at a stray '<' (tinyxml2 reports it).
        bool closing = i + 1 < text.size() && text[i + 1] == '/';
        if (!closing && depth == 0) rootSeen = true;
        std::size_t tagStart = i;
        std::size_t k = i + 1;
        char quote = 0;
        int attributes = 0;
        while (k < text.size() && (quote || (text[k] != '>' && text[k] != '<'))) {
            if (k - tagStart > limits.maxTagBytes)
                return fail(tagStart, "a tag longer than " +
                                          std::to_string(limits.maxTagBytes / 1024) +
                                          " KiB (no Kage file needs one)");
            char t = text[k];
            if (!quote && t == '=' && ++attributes > limits.maxAttributes) {
                std::size_t nameEnd = tagStart + 1;
                while (nameEnd < k && !std::isspace(static_cast<unsigned char>(text[nameEnd])))
                    ++nameEnd;
                return fail(
                    tagStart,
                    "element `" +
                        std::string(text.substr(
                            tagStart + 1, std::min<std::size_t>(nameEnd - tagStart - 1, 64))) +
                        "` has more than " + std::to_string(limits.maxAttributes) +
                        " attributes (no Kage file needs that many)");
            }
            if (quote) {
                if (t == quote) {
                    quote = 0;
                } else if (t == '<') {
                    return fail(k, "`<` is not allowed inside an attribute value (write &lt;)");
                } else if (t == '&') {
                    if (!entity(k)) return false;
                } else {
                    std::size_t n = character(k);
                    if (n == 0) return false;
                    k += n;
                    continue;
                }
            } else if (t == '"' || t == '\'') {
                quote = t;
            } else {
                std::size_t n = character(k);
                if (n == 0) return false;
                k += n;
                continue;
            }
            ++k;
        }
        bool complete = k < text.size() && text[k] == '>';
        bool selfClosing = complete && text[k - 1] == '/';
        if (closing) {
            --depth;
        } else if (!selfClosing && ++depth > maxDepth) {
            return fail(tagStart,
                        "elements are nested deeper than " + std::to_string(maxDepth) + " levels");
        }
        i = complete ? k + 1 : k;
    }
    return true;
}

const char* tinyxmlErrorText(tinyxml2::XMLError error) {
    using namespace tinyxml2;
    switch (error) {
    case XML_ERROR_PARSING_ELEMENT:
        return "malformed element";
    case XML_ERROR_PARSING_ATTRIBUTE:
        return "malformed attribute (values must be quoted)";
    case XML_ERROR_PARSING_TEXT:
        return "malformed text";
    case XML_ERROR_PARSING_CDATA:
        return "malformed CDATA section";
    case XML_ERROR_PARSING_COMMENT:
        return "malformed comment";
    case XML_ERROR_PARSING_DECLARATION:
        return "malformed declaration";
    case XML_ERROR_PARSING_UNKNOWN:
        return "malformed markup";
    case XML_ERROR_EMPTY_DOCUMENT:
        return "the file is empty";
    case XML_ERROR_MISMATCHED_ELEMENT:
        return "closing tag does not match the open element";
    default:
        return "the file is not well-formed XML";
    }
}

/** Finds columns for the line numbers tinyxml2 reports, scanning forward in document order. */
class ColumnFinder {
public:
    explicit ColumnFinder(const LineIndex& lines) : m_lines(lines) {}

    /** Column of `<name` on `line`, at or after the last element found on that line. */
    int element(int line, const std::string& name) {
        std::string_view text = m_lines.lineText(line);
        std::size_t from = (line == m_lastLine) ? m_lastOffset : 0;
        std::string needle = "<" + name;
        std::size_t at = text.find(needle, from);
        while (at != std::string_view::npos) {
            std::size_t after = at + needle.size();
            if (after >= text.size() || !isNameChar(text[after])) break;
            at = text.find(needle, at + 1);
        }
        if (at == std::string_view::npos) return 1;
        m_lastLine = line;
        m_lastOffset = at + 1;
        return int(at) + 1;
    }

    /**
     * Line and column of `name=` in the tag that starts at (line, column). Attributes are asked
     * for in document order, so the search for the next one in the same tag starts after the
     * last one found: linear in the tag, not quadratic in its attributes.
     */
    Position attribute(int line, int column, const std::string& name) {
        bool sameTag = line == m_tagLine && column == m_tagColumn;
        if (!sameTag) {
            m_tagLine = line;
            m_tagColumn = column;
            m_attributeLine = line;
            m_attributeOffset = std::size_t(std::max(column, 1) - 1);
        }
        for (int l = m_attributeLine; l <= m_lines.lineCount() && l < line + 64; ++l) {
            std::string_view text = m_lines.lineText(l);
            std::size_t from = (l == m_attributeLine) ? m_attributeOffset : 0;
            std::size_t at = text.find(name, from);
            while (at != std::string_view::npos) {
                bool startOk = at == 0 || !isNameChar(text[at - 1]);
                std::size_t after = at + name.size();
                while (after < text.size() && (text[after] == ' ' || text[after] == '\t'))
                    ++after;
                if (startOk && after < text.size() && text[after] == '=') {
                    // Continue after this attribute's quoted value (when on the same line),
                    // so a later name inside the value is not mistaken for the attribute.
                    std::size_t next = after + 1;
                    while (next < text.size() && (text[next] == ' ' || text[next] == '\t'))
                        ++next;
                    if (next < text.size() && (text[next] == '"' || text[next] == '\'')) {
                        std::size_t close = text.find(text[next], next + 1);
                        if (close != std::string_view::npos) next = close + 1;
                    }
                    m_attributeLine = l;
                    m_attributeOffset = next;
                    return {l, int(at) + 1};
                }
                at = text.find(name, at + 1);
            }
        }
        return {line, column};
    }

private:
    static bool isNameChar(char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
               c == ':';
    }
    const LineIndex& m_lines;
    int m_lastLine = 0;
    std::size_t m_lastOffset = 0;
    int m_tagLine = 0, m_tagColumn = 0; // the tag whose attributes are being located
    int m_attributeLine = 0;
    std::size_t m_attributeOffset = 0; // just after the last attribute found in it
};

struct Converter {
    const std::string& path;
    Diagnostics& diagnostics;
    ColumnFinder columns;
    int maxDepth;
    bool ok = true;

    void convert(const tinyxml2::XMLElement& source, XmlElement& target, int depth) {
        target.name = source.Name();
        target.line = source.GetLineNum();
        target.column = columns.element(target.line, target.name);
        if (depth > maxDepth) {
            diagnostics.error({path, target.line, target.column},
                              "elements are nested deeper than " + std::to_string(maxDepth) +
                                  " levels");
            ok = false;
            return;
        }
        for (const tinyxml2::XMLAttribute* a = source.FirstAttribute(); a; a = a->Next()) {
            Position p = columns.attribute(target.line, target.column, a->Name());
            target.attributes.push_back({a->Name(), a->Value(), p.line, p.column});
        }
        bool hasElements = false;
        std::string text;
        for (const tinyxml2::XMLNode* node = source.FirstChild(); node && ok;
             node = node->NextSibling()) {
            if (const tinyxml2::XMLElement* e = node->ToElement()) {
                hasElements = true;
                convert(*e, target.children.emplace_back(), depth + 1);
            } else if (const tinyxml2::XMLComment* c = node->ToComment()) {
                XmlElement& comment = target.children.emplace_back();
                comment.isComment = true;
                comment.text = c->Value();
                comment.line = c->GetLineNum();
            } else if (const tinyxml2::XMLText* t = node->ToText()) {
                text += t->Value();
            } else if (node->ToUnknown()) {
                diagnostics.error({path, node->GetLineNum(), 1},
                                  "unsupported markup `<!" +
                                      std::string(node->Value()).substr(0, 20) + "`");
                ok = false;
            }
        }
        std::string_view trimmed = core_trim(text);
        if (!trimmed.empty()) {
            if (hasElements) {
                diagnostics.error({path, target.line, target.column},
                                  "<" + target.name + "> mixes text with child elements");
                ok = false;
            }
            target.text = std::string(trimmed);
        }
    }

    static std::string_view core_trim(std::string_view s) {
        std::size_t a = s.find_first_not_of(" \t\r\n");
        if (a == std::string_view::npos) return {};
        std::size_t b = s.find_last_not_of(" \t\r\n");
        return s.substr(a, b - a + 1);
    }
};

/** The text with CR LF and lone CR read as LF, as tinyxml2 reads comments. */
std::string normalizedNewlines(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '\r') {
            out += text[i];
        } else {
            out += '\n';
            if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
        }
    }
    return out;
}

/** Whether a `<?...?>` body is the XML declaration (target `xml`), not a processing instruction. */
bool isXmlDeclaration(std::string_view body) {
    return body.substr(0, 3) == "xml" &&
           (body.size() == 3 || std::isspace(static_cast<unsigned char>(body[3])));
}

} // namespace

std::optional<XmlDocument> parseXml(std::string_view text, const std::string& path,
                                    Diagnostics& diagnostics, const XmlLimits& limits) {
    if (text.size() > limits.maxBytes) {
        diagnostics.error({path, 1, 1},
                          "the file is too large (" + std::to_string(text.size() / (1024 * 1024)) +
                              " MiB; the limit is " +
                              std::to_string(limits.maxBytes / (1024 * 1024)) + " MiB)");
        return std::nullopt;
    }
    LineIndex lines(text);
    std::vector<OutsideItem> outside;
    if (!checkText(text, path, lines, limits, diagnostics, outside)) return std::nullopt;

    // tinyxml2 refuses a processing instruction anywhere but at the very start (it takes each
    // for a declaration), so those outside the root are read here and blanked for it, keeping
    // every line and column. The XML declaration itself is left to tinyxml2.
    std::string blanked;
    for (const OutsideItem& item : outside) {
        if (item.comment || isXmlDeclaration(text.substr(item.begin + 2))) continue;
        if (blanked.empty()) blanked = std::string(text);
        for (std::size_t k = item.begin; k < item.end; ++k)
            if (blanked[k] != '\n') blanked[k] = ' ';
    }
    std::string_view parsed = blanked.empty() ? text : std::string_view(blanked);

    // Entities are processed so "&amp;" reads as "&"; checkText already refused unknown ones.
    tinyxml2::XMLDocument decoded(true, tinyxml2::PRESERVE_WHITESPACE);
    tinyxml2::XMLError status = decoded.Parse(parsed.data(), parsed.size());
    if (status != tinyxml2::XML_SUCCESS) {
        int line = std::max(decoded.ErrorLineNum(), 1);
        std::string detail = tinyxmlErrorText(status);
        if (status == tinyxml2::XML_ERROR_EMPTY_DOCUMENT) line = 1;
        diagnostics.error({path, line, 1}, detail);
        return std::nullopt;
    }
    XmlDocument document;
    document.path = path;
    const tinyxml2::XMLElement* rootElement = nullptr;
    for (const tinyxml2::XMLNode* node = decoded.FirstChild(); node; node = node->NextSibling()) {
        if (const tinyxml2::XMLElement* e = node->ToElement()) {
            if (rootElement) {
                diagnostics.error({path, e->GetLineNum(), 1},
                                  "a second root element <" + std::string(e->Name()) + ">");
                return std::nullopt;
            }
            rootElement = e;
        } else if (node->ToUnknown()) {
            diagnostics.error({path, node->GetLineNum(), 1},
                              rootElement ? "unsupported markup after the root element"
                                          : "unsupported markup before the root element");
            return std::nullopt;
        } else if (const tinyxml2::XMLText* t = node->ToText()) {
            if (!Converter::core_trim(t->Value()).empty()) {
                diagnostics.error({path, t->GetLineNum(), 1}, "text outside the root element");
                return std::nullopt;
            }
        }
    }
    if (!rootElement) {
        diagnostics.error({path, 1, 1}, "the file has no root element");
        return std::nullopt;
    }
    // Comments and instructions around the root, in file order, from the scan.
    for (const OutsideItem& item : outside) {
        std::size_t open = item.comment ? 4 : 2, close = item.comment ? 3 : 2;
        std::string_view body =
            text.substr(item.begin + open, item.end - item.begin - open - close);
        if (!item.comment && isXmlDeclaration(body)) continue; // the writer writes its own
        XmlElement& kept = (item.afterRoot ? document.epilogue : document.prolog).emplace_back();
        (item.comment ? kept.isComment : kept.isInstruction) = true;
        kept.text = normalizedNewlines(body);
        Position at = lines.at(item.begin);
        kept.line = at.line;
        kept.column = at.column;
    }
    Converter converter{path, diagnostics, ColumnFinder(lines), limits.maxDepth};
    converter.convert(*rootElement, document.root, 1);
    if (!converter.ok) return std::nullopt;
    return document;
}

std::optional<XmlDocument> readXmlFile(const std::string& path, Diagnostics& diagnostics,
                                       const XmlLimits& limits) {
    auto text = readTextFile(path, limits.maxBytes, diagnostics, {path, 1, 1});
    if (!text) return std::nullopt;
    return parseXml(*text, path, diagnostics, limits);
}

// ---- writer -----------------------------------------------------------------------------------

namespace {

void escapeInto(std::string& out, std::string_view text, bool attribute) {
    for (char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            if (attribute)
                out += "&quot;";
            else
                out += c;
            break;
        case '\n':
            if (attribute)
                out += "&#10;";
            else
                out += c;
            break;
        case '\t':
            if (attribute)
                out += "&#9;";
            else
                out += c;
            break;
        case '\r':
            out += "&#13;";
            break;
        default:
            out += c;
        }
    }
}

void writeElement(std::string& out, const XmlElement& element, int depth) {
    std::string indent(std::size_t(depth) * 4, ' ');
    if (element.isComment) {
        out += indent + "<!--" + element.text + "-->\n";
        return;
    }
    if (element.isInstruction) {
        out += indent + "<?" + element.text + "?>\n";
        return;
    }
    out += indent + "<" + element.name;
    for (const XmlAttribute& a : element.attributes) {
        out += ' ' + a.name + "=\"";
        escapeInto(out, a.value, true);
        out += '"';
    }
    if (element.children.empty() && element.text.empty()) {
        out += "/>\n";
        return;
    }
    out += '>';
    if (element.children.empty()) {
        escapeInto(out, element.text, false);
        out += "</" + element.name + ">\n";
        return;
    }
    out += '\n';
    for (const XmlElement& child : element.children)
        writeElement(out, child, depth + 1);
    out += indent + "</" + element.name + ">\n";
}

} // namespace

std::string writeXml(const XmlDocument& document) {
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    for (const XmlElement& item : document.prolog)
        writeElement(out, item, 0);
    writeElement(out, document.root, 0);
    for (const XmlElement& item : document.epilogue)
        writeElement(out, item, 0);
    return out;
}

} // namespace kage::io
