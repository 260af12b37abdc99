// kage format [--check] PATH… — rewrite files in their canonical form.

#include "runtime/app/Command.h"
#include "runtime/io/File.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/Xml.h"

#include <iostream>

using namespace kage;

namespace {

const char* kUsage = R"(usage: kage format [--check] PATH...

Rewrites Kage XML files (.kproject .kpackage .kscene .ktemplate .ssmap .kmaterial; folders are
searched recursively) in their canonical form: an XML declaration, four-space indentation,
one element per line, attributes in their written order, empty elements self-closed, LF line
endings and a final newline. Comments are kept. Saving an unchanged file from the studio
gives the same bytes, so diffs show only real edits.

  --check   change nothing; print each file that is not canonical and exit 1 if any

A file that cannot be parsed is reported as file:line:col: error: message and gives exit 1.
)";

int run(app::Arguments& args) {
    bool check = args.flag("--check");
    std::vector<std::string> paths = args.positionals();
    if (paths.empty()) throw app::UsageError{"no PATH given"};
    std::vector<std::string> files = app::expandPaths(paths, io::isKageFile);
    bool failed = false;
    for (const std::string& file : files) {
        std::string error;
        auto text = io::readTextFile(file, io::XmlLimits{}.maxBytes, &error);
        if (!text) {
            std::cerr << file << ": error: " << error << "\n";
            failed = true;
            continue;
        }
        core::Diagnostics diagnostics;
        auto document = io::parseXml(*text, file, diagnostics);
        if (!document) {
            std::cerr << diagnostics.toString();
            failed = true;
            continue;
        }
        std::string canonical = io::writeXml(*document);
        if (canonical == *text) continue;
        if (check) {
            std::cout << file << "\n";
            failed = true;
        } else if (!io::writeFileAtomically(file, canonical, &error)) {
            std::cerr << file << ": error: " << error << "\n";
            failed = true;
        }
    }
    return failed ? app::kExitBadInput : app::kExitOk;
}

} // namespace

KAGE_COMMAND({"format", "rewrite files canonically (--check: only report)", kUsage, run});
