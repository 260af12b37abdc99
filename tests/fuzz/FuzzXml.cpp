// Fuzz target: the XML reader and the canonical writer. Invariants: no crash, and the canonical
// text of anything that parses parses again to the same canonical text.

#include "runtime/io/Xml.h"

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    kage::core::Diagnostics diagnostics;
    auto document = kage::io::parseXml(text, "fuzz.xml", diagnostics);
    if (!document) {
        if (!diagnostics.hasErrors()) std::abort(); // a refusal always says why
        return 0;
    }
    std::string canonical = kage::io::writeXml(*document);
    kage::core::Diagnostics again;
    auto reparsed = kage::io::parseXml(canonical, "fuzz.xml", again);
    if (!reparsed || kage::io::writeXml(*reparsed) != canonical) std::abort();
    return 0;
}
