#include "runtime/scene/Entity.h"

#include "runtime/core/Text.h"

namespace kage::scene {

const core::PropertyValue& Component::get(std::string_view property) const {
    int index = m_type->propertyIndex(property);
    if (index < 0)
        throw core::Error("component `" + m_name + "` (" + m_type->name + ") has no property `" +
                          std::string(property) + "`" +
                          core::didYouMean(property, m_type->propertyNames()));
    return m_values[std::size_t(index)];
}

void Component::set(std::string_view property, core::PropertyValue value) {
    int index = m_type->propertyIndex(property);
    if (index < 0)
        throw core::Error("component `" + m_name + "` (" + m_type->name + ") has no property `" +
                          std::string(property) + "`" +
                          core::didYouMean(property, m_type->propertyNames()));
    set(index, std::move(value));
}

void Component::set(int index, core::PropertyValue value) {
    core::PropertyValue& slot = m_values.at(std::size_t(index));
    if (slot.index() != value.index())
        throw core::Error("`" + m_name + "." + m_type->properties[std::size_t(index)].name +
                          "` takes a " + core::kindName(core::kindOf(slot)) + ", not a " +
                          core::kindName(core::kindOf(value)));
    slot = std::move(value);
    if (const auto& store = m_type->properties[std::size_t(index)].store) store(*this, slot);
    onPropertyChanged(index);
}

Component* Entity::component(std::string_view componentName) const {
    for (const auto& c : m_components)
        if (c->name() == componentName) return c.get();
    return nullptr;
}

Component* Entity::componentOfType(std::string_view typeName) const {
    for (const auto& c : m_components)
        if (c->type().name == typeName) return c.get();
    return nullptr;
}

std::vector<std::string> Entity::componentNames() const {
    std::vector<std::string> names;
    for (const auto& c : m_components)
        names.push_back(c->name());
    return names;
}

} // namespace kage::scene
