#include "runtime/ai/SenseTrace.h"

#include "runtime/core/Text.h"
#include "runtime/io/File.h"

#include <set>

namespace kage::ai {

namespace {

/** A field of a CSV line with its 1-based column. */
struct Field {
    std::string_view text;
    int column = 1;
};

std::vector<Field> splitFields(std::string_view line) {
    std::vector<Field> fields;
    std::size_t start = 0;
    while (true) {
        std::size_t comma = line.find(',', start);
        std::string_view raw = line.substr(
            start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        // Spaces around a field are layout, not part of the value.
        std::size_t lead = 0;
        while (lead < raw.size() && (raw[lead] == ' ' || raw[lead] == '\t'))
            ++lead;
        fields.push_back({core::trim(raw), int(start + lead) + 1});
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return fields;
}

std::string shown(std::string_view text) {
    std::string out;
    for (char c : text.substr(0, 40))
        out += (unsigned char)c < 0x20 ? '?' : c;
    return out;
}

} // namespace

std::optional<SenseTrace> readSenseTrace(std::string_view text, const std::string& path,
                                         const Library& library, core::Diagnostics& diagnostics) {
    SenseTrace trace;
    trace.path = path;
    trace.slotCount = int(library.senses().size()) + 1;
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    const int errorsBefore = diagnostics.errorCount();
    std::vector<int> slots; // column -> sense slot
    bool haveHeader = false;
    int lineNumber = 0;
    std::size_t position = 0;
    while (position <= text.size()) {
        std::size_t newline = text.find('\n', position);
        std::string_view line =
            text.substr(position, newline == std::string_view::npos ? std::string_view::npos
                                                                    : newline - position);
        position = newline == std::string_view::npos ? text.size() + 1 : newline + 1;
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (core::trim(line).empty()) continue;
        if (diagnostics.errorCount() - errorsBefore >= 20) break; // enough to act on
        std::vector<Field> fields = splitFields(line);
        if (!haveHeader) {
            haveHeader = true;
            std::set<std::string_view> seen;
            std::vector<std::string> names = library.senseNames();
            for (const Field& field : fields) {
                core::SourceLocation where{path, lineNumber, field.column};
                int index = library.senseIndex(field.text);
                if (field.text.empty()) {
                    diagnostics.error(where, "empty sense name in the header");
                } else if (field.text == kSenseDefault) {
                    diagnostics.error(where,
                                      "`Default` is always true; it has no column in a trace");
                } else if (field.text.substr(0, kNegationPrefix.size()) == kNegationPrefix &&
                           library.senseIndex(field.text.substr(kNegationPrefix.size())) >= 0) {
                    diagnostics.error(
                        where, "a trace gives senses, not their negations: use `" +
                                   std::string(field.text.substr(kNegationPrefix.size())) + "`");
                } else if (index < 0) {
                    diagnostics.error(where, "unknown sense `" + shown(field.text) + "`" +
                                                 core::didYouMean(field.text, names));
                } else if (!seen.insert(field.text).second) {
                    diagnostics.error(where,
                                      "sense `" + std::string(field.text) + "` has two columns");
                }
                slots.push_back(index + 1);
                trace.columns.emplace_back(field.text);
            }
            continue;
        }
        if (fields.size() != slots.size()) {
            int column =
                fields.size() > slots.size() ? fields[slots.size()].column : int(line.size()) + 1;
            diagnostics.error({path, lineNumber, column},
                              "this row has " + std::to_string(fields.size()) +
                                  " values; the header names " + std::to_string(slots.size()) +
                                  " senses");
            continue;
        }
        std::vector<std::uint8_t> values(std::size_t(trace.slotCount), 0);
        values[0] = 1;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            const Field& field = fields[i];
            if (field.text == "0" || field.text == "1") {
                if (slots[i] > 0) values[std::size_t(slots[i])] = field.text == "1";
            } else {
                diagnostics.error({path, lineNumber, field.column},
                                  "`" + shown(field.text) + "` for `" + trace.columns[i] +
                                      "`: a sense is 0 or 1");
            }
        }
        trace.ticks.push_back(std::move(values));
    }
    if (!haveHeader)
        diagnostics.error({path, 1, 1}, "the trace is empty: its first line names the senses");
    if (diagnostics.errorCount() > errorsBefore) return std::nullopt;
    return trace;
}

std::optional<SenseTrace> readSenseTraceFile(const std::string& path, const Library& library,
                                             core::Diagnostics& diagnostics) {
    auto text = io::readTextFile(path, 256u * 1024u * 1024u, diagnostics);
    if (!text) return std::nullopt;
    return readSenseTrace(*text, path, library, diagnostics);
}

namespace {

/** Writes each transition of a tick as one JSON line. */
class JsonTransitions : public StateHooks {
public:
    JsonTransitions(const TableSet& tables, std::ostream& out) : m_tables(tables), m_out(out) {}
    int tick = 0;

    void transition(const Transition& t) override {
        std::string entry =
            t.entryState < 0 ? std::string(kStateGlobal) : m_tables.stateName(t.entryState);
        m_out << "{\"tick\":" << tick
              << ",\"from\":" << core::jsonQuote(m_tables.stateName(t.fromState))
              << ",\"to\":" << core::jsonQuote(m_tables.stateName(t.toState))
              << ",\"table\":" << core::jsonQuote(m_tables.table(t.toTable).name)
              << ",\"entry\":" << core::jsonQuote(entry)
              << ",\"sense\":" << core::jsonQuote(m_tables.senseText(*t.pair)) << "}\n";
    }

private:
    const TableSet& m_tables;
    std::ostream& m_out;
};

} // namespace

void runTrace(const TableSet& tables, int defaultState, const SenseTrace& trace, TraceFormat format,
              std::ostream& out) {
    StateMachine machine(tables, 0, defaultState, tables.library().stateIndex(kStateGlobal));
    JsonTransitions json(tables, out);
    StateHooks* hooks = format == TraceFormat::Jsonl ? &json : nullptr;
    machine.start(hooks);
    if (format == TraceFormat::Csv) out << "tick,state\n";
    for (std::size_t i = 0; i < trace.ticks.size(); ++i) {
        const std::uint8_t* values = trace.ticks[i].data();
        json.tick = int(i) + 1;
        machine.think([values](int slot) { return values[slot] != 0; }, hooks);
        if (format == TraceFormat::Csv)
            out << (i + 1) << ',' << tables.stateName(machine.currentState()) << '\n';
    }
}

} // namespace kage::ai
