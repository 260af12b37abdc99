#include "runtime/app/Command.h"

#include <algorithm>
#include <filesystem>

namespace kage::app {

std::vector<CommandInfo>& commandRegistry() {
    static std::vector<CommandInfo> commands;
    return commands;
}

bool Arguments::helpRequested() const {
    return std::find_if(m_words.begin(), m_words.end(), [](const std::string& w) {
               return w == "--help" || w == "-h";
           }) != m_words.end();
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

std::vector<std::string> expandPaths(const std::vector<std::string>& paths,
                                     const std::function<bool(const std::string&)>& accept) {
    namespace fs = std::filesystem;
    std::vector<std::string> files;
    for (const std::string& path : paths) {
        std::error_code ec;
        if (!fs::is_directory(path, ec)) {
            files.push_back(path);
            continue;
        }
        std::vector<std::string> found;
        for (auto it = fs::recursive_directory_iterator(path, ec);
             !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
            if (it->is_regular_file(ec) && accept(it->path().string()))
                found.push_back(it->path().string());
        std::sort(found.begin(), found.end());
        files.insert(files.end(), found.begin(), found.end());
    }
    return files;
}

} // namespace kage::app
