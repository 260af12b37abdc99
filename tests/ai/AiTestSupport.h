#pragma once

#include "runtime/ai/SenseTrace.h"
#include "runtime/ai/TableSet.h"
#include "runtime/ai/Validation.h"

#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>

namespace kage::ai::test {

/** A fresh folder under the temp dir for table files, removed at the end of the test. */
class TableFolder {
public:
    TableFolder() {
        std::random_device random;
        m_path = std::filesystem::temp_directory_path() /
                 ("kage-ai-test-" + std::to_string(random()) + std::to_string(random()));
        std::filesystem::create_directories(m_path);
    }
    ~TableFolder() {
        std::error_code ec;
        std::filesystem::remove_all(m_path, ec);
    }
    std::string write(const std::string& name, const std::string& text) const {
        std::string file = (m_path / name).string();
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }
    std::string path() const { return m_path.string(); }

private:
    std::filesystem::path m_path;
};

/** `<SSMap ...>body</SSMap>` with the XML declaration. */
inline std::string ssmap(const std::string& attributes, const std::string& body) {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<SSMap " + attributes + ">\n" + body +
           "</SSMap>\n";
}

/** Result of running a table over a trace like `kage fsm` does. */
struct RunResult {
    bool ok = false;
    std::string output;
    core::Diagnostics diagnostics;
};

inline RunResult runTable(const std::string& tablePath, const std::string& traceText,
                          TraceFormat format, const std::string& defaultState = "",
                          std::map<std::string, std::string> tableFiles = {}) {
    RunResult result;
    const Library& library = Library::builtin();
    TableCatalog catalog(std::move(tableFiles));
    auto tables = TableSet::compile(tablePath, catalog, library, result.diagnostics);
    if (!tables) return result;
    int state =
        defaultState.empty() ? tables->table(0).startState : library.stateIndex(defaultState);
    if (state < 0) return result;
    auto trace = readSenseTrace(traceText, "trace.csv", library, result.diagnostics);
    if (!trace) return result;
    std::ostringstream out;
    runTrace(*tables, state, *trace, format, out);
    result.ok = true;
    result.output = out.str();
    return result;
}

inline std::string sourceDir() {
    if (const char* root = std::getenv("KAGE_ROOT"); root && *root) return root;
    return KAGE_SOURCE_DIR;
}

} // namespace kage::ai::test
