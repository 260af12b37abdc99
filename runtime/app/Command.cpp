#include "runtime/app/Command.h"

#include <algorithm>

namespace kage::app {

std::vector<CommandInfo>& commandRegistry() {
    static std::vector<CommandInfo> commands;
    return commands;
}

bool Arguments::helpRequested() const {
    return std::find_if(m_words.begin(), m_words.end(),
                        [](const std::string& w) { return w == "--help" || w == "-h"; }) != m_words.end();
}

bool Arguments::flag(const std::string& name) {
    auto it = std::find(m_words.begin(), m_words.end(), name);
    if (it == m_words.end()) return false;
    m_words.erase(it);
    return true;
}

std::optional<std::string> Arguments::value(const std::string& name) {
    std::optional<std::string> result;
    for (std::size_t i = 0; i < m_words.size();) {
        if (m_words[i] == name) {
            if (i + 1 >= m_words.size()) throw UsageError{name + " needs a value"};
            result = m_words[i + 1];
            m_words.erase(m_words.begin() + long(i), m_words.begin() + long(i) + 2);
        } else if (m_words[i].rfind(name + "=", 0) == 0) {
            result = m_words[i].substr(name.size() + 1);
            m_words.erase(m_words.begin() + long(i));
        } else {
            ++i;
        }
    }
    return result;
}

std::vector<std::string> Arguments::values(const std::string& name) {
    std::vector<std::string> result;
    for (std::size_t i = 0; i < m_words.size();) {
        if (m_words[i] == name) {
            if (i + 1 >= m_words.size()) throw UsageError{name + " needs a value"};
            result.push_back(m_words[i + 1]);
            m_words.erase(m_words.begin() + long(i), m_words.begin() + long(i) + 2);
        } else if (m_words[i].rfind(name + "=", 0) == 0) {
            result.push_back(m_words[i].substr(name.size() + 1));
            m_words.erase(m_words.begin() + long(i));
        } else {
            ++i;
        }
    }
    return result;
}

std::vector<std::string> Arguments::positionals() {
    for (const std::string& w : m_words) {
        if (w.size() > 1 && w[0] == '-' && w != "-") throw UsageError{"unknown option " + w};
    }
    return m_words;
}

} // namespace kage::app
