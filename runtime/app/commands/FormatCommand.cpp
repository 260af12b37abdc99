// kage format [--check] PATH… — rewrite files in their canonical form.

#include "runtime/app/Command.h"
#include "runtime/io/File.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/Xml.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

using namespace kage;

namespace {

const char* kUsage = R"(usage: kage format [--check] PATH...

Rewrites Kage XML files (.kproject .kpackage .kscene .ktemplate .ssmap .kmaterial .kinputmap
.kinput; folders are searched recursively) in their canonical form: an XML declaration, four-space indentation,
one element per line, attributes in their written order, empty elements self-closed, LF line
endings and a final newline. Comments and processing instructions are kept, before and after
the root element. Saving an unchanged file from the studio gives the same bytes, so diffs show
only real edits.

A symbolic link is followed: the file it points to is rewritten in place and the link stays.
A file whose canonical form would be larger than the 16 MiB every Kage command reads is refused
and left as it is. Each file is replaced atomically (a temporary file beside it, then a rename);
temporary files that an earlier, killed run left in a folder it writes to are removed first,
but only those whose process is gone.

  --check   change nothing; print each file that is not canonical and exit 1 if any

A file that cannot be parsed is reported as file:line:col: error: message and gives exit 1.
)";

/** "22.4 MiB" or "16 MiB": a size as a designer reads it. */
std::string mebibytes(std::size_t bytes) {
    constexpr std::size_t kMiB = 1024 * 1024;
    if (bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / double(kMiB));
    return text;
}

/** Where a rewrite of `file` happens: the folder of the file a link points to. */
std::string writeFolderOf(const std::string& file) {
    std::filesystem::path target(io::resolveLinks(file).value_or(file));
    return target.has_parent_path() ? target.parent_path().string() : std::string(".");
}

int run(app::Arguments& args) {
    bool check = args.flag("--check");
    std::vector<std::string> paths = args.positionals();
    if (paths.empty()) throw app::UsageError{"no PATH given"};
    std::vector<std::string> files = app::expandPaths(paths, io::isKageFile);
    const std::size_t maxBytes = io::XmlLimits{}.maxBytes;
    bool failed = false;
    std::set<std::string> cleanedFolders;
    for (const std::string& file : files) {
        // A killed earlier run (or studio) may have left temporary files where this one writes.
        if (std::string folder = writeFolderOf(file);
            !check && cleanedFolders.insert(folder).second)
            io::removeStaleTemporaryFiles(folder);
        std::string error;
        auto text = io::readTextFile(file, maxBytes, &error);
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
        if (canonical.size() > maxBytes) {
            // Written, it could never be read again (by this command or any other).
            diagnostics.error({file, 1, 1},
                              "the canonical form would be " + mebibytes(canonical.size()) +
                                  ", over the " + mebibytes(maxBytes) +
                                  " limit every Kage command reads; the file is left as it is "
                                  "(split it, e.g. move entities into templates)");
            std::cerr << diagnostics.toString();
            failed = true;
            continue;
        }
        if (check) {
            std::cout << file << "\n";
            failed = true;
            continue;
        }
        if (!io::writeFileAtomically(file, canonical, &error)) {
            std::cerr << file << ": error: " << error << "\n";
            failed = true;
        }
    }
    return failed ? app::kExitBadInput : app::kExitOk;
}

} // namespace

KAGE_COMMAND({"format", "rewrite files canonically (--check: only report)", kUsage, run});
