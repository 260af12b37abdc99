#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace kage::core {

/** Where in a source file something was found. Line and column are 1-based; 0 means unknown. */
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;

    /** "file:line:col", with the unknown parts left out ("file", "file:12"). */
    std::string toString() const;
};

enum class Severity { Note, Warning, Error };

const char* severityName(Severity severity);

/** One finding about an input: what a designer reads as `file:line:col: error: message`. */
struct Diagnostic {
    Severity severity = Severity::Error;
    SourceLocation location;
    std::string message;

    std::string toString() const;
};

/**
 * An ordered list of findings. Loaders report into one of these instead of stopping at the
 * first problem, so `kage validate` can print everything wrong with a file in one run.
 */
class Diagnostics {
public:
    void error(SourceLocation where, std::string message);
    void warning(SourceLocation where, std::string message);
    void note(SourceLocation where, std::string message);
    void add(Diagnostic diagnostic);
    void append(const Diagnostics& other);

    bool hasErrors() const { return m_errorCount > 0; }
    int errorCount() const { return m_errorCount; }
    int warningCount() const { return m_warningCount; }
    bool empty() const { return m_items.empty(); }
    const std::vector<Diagnostic>& items() const { return m_items; }

    /** All findings, one per line. */
    std::string toString() const;

private:
    std::vector<Diagnostic> m_items;
    int m_errorCount = 0;
    int m_warningCount = 0;
};

/** An error that carries where it happened. what() is the full `file:line:col: error: message`. */
class Error : public std::runtime_error {
public:
    Error(SourceLocation where, const std::string& message);
    explicit Error(const std::string& message) : Error(SourceLocation{}, message) {}

    const SourceLocation& location() const { return m_location; }
    const std::string& message() const { return m_message; }
    Diagnostic diagnostic() const { return {Severity::Error, m_location, m_message}; }

private:
    SourceLocation m_location;
    std::string m_message;
};

} // namespace kage::core
