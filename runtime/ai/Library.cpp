#include "runtime/ai/Library.h"

namespace kage::ai {

namespace {

template <class Desc> int addOrReplace(std::vector<Desc>& items, Desc item) {
    for (std::size_t i = 0; i < items.size(); ++i)
        if (items[i].name == item.name) {
            items[i] = std::move(item);
            return int(i);
        }
    items.push_back(std::move(item));
    return int(items.size()) - 1;
}

template <class Desc> int indexOf(const std::vector<Desc>& items, std::string_view name) {
    for (std::size_t i = 0; i < items.size(); ++i)
        if (items[i].name == name) return int(i);
    return -1;
}

} // namespace

int Library::addSense(SenseDesc sense) {
    return addOrReplace(m_senses, std::move(sense));
}
int Library::addState(StateDesc state) {
    return addOrReplace(m_states, std::move(state));
}
int Library::senseIndex(std::string_view name) const {
    return indexOf(m_senses, name);
}
int Library::stateIndex(std::string_view name) const {
    return indexOf(m_states, name);
}

std::vector<std::string> Library::senseNames() const {
    std::vector<std::string> names;
    for (const SenseDesc& sense : m_senses)
        names.push_back(sense.name);
    return names;
}

std::vector<std::string> Library::stateNames() const {
    std::vector<std::string> names;
    for (const StateDesc& state : m_states)
        names.push_back(state.name);
    return names;
}

const Library& Library::builtin() {
    static const Library library = [] {
        Library built;
        registerBuiltinLibrary(built);
        return built;
    }();
    return library;
}

} // namespace kage::ai
