#include "runtime/io/Xml.h"

#include <gtest/gtest.h>

using namespace std::string_literals;

#include <filesystem>
#include <fstream>

using namespace kage;

namespace {

std::optional<io::XmlDocument> parse(std::string_view text, core::Diagnostics& d) {
    return io::parseXml(text, "test.xml", d);
}

std::string firstError(std::string_view text) {
    core::Diagnostics d;
    auto document = parse(text, d);
    EXPECT_FALSE(document) << text;
    return d.empty() ? std::string() : d.items().front().toString();
}

} // namespace

TEST(Xml, ElementsAndAttributesKnowWhereTheyAre) {
    core::Diagnostics d;
    auto doc = parse("<?xml version=\"1.0\"?>\n<scene name=\"A\">\n  <entity  name=\"B\"\n         "
                     " template=\"T\"/>\n</scene>\n",
                     d);
    ASSERT_TRUE(doc) << d.toString();
    const io::XmlElement& entity = doc->root.children.at(0);
    EXPECT_EQ(entity.line, 3);
    EXPECT_EQ(entity.column, 3);
    const io::XmlAttribute* name = entity.attribute("name");
    ASSERT_TRUE(name);
    EXPECT_EQ(name->line, 3);
    EXPECT_EQ(name->column, 12);
    const io::XmlAttribute* tmpl = entity.attribute("template");
    EXPECT_EQ(tmpl->line, 4);
    EXPECT_EQ(tmpl->column, 11);
}

TEST(Xml, CanonicalWriterRoundTripsByteForByte) {
    std::string canonical = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                            "<!-- leading comment -->\n"
                            "<scene name=\"A &amp; B\" z=\"1\" a=\"2\">\n"
                            "    <description>Text &lt;here&gt;</description>\n"
                            "    <!-- kept -->\n"
                            "    <entities>\n"
                            "        <entity name=\"Line&#10;break\"/>\n"
                            "    </entities>\n"
                            "</scene>\n";
    core::Diagnostics d;
    auto doc = parse(canonical, d);
    ASSERT_TRUE(doc) << d.toString();
    EXPECT_EQ(doc->root.get("name").value(), "A & B");
    EXPECT_EQ(io::writeXml(*doc), canonical);
}

TEST(Xml, MessyInputBecomesCanonical) {
    core::Diagnostics d;
    auto doc = parse("<a\r\n   x='1'><b   y=\"2\"></b>\r\n\t<c>  t  </c></a>", d);
    ASSERT_TRUE(doc);
    EXPECT_EQ(io::writeXml(*doc), "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a x=\"1\">\n    <b "
                                  "y=\"2\"/>\n    <c>t</c>\n</a>\n");
}

TEST(Xml, HostileInputIsRefusedWithALocation) {
    EXPECT_EQ(firstError("<a>\n<!DOCTYPE x [<!ENTITY e \"boom\">]>\n</a>")
                  .rfind("test.xml:2:1: error: DTD", 0),
              0u);
    EXPECT_NE(firstError("<!DOCTYPE a><a/>").find("DTD declarations"), std::string::npos);
    EXPECT_EQ(firstError("<a>\n  &lol;</a>"),
              "test.xml:2:3: error: unknown entity reference `&lol;` (only &amp; "
              "&lt; &gt; &quot; &apos; and numeric references are allowed)");
    EXPECT_NE(firstError("<a>b\0</a>"s).find("NUL byte"), std::string::npos);
    EXPECT_NE(firstError("<a>\x01\x02</a>").find("control character U+0001"), std::string::npos);
    EXPECT_NE(firstError("<a>\xff\xfe</a>").find("not valid UTF-8"), std::string::npos);
    EXPECT_NE(firstError("<a><b>text<c/></b></a>").find("mixes text"), std::string::npos);
    EXPECT_NE(firstError("").find("empty"), std::string::npos);
    EXPECT_NE(firstError("<a>").find("test.xml:1"), std::string::npos);
    EXPECT_NE(firstError("<a></b>").find("error"), std::string::npos);
    EXPECT_NE(firstError("<a/><b/>").find("second root"), std::string::npos);
    EXPECT_NE(
        firstError("<a x=\"<!-- \xff -->\"/>").find("`<` is not allowed inside an attribute value"),
        std::string::npos);
    EXPECT_NE(firstError("<a><!-- \xff --></a>").find("not valid UTF-8"), std::string::npos);
    EXPECT_NE(firstError("<a>&#12;</a>").find("`&#12;` is not a character XML allows"),
              std::string::npos);
    EXPECT_NE(firstError("<a>\x0c</a>").find("control character U+000C"), std::string::npos);
    core::Diagnostics fine;
    EXPECT_TRUE(parse("<a x=\"&#x9;&#10;&#13;&#xE9;\">&#65;&#x1F600;</a>", fine))
        << fine.toString();
    std::string deep;
    for (int i = 0; i < 100000; ++i)
        deep += "<d>";
    EXPECT_NE(firstError(deep).find("nested deeper than 64"), std::string::npos);
    std::string unclosed;
    for (int i = 0; i < 200000; ++i)
        unclosed += "<a x=\"";
    EXPECT_FALSE(firstError(unclosed).empty());
}

