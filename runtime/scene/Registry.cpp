#include "runtime/scene/Registry.h"

#include "runtime/core/Text.h"
#include "runtime/scene/Entity.h"

#include <cmath>

namespace kage::scene {

using core::PropertyKind;
using core::PropertyValue;

// ---- ComponentType ----------------------------------------------------------------------------

const PropertyDesc* ComponentType::property(std::string_view propertyName) const {
    for (const PropertyDesc& p : properties)
        if (p.name == propertyName) return &p;
    return nullptr;
}

int ComponentType::propertyIndex(std::string_view propertyName) const {
    for (std::size_t i = 0; i < properties.size(); ++i)
        if (properties[i].name == propertyName) return int(i);
    return -1;
}

const CommandDesc* ComponentType::command(std::string_view commandName) const {
    for (const CommandDesc& c : commands)
        if (c.name == commandName) return &c;
    return nullptr;
}

std::vector<std::string> ComponentType::propertyNames() const {
    std::vector<std::string> names;
    for (const PropertyDesc& p : properties)
        names.push_back(p.name);
    return names;
}

std::vector<std::string> ComponentType::commandNames() const {
    std::vector<std::string> names;
    for (const CommandDesc& c : commands)
        names.push_back(c.name);
    return names;
}

// ---- property types ---------------------------------------------------------------------------

namespace {

PropertyType builtin(const char* name, PropertyKind kind, const char* doc) {
    PropertyType type;
    type.name = name;
    type.kind = kind;
    type.doc = doc;
    type.parse = [kind](std::string_view text, std::string* error) {
        return core::parseValue(kind, text, error);
    };
    type.format = [](const PropertyValue& value) { return core::formatValue(value); };
    return type;
}

/** Each number of a value, for range checks. */
std::vector<double> numbersOf(const PropertyValue& value) {
    if (auto* i = std::get_if<long long>(&value)) return {double(*i)};
    if (auto* d = std::get_if<double>(&value)) return {*d};
    if (auto* v = std::get_if<glm::vec2>(&value)) return {v->x, v->y};
    if (auto* v = std::get_if<glm::vec3>(&value)) return {v->x, v->y, v->z};
    if (auto* v = std::get_if<glm::vec4>(&value)) return {v->x, v->y, v->z, v->w};
    return {};
}

} // namespace

PropertyTypeRegistry::PropertyTypeRegistry() {
    add(builtin("bool", PropertyKind::Bool, "true or false"));
    add(builtin("int", PropertyKind::Int, "a whole number"));
    add(builtin("float", PropertyKind::Float, "a number"));
    add(builtin("string", PropertyKind::String, "text"));
    add(builtin("vec2", PropertyKind::Vec2, "two numbers: x y"));
    add(builtin("vec3", PropertyKind::Vec3, "three numbers: x y z"));
    add(builtin("vec4", PropertyKind::Vec4, "four numbers: x y z w"));
    add(builtin("quat", PropertyKind::Quat, "a rotation as a quaternion: w x y z"));
    add(builtin("colour", PropertyKind::Colour, "linear RGBA: r g b a (or #rrggbb)"));
    add(builtin("enum", PropertyKind::Enum, "one of a fixed list of names"));
    add(builtin("asset", PropertyKind::AssetPath, "a file in a package: Package/dir/file"));
    add(builtin("reference", PropertyKind::Reference,
                "a component: @Entity.Component or @this.Component"));
}

void PropertyTypeRegistry::add(PropertyType type) {
    std::string name = type.name;
    m_types[name] = std::move(type);
}

const PropertyType* PropertyTypeRegistry::find(std::string_view name) const {
    auto it = m_types.find(name);
    return it == m_types.end() ? nullptr : &it->second;
}

std::vector<std::string> PropertyTypeRegistry::names() const {
    std::vector<std::string> names;
    for (const auto& [name, type] : m_types)
        names.push_back(name);
    return names;
}

std::optional<PropertyValue> PropertyTypeRegistry::parse(std::string_view typeName,
                                                         std::string_view text, std::string* error,
                                                         const PropertyDesc* desc) const {
    const PropertyType* type = find(typeName);
    if (!type) {
        if (error)
            *error = "unknown property type `" + std::string(typeName) + "`" +
                     core::didYouMean(typeName, names());
        return std::nullopt;
    }
    auto value = type->parse(text, error);
    if (!value) return std::nullopt;
    if (auto* custom = std::get_if<core::CustomValue>(&*value)) custom->type = type->name;
    if (desc) {
        if (type->kind == PropertyKind::Enum && !desc->enumValues.empty()) {
            const std::string& name = std::get<core::EnumValue>(*value).name;
            bool known = false;
            for (const std::string& allowed : desc->enumValues)
                known = known || allowed == name;
            if (!known) {
                if (error) {
                    std::string list;
                    for (const std::string& allowed : desc->enumValues)
                        list += (list.empty() ? "" : ", ") + allowed;
                    *error = "`" + name + "` is not one of " + list +
                             core::didYouMean(name, desc->enumValues);
                }
                return std::nullopt;
            }
        }
        for (double number : numbersOf(*value)) {
            if (std::isnan(number) || std::isinf(number)) {
                if (error) *error = "`" + std::string(text) + "` is not a finite number";
                return std::nullopt;
            }
            if ((desc->min && number < *desc->min) || (desc->max && number > *desc->max)) {
                if (error)
                    *error = "`" + std::string(core::trim(text)) + "` is outside the range " +
                             core::formatNumber(desc->min.value_or(-INFINITY)) + " to " +
                             core::formatNumber(desc->max.value_or(INFINITY));
                return std::nullopt;
            }
        }
    }
    return value;
}

std::string PropertyTypeRegistry::format(std::string_view typeName,
                                         const PropertyValue& value) const {
    const PropertyType* type = find(typeName);
    return type ? type->format(value) : core::formatValue(value);
}

// ---- component types --------------------------------------------------------------------------

void ComponentTypeRegistry::add(ComponentType type) {
    if (m_types.count(type.name))
        throw core::Error("component type `" + type.name + "` is registered twice (by module `" +
                          m_types[type.name]->module + "` and `" + type.module + "`)");
    auto owned = std::make_unique<ComponentType>(std::move(type));
    m_order.push_back(owned.get());
    std::string name = owned->name;
    m_types.emplace(name, std::move(owned));
}

const ComponentType* ComponentTypeRegistry::find(std::string_view name) const {
    auto it = m_types.find(name);
    return it == m_types.end() ? nullptr : it->second.get();
}

std::vector<std::string> ComponentTypeRegistry::names() const {
    std::vector<std::string> names;
    for (const ComponentType* t : m_order)
        names.push_back(t->name);
    return names;
}

ComponentTypeBuilder Registries::component(std::string name, std::string doc) {
    return ComponentTypeBuilder(*this, std::move(name), std::move(doc));
}

ComponentTypeBuilder::ComponentTypeBuilder(Registries& registries, std::string name,
                                           std::string doc)
    : m_registries(registries) {
    m_type.name = std::move(name);
    m_type.doc = std::move(doc);
    m_type.module = registries.modules.empty() ? "core" : registries.modules.back();
}

ComponentTypeBuilder& ComponentTypeBuilder::module(std::string moduleName) {
    m_type.module = std::move(moduleName);
    return *this;
}

ComponentTypeBuilder& ComponentTypeBuilder::property(std::string name, std::string type,
                                                     std::string_view defaultText,
                                                     std::string doc) {
    PropertyDesc desc;
    desc.name = std::move(name);
    desc.type = std::move(type);
    desc.doc = std::move(doc);
    m_type.properties.push_back(std::move(desc));
    m_defaultTexts.emplace_back(defaultText);
    return *this;
}

ComponentTypeBuilder& ComponentTypeBuilder::range(double min, double max) {
    if (m_type.properties.empty())
        throw core::Error("range() before any property of `" + m_type.name + "`");
    m_type.properties.back().min = min;
    m_type.properties.back().max = max;
    return *this;
}

ComponentTypeBuilder& ComponentTypeBuilder::values(std::vector<std::string> names) {
    if (m_type.properties.empty())
        throw core::Error("values() before any property of `" + m_type.name + "`");
    m_type.properties.back().enumValues = std::move(names);
    return *this;
}

ComponentTypeBuilder& ComponentTypeBuilder::holdsCommands() {
    if (m_type.properties.empty())
        throw core::Error("holdsCommands() before any property of `" + m_type.name + "`");
    m_type.properties.back().holdsCommands = true;
    return *this;
}

ComponentTypeBuilder& ComponentTypeBuilder::command(
    std::string name, std::vector<CommandArg> args, std::string doc,
    std::function<CommandResult(Component&, const std::vector<core::PropertyValue>&)> run) {
    m_type.commands.push_back({std::move(name), std::move(args), std::move(doc), std::move(run)});
    return *this;
}

ComponentTypeBuilder&
ComponentTypeBuilder::create(std::function<std::unique_ptr<Component>()> factory) {
    m_type.create = std::move(factory);
    return *this;
}

ComponentTypeBuilder& ComponentTypeBuilder::serialization(
    std::function<void(Component&, const io::XmlElement&, core::Diagnostics&)> load,
    std::function<void(const Component&, io::XmlElement&)> save) {
    m_type.load = std::move(load);
    m_type.save = std::move(save);
    return *this;
}

void ComponentTypeBuilder::addBinding(
    std::function<void(Component&, const core::PropertyValue&)> store,
    std::function<bool(const Component&)> accepts) {
    m_type.properties.back().store = std::move(store);
    m_bindingChecks.push_back(std::move(accepts));
}

void ComponentTypeBuilder::done() {
    if (!m_bindingChecks.empty()) {
        // Bindings cast the component to their class: the factory must make that class.
        std::unique_ptr<Component> probe = m_type.create ? m_type.create() : nullptr;
        for (const auto& accepts : m_bindingChecks)
            if (!probe || !accepts(*probe))
                throw core::Error("component type `" + m_type.name +
                                  "` binds a property to a member of a class its instances() "
                                  "does not make");
    }
    for (std::size_t i = 0; i < m_type.properties.size(); ++i) {
        PropertyDesc& desc = m_type.properties[i];
        std::string error;
        auto value = m_registries.propertyTypes.parse(desc.type, m_defaultTexts[i], &error, &desc);
        if (!value)
            throw core::Error("default of `" + m_type.name + "." + desc.name + "`: " + error);
        desc.defaultValue = std::move(*value);
        if (desc.holdsCommands && !std::holds_alternative<std::string>(desc.defaultValue))
            throw core::Error("`" + m_type.name + "." + desc.name +
                              "` holds commands but is not a string");
    }
    for (const CommandDesc& command : m_type.commands) {
        for (const CommandArg& arg : command.args) {
            if (!m_registries.propertyTypes.find(arg.type))
                throw core::Error("command `" + m_type.name + "." + command.name +
                                  "`: unknown argument type `" + arg.type + "`");
        }
    }
    m_registries.componentTypes.add(std::move(m_type));
}

} // namespace kage::scene
