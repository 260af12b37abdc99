#pragma once

#include "runtime/core/Error.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kage::io {

/** One attribute with where it was written. */
struct XmlAttribute {
    std::string name;
    std::string value;
    int line = 0;
    int column = 0;
};

/**
 * Kage's own XML tree: elements with ordered attributes, leaf text and comments, each with its
 * source location. tinyxml2 reads the file (inside kage_io only); every loader works on this tree,
 * so no other target sees tinyxml2. Mixed content (text beside child elements) is not part of
 * any Kage format and is rejected when parsing.
 */
struct XmlElement {
    std::string name; // empty for a comment or a processing instruction
    std::vector<XmlAttribute> attributes;
    std::vector<XmlElement> children;
    std::string text; // leaf text (trimmed), the comment's text, or what is between `<?` and `?>`
    bool isComment = false;
    bool isInstruction = false; // a processing instruction (only in a prolog or an epilogue)
    int line = 0;
    int column = 0;

    const XmlAttribute* attribute(std::string_view attributeName) const;
    /** The attribute's value, or nullopt. */
    std::optional<std::string> get(std::string_view attributeName) const;
    std::string get(std::string_view attributeName, std::string_view fallback) const;
    /** Sets (or appends, keeping order) an attribute. */
    void set(std::string_view attributeName, std::string value);
    bool remove(std::string_view attributeName);

    /** Child elements with that name (comments skipped). */
    std::vector<const XmlElement*> childrenNamed(std::string_view childName) const;
    const XmlElement* firstChild(std::string_view childName) const;
    XmlElement& addChild(std::string childName);
};

/**
 * A parsed file: its path (for messages), root element, and the comments and processing
 * instructions around it, in file order. The XML declaration (`<?xml ...?>`) is not kept: the
 * writer always writes its own.
 */
struct XmlDocument {
    std::string path;
    std::vector<XmlElement> prolog; // comments and processing instructions before the root
    XmlElement root;
    std::vector<XmlElement> epilogue; // comments and processing instructions after the root

    core::SourceLocation locate(const XmlElement& element) const {
        return {path, element.line, element.column};
    }
    core::SourceLocation locate(const XmlAttribute& attribute) const {
        return {path, attribute.line, attribute.column};
    }
};

/**
 * Hard limits that keep hostile input from costing memory, stack or time. `maxAttributes`
 * bounds the attributes of one element: tinyxml2 9 and libxml2 2.9 are both quadratic in the
 * attributes of one element (40,000 take tinyxml2 3.6 s), and no Kage file needs more than a
 * few dozen, so a linear pre-scan refuses more before either parser sees the file.
 */
struct XmlLimits {
    std::size_t maxBytes = 16u * 1024u * 1024u;
    int maxDepth = 64;
    int maxAttributes = 128;
    /** One tag (`<name a="…" …>`): the longest tag in the shipped files is under 400 bytes, and
     *  libxml2's streaming reader rescans a tag from its start for each chunk it receives. */
    std::size_t maxTagBytes = 64u * 1024u;
};

/**
 * Parses XML text. Rejects, with a located error: files over the size limit, NUL bytes and
 * invalid UTF-8, DOCTYPE/ENTITY declarations (tinyxml2 ignores DTDs, which would let unknown
 * entities pass silently), entity references other than the five predefined and numeric ones,
 * nesting deeper than the limit, an element with more attributes or a tag longer than the
 * limits, mixed
 * content, and anything tinyxml2 cannot parse.
 * Returns nullopt when there was an error; every problem is in `diagnostics`.
 */
std::optional<XmlDocument> parseXml(std::string_view text, const std::string& path,
                                    core::Diagnostics& diagnostics, const XmlLimits& limits = {});

/** Reads a file (io::readTextFile with the size limit) and parses it. */
std::optional<XmlDocument> readXmlFile(const std::string& path, core::Diagnostics& diagnostics,
                                       const XmlLimits& limits = {});

/**
 * The canonical text of a document: `<?xml version="1.0" encoding="UTF-8"?>`, the prolog one
 * item per line, four-space indentation, one element per line, attributes in their stored order,
 * leaf text inline, empty elements self-closed, the epilogue one item per line, LF line endings
 * and a final newline. Comment and instruction text is written as it was read. Writing a parsed
 * canonical file reproduces it byte for byte.
 */
std::string writeXml(const XmlDocument& document);

} // namespace kage::io