std::string elementWithAttributes(int count) {
    std::string text = "<scene>\n  <entity";
    for (int i = 0; i < count; ++i)
        text += " a" + std::to_string(i) + "=\"" + std::to_string(i) + "\"";
    return text + "/>\n</scene>\n";
}

TEST(Xml, AnAttributeFloodIsOneLocatedErrorBeforeAnyParser) {
    // Both tinyxml2 and libxml2 are quadratic in the attributes of one element: the pre-scan
    // refuses past the limit with a single error at the element, whatever the flood's size.
    for (int count : {129, 5000, 100000}) {
        core::Diagnostics d;
        EXPECT_FALSE(parse(elementWithAttributes(count), d)) << count;
        ASSERT_EQ(d.items().size(), 1u) << count;
        EXPECT_EQ(d.items().front().toString(),
                  "test.xml:2:3: error: element `entity` has more than 128 attributes (no Kage "
                  "file needs that many)");
    }
    core::Diagnostics d;
    auto atTheLimit = parse(elementWithAttributes(128), d);
    ASSERT_TRUE(atTheLimit) << d.items().front().toString();
    EXPECT_EQ(atTheLimit->root.children.front().attributes.size(), 128u);
    // One tag of 64 KiB and more is refused at its start; text of any length is not a tag.
    core::Diagnostics longTag;
    EXPECT_FALSE(
        parse("<scene>\n<entity name=\"" + std::string(70000, 'x') + "\"/></scene>", longTag));
    ASSERT_EQ(longTag.items().size(), 1u);
    EXPECT_EQ(longTag.items().front().toString(),
              "test.xml:2:1: error: a tag longer than 64 KiB (no Kage file needs one)");
    core::Diagnostics longText;
    EXPECT_TRUE(parse("<scene>" + std::string(200000, 'x') + "</scene>", longText));
    // '=' inside quoted values and in text is no attribute.
    std::string quoted =
        "<scene note=\"" + std::string(1000, '=') + "\">" + std::string(1000, '=') + "</scene>";
    core::Diagnostics ok;
    EXPECT_TRUE(parse(quoted, ok));
}

TEST(Xml, FilesOverTheLimitAreRefusedBeforeReading) {
    std::string path = testing::TempDir() + "kage-huge.kscene";
    {
        std::ofstream out(path, std::ios::binary);
        out << "<scene name=\"Huge\"><entities>";
        std::string entity = "<entity name=\"E\" template=\"Base/StaticMesh\"/>";
        for (std::size_t written = 0; written < 50u * 1024u * 1024u; written += entity.size())
            out << entity;
        out << "</entities></scene>";
    }
    core::Diagnostics d;
    EXPECT_FALSE(io::readXmlFile(path, d));
    ASSERT_TRUE(d.hasErrors());
    EXPECT_NE(d.items().front().message.find("too large"), std::string::npos);
    std::filesystem::remove(path);
}

TEST(Xml, CommentsAndInstructionsAroundTheRootAreKeptInOrder) {
    const std::string canonical = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                                  "<!-- licence: CC-BY -->\n"
                                  "<?kage-studio layout=\"wide\"?>\n"
                                  "<scene name=\"S\"/>\n"
                                  "<!-- generated by the village tool; edit the template -->\n"
                                  "<?xml-stylesheet href=\"scene.css\"?>\n"
                                  "<!--second-->\n";
    core::Diagnostics d;
    auto doc = parse(canonical, d);
    ASSERT_TRUE(doc) << d.toString();
    ASSERT_EQ(doc->prolog.size(), 2u);
    EXPECT_TRUE(doc->prolog[1].isInstruction);
    EXPECT_EQ(doc->prolog[1].text, "kage-studio layout=\"wide\"");
    ASSERT_EQ(doc->epilogue.size(), 3u);
    EXPECT_TRUE(doc->epilogue[0].isComment);
    EXPECT_EQ(doc->epilogue[0].line, 5);
    EXPECT_TRUE(doc->epilogue[1].isInstruction);
    EXPECT_EQ(doc->epilogue[1].text, "xml-stylesheet href=\"scene.css\"");
    EXPECT_EQ(io::writeXml(*doc), canonical);

    // Written messily, the same document comes out canonical, and stays so.
    auto messy = parse("<?xml version='1.0'?><scene name='S'></scene>  <!-- generated by the "
                       "village tool; edit the template -->\r\n\r\n<?xml-stylesheet "
                       "href=\"scene.css\"?><!--second-->",
                       d);
    ASSERT_TRUE(messy) << d.toString();
    std::string once = io::writeXml(*messy);
    EXPECT_EQ(once, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<scene name=\"S\"/>\n"
                    "<!-- generated by the village tool; edit the template -->\n"
                    "<?xml-stylesheet href=\"scene.css\"?>\n<!--second-->\n");
    auto again = parse(once, d);
    ASSERT_TRUE(again) << d.toString();
    EXPECT_EQ(io::writeXml(*again), once);
}
