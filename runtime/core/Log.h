#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace kage::core {

enum class LogLevel { Debug = 0, Info = 1, Warning = 2, Error = 3, Off = 4 };

const char* logLevelName(LogLevel level);

struct LogRecord {
    LogLevel level = LogLevel::Info;
    std::string channel; // "io", "ai", "scene", ...
    std::string message;
};

/** Where log records go. The console and file sinks live here; the studio adds its own. */
class LogSink {
public:
    virtual ~LogSink() = default;
    virtual void write(const LogRecord& record) = 0;
};

/** Writes "level [channel] message" lines to stderr. */
class ConsoleSink : public LogSink {
public:
    void write(const LogRecord& record) override;
};

/** Appends lines to a file, flushing each so a crash loses nothing. */
class FileSink : public LogSink {
public:
    explicit FileSink(const std::string& path);
    ~FileSink() override;
    bool isOpen() const { return m_file != nullptr; }
    void write(const LogRecord& record) override;

private:
    std::FILE* m_file = nullptr;
};

/** Calls a function for every record (tests, the studio's log dock). */
class CallbackSink : public LogSink {
public:
    explicit CallbackSink(std::function<void(const LogRecord&)> callback)
        : m_callback(std::move(callback)) {}
    void write(const LogRecord& record) override { m_callback(record); }

private:
    std::function<void(const LogRecord&)> m_callback;
};

/**
 * The process-wide logger: records at or above the level go to every sink.
 * \code
 * kage::core::log(LogLevel::Warning, "io", "texture missing: " + name);
 * \endcode
 */
class Logger {
public:
    static Logger& instance();

    void setLevel(LogLevel level) { m_level = level; }
    LogLevel level() const { return m_level; }
    void addSink(std::shared_ptr<LogSink> sink);
    void removeSink(const std::shared_ptr<LogSink>& sink);
    void clearSinks();
    void write(LogLevel level, std::string_view channel, std::string_view message);

private:
    Logger();
    std::mutex m_mutex;
    LogLevel m_level = LogLevel::Warning;
    std::vector<std::shared_ptr<LogSink>> m_sinks;
};

inline void log(LogLevel level, std::string_view channel, std::string_view message) {
    Logger::instance().write(level, channel, message);
}

} // namespace kage::core
