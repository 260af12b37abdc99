#include "runtime/core/Log.h"

#include <algorithm>
#include <cstdio>

namespace kage::core {

const char* logLevelName(LogLevel level) {
    switch (level) {
    case LogLevel::Debug:
        return "debug";
    case LogLevel::Info:
        return "info";
    case LogLevel::Warning:
        return "warning";
    case LogLevel::Error:
        return "error";
    case LogLevel::Off:
        return "off";
    }
    return "info";
}

static std::string formatRecord(const LogRecord& record) {
    return std::string(logLevelName(record.level)) + " [" + record.channel + "] " + record.message +
           "\n";
}

void ConsoleSink::write(const LogRecord& record) {
    std::string line = formatRecord(record);
    std::fwrite(line.data(), 1, line.size(), stderr);
}

FileSink::FileSink(const std::string& path) : m_file(std::fopen(path.c_str(), "a")) {}

FileSink::~FileSink() {
    if (m_file) std::fclose(m_file);
}

void FileSink::write(const LogRecord& record) {
    if (!m_file) return;
    std::string line = formatRecord(record);
    std::fwrite(line.data(), 1, line.size(), m_file);
    std::fflush(m_file);
}

Logger::Logger() {
    m_sinks.push_back(std::make_shared<ConsoleSink>());
}

Logger& Logger::instance() {
    static Logger logger;
    return logger;
}

void Logger::addSink(std::shared_ptr<LogSink> sink) {
    std::lock_guard lock(m_mutex);
    m_sinks.push_back(std::move(sink));
}

void Logger::removeSink(const std::shared_ptr<LogSink>& sink) {
    std::lock_guard lock(m_mutex);
    m_sinks.erase(std::remove(m_sinks.begin(), m_sinks.end(), sink), m_sinks.end());
}

void Logger::clearSinks() {
    std::lock_guard lock(m_mutex);
    m_sinks.clear();
}

void Logger::write(LogLevel level, std::string_view channel, std::string_view message) {
    if (level < m_level || level == LogLevel::Off) return;
    LogRecord record{level, std::string(channel), std::string(message)};
    std::lock_guard lock(m_mutex);
    for (const auto& sink : m_sinks)
        sink->write(record);
}

} // namespace kage::core
