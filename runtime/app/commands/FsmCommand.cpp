#include "runtime/ai/SenseTrace.h"
#include "runtime/ai/TableSet.h"
#include "runtime/app/Command.h"
#include "runtime/core/Text.h"

#include <iostream>
#include <map>
#include <sstream>

namespace kage::app {

namespace {

const char* kFsmUsage =
    "usage: kage fsm SSMAP.xml --senses TRACE.csv [--default STATE] [--table NAME=FILE]... "
    "[--format csv|jsonl]\n"
    "\n"
    "Runs a behaviour table against a sense trace: the designer's unit test for a table. The "
    "agent\n"
    "thinks exactly as it does in a level (docs/behaviour.md, \"Semantics\").\n"
    "\n"
    "  --senses TRACE.csv  header: sense names; each row: 0 or 1 per sense for one think tick\n"
    "                      (the first row is tick 1; senses not in the header are false)\n"
    "  --default STATE     the agent's default state (else the table's first `defaults` entry)\n"
    "  --table NAME=FILE   the file of a table that a switch names (else the .ssmap files beside "
    "SSMAP)\n"
    "  --format csv        `tick,state`: the state after each tick (the default)\n"
    "  --format jsonl      one {\"tick\",\"from\",\"to\",\"table\",\"entry\",\"sense\"} object per "
    "transition\n"
    "\n"
    "Exit status: 0 success, 1 bad table or trace (file:line:col: error: ... on stderr), 2 bad "
    "usage.\n";

void printDiagnostics(const core::Diagnostics& diagnostics) {
    for (const core::Diagnostic& d : diagnostics.items())
        std::cerr << d.toString() << "\n";
}

int runFsm(Arguments& args) {
    auto senses = args.value("--senses");
    auto defaultName = args.value("--default");
    auto format = args.value("--format");
    std::vector<std::string> tableOptions = args.values("--table");
    std::vector<std::string> files = args.positionals();
    if (files.size() != 1)
        throw UsageError{files.empty() ? "missing SSMAP file" : "expected one SSMAP file"};
    if (!senses) throw UsageError{"missing --senses TRACE.csv"};
    ai::TraceFormat traceFormat = ai::TraceFormat::Csv;
    if (format) {
        if (*format == "jsonl")
            traceFormat = ai::TraceFormat::Jsonl;
        else if (*format != "csv")
            throw UsageError{"--format is csv or jsonl, not `" + *format + "`" +
                             core::didYouMean(*format, {"csv", "jsonl"})};
    }
    std::map<std::string, std::string> tableFiles;
    for (const std::string& option : tableOptions) {
        std::size_t equals = option.find('=');
        if (equals == 0 || equals == std::string::npos || equals + 1 == option.size())
            throw UsageError{"--table takes NAME=FILE, not `" + option + "`"};
        tableFiles[option.substr(0, equals)] = option.substr(equals + 1);
    }
    const ai::Library& library = ai::Library::builtin();
    int defaultState = -1;
    if (defaultName) {
        defaultState = library.stateIndex(*defaultName);
        if (defaultState < 0 || *defaultName == ai::kStateGlobal) {
            std::vector<std::string> states;
            for (const ai::StateDesc& state : library.states())
                if (state.name != ai::kStateGlobal) states.push_back(state.name);
            throw UsageError{"--default: unknown state `" + *defaultName + "`" +
                             core::didYouMean(*defaultName, states)};
        }
    }

    core::Diagnostics diagnostics;
    ai::TableCatalog catalog(tableFiles);
    auto tables = ai::TableSet::compile(files[0], catalog, library, diagnostics);
    if (!tables) {
        printDiagnostics(diagnostics);
        return kExitBadInput;
    }
    if (defaultState < 0) {
        defaultState = tables->table(0).startState;
        if (defaultState < 0) {
            printDiagnostics(diagnostics);
            throw UsageError{
                files[0] + " declares no `defaults`: give the agent's state with --default STATE"};
        }
    }
    auto trace = ai::readSenseTraceFile(*senses, library, diagnostics);
    printDiagnostics(diagnostics);
    if (!trace) return kExitBadInput;
    std::ostringstream out;
    ai::runTrace(*tables, defaultState, *trace, traceFormat, out);
    std::cout << out.str();
    std::cout.flush();
    return kExitOk;
}

} // namespace

KAGE_COMMAND({"fsm", "run a behaviour table (SSMap) against a sense trace", kFsmUsage, runFsm});

} // namespace kage::app
