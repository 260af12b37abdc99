#include "runtime/core/Error.h"

namespace kage::core {

std::string SourceLocation::toString() const {
    std::string text = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        text += ':' + std::to_string(line);
        if (column > 0) text += ':' + std::to_string(column);
    }
    return text;
}

const char* severityName(Severity severity) {
    switch (severity) {
    case Severity::Note:
        return "note";
    case Severity::Warning:
        return "warning";
    case Severity::Error:
        return "error";
    }
    return "error";
}

std::string Diagnostic::toString() const {
    return location.toString() + ": " + severityName(severity) + ": " + message;
}

void Diagnostics::add(Diagnostic diagnostic) {
    if (diagnostic.severity == Severity::Error) ++m_errorCount;
    if (diagnostic.severity == Severity::Warning) ++m_warningCount;
    m_items.push_back(std::move(diagnostic));
}

void Diagnostics::error(SourceLocation where, std::string message) {
    add({Severity::Error, std::move(where), std::move(message)});
}

void Diagnostics::warning(SourceLocation where, std::string message) {
    add({Severity::Warning, std::move(where), std::move(message)});
}

void Diagnostics::note(SourceLocation where, std::string message) {
    add({Severity::Note, std::move(where), std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
    for (const Diagnostic& d : other.items())
        add(d);
}

std::string Diagnostics::toString() const {
    std::string text;
    for (const Diagnostic& d : m_items)
        text += d.toString() + '\n';
    return text;
}

Error::Error(SourceLocation where, const std::string& message)
    : std::runtime_error(Diagnostic{Severity::Error, where, message}.toString()),
      m_location(std::move(where)), m_message(message) {}

} // namespace kage::core
