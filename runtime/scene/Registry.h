#pragma once

#include "runtime/core/Error.h"
#include "runtime/core/Property.h"

#include <any>
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <vector>

namespace kage::io {
struct XmlElement;
}

namespace kage::scene {

class Component;

/**
 * A property type: a name designers see ("float", "vec3", "colour", or a module's own such as
 * "angle") and how its values read and write. Built-in types wrap core::PropertyKind; a module
 * adds one by registering a PropertyType with its own parse and format (the thesis's 1.4.2).
 */
struct PropertyType {
    std::string name;
    core::PropertyKind kind = core::PropertyKind::Custom;
    std::string doc;
    /** Text → value; nullopt with a message when the text does not fit. */
    std::function<std::optional<core::PropertyValue>(std::string_view text, std::string* error)>
        parse;
    std::function<std::string(const core::PropertyValue&)> format;
};

/** One property of a component type: what the inspector shows and the console accepts. */
struct PropertyDesc {
    std::string name;
    std::string type; // a PropertyType name
    core::PropertyValue defaultValue;
    std::optional<double> min; // for numbers (and each vector component)
    std::optional<double> max;
    std::vector<std::string> enumValues; // for "enum"
    std::string doc;
    /** A string holding command lines (one per line, the language of scene::Console): checked
     *  against the scene before play (scene::checkSceneCommands). Set by holdsCommands(). */
    bool holdsCommands = false;
    /** Set by ComponentTypeBuilder::bind: copies a value of this property into the member of the
     *  component's class it is bound to. Called whenever the value changes (creation included). */
    std::function<void(Component&, const core::PropertyValue&)> store;
};

struct CommandArg {
    std::string name;
    std::string type; // a PropertyType name
};

/** What a command did: text to print, or an error. */
struct CommandResult {
    bool ok = true;
    std::string output;
    static CommandResult success(std::string output = {}) { return {true, std::move(output)}; }
    static CommandResult failure(std::string message) { return {false, std::move(message)}; }
};

/** A command of a component type (`Enemy12.Health.TakeDamage 2 10`). */
struct CommandDesc {
    std::string name;
    std::vector<CommandArg> args;
    std::string doc;
    std::function<CommandResult(Component&, const std::vector<core::PropertyValue>& args)> run;
};

/**
 * A component type: its properties and commands (which drive the studio's inspector and the
 * command console with no per-component code), how to create an instance, and optionally its
 * own loading and saving in place of the automatic property serialization (the thesis's 1.4.4).
 */
struct ComponentType {
    std::string name;
    std::string doc;
    std::string module; // the module that registered it
    std::vector<PropertyDesc> properties;
    std::vector<CommandDesc> commands;
    /** Creates an instance; when empty a plain Component holding the properties is made. */
    std::function<std::unique_ptr<Component>()> create;
    /** Custom loading of what a scene stores inside the component element besides <property>s. */
    std::function<void(Component&, const io::XmlElement& element, core::Diagnostics&)> load;
    /** Custom saving: writes the children that `load` reads. */
    std::function<void(const Component&, io::XmlElement& element)> save;

    const PropertyDesc* property(std::string_view propertyName) const;
    int propertyIndex(std::string_view propertyName) const;
    const CommandDesc* command(std::string_view commandName) const;
    std::vector<std::string> propertyNames() const;
    std::vector<std::string> commandNames() const;
};

class PropertyTypeRegistry {
public:
    PropertyTypeRegistry(); // with the built-in types
    void add(PropertyType type);
    const PropertyType* find(std::string_view name) const;
    std::vector<std::string> names() const;
    /** Parses text as a value of the named type; checks enum values and ranges of `desc` when
     * given. */
    std::optional<core::PropertyValue> parse(std::string_view typeName, std::string_view text,
                                             std::string* error,
                                             const PropertyDesc* desc = nullptr) const;
    std::string format(std::string_view typeName, const core::PropertyValue& value) const;

private:
    std::map<std::string, PropertyType, std::less<>> m_types;
};

class ComponentTypeBuilder;

class ComponentTypeRegistry {
public:
    /** Registers a type; a second type of the same name is an error (throws core::Error). */
    void add(ComponentType type);
    const ComponentType* find(std::string_view name) const;
    std::vector<std::string> names() const;
    const std::vector<const ComponentType*>& all() const { return m_order; }

private:
    std::map<std::string, std::unique_ptr<ComponentType>, std::less<>> m_types;
    std::vector<const ComponentType*> m_order;
};

/**
 * Everything modules register: property types, component types, and extension registries that
 * later layers own (the AI's senses and states live in one of those, keyed by its C++ type).
 */
class Registries {
public:
    PropertyTypeRegistry propertyTypes;
    ComponentTypeRegistry componentTypes;
    std::vector<std::string> modules; // names of the modules registered so far

    /** A registry owned by another layer, created on first use:
     * `registries.extension<ai::Library>()`. */
    template <class T> T& extension() {
        auto it = m_extensions.find(std::type_index(typeid(T)));
        if (it == m_extensions.end())
            it = m_extensions.emplace(std::type_index(typeid(T)), std::make_shared<T>()).first;
        return *std::static_pointer_cast<T>(it->second);
    }
    template <class T> const T* findExtension() const {
        auto it = m_extensions.find(std::type_index(typeid(T)));
        return it == m_extensions.end() ? nullptr : static_cast<const T*>(it->second.get());
    }

    /**
     * Starts a component type; finish with `.done()` to register it.
     * \code
     * registries.component("Health", "Hit points of a character.")
     *     .property("maxHealth", "float", "100", "Hit points when full.").range(0, 10000)
     *     .command("TakeDamage", {{"amount", "float"}}, "Removes hit points.", takeDamage)
     *     .done();
     * \endcode
     */
    ComponentTypeBuilder component(std::string name, std::string doc);

private:
    std::map<std::type_index, std::shared_ptr<void>> m_extensions;
};

/** Fluent registration of a component type; defaults are written as text in the type's syntax. */
class ComponentTypeBuilder {
public:
    ComponentTypeBuilder(Registries& registries, std::string name, std::string doc);
    ComponentTypeBuilder& module(std::string moduleName);
    ComponentTypeBuilder& property(std::string name, std::string type, std::string_view defaultText,
                                   std::string doc);
    /** Range of the last property. */
    ComponentTypeBuilder& range(double min, double max);
    /** Allowed names of the last (enum) property. */
    ComponentTypeBuilder& values(std::vector<std::string> names);
    /** Marks the last (string) property as holding command lines, so that validation resolves
     *  each line against the scene (a TriggerVolume's onEnter). */
    ComponentTypeBuilder& holdsCommands();
    ComponentTypeBuilder&
    command(std::string name, std::vector<CommandArg> args, std::string doc,
            std::function<CommandResult(Component&, const std::vector<core::PropertyValue>&)> run);
    ComponentTypeBuilder& create(std::function<std::unique_ptr<Component>()> factory);
    template <class T> ComponentTypeBuilder& instances() {
        return create([] { return std::unique_ptr<Component>(new T()); });
    }
    /**
     * Binds the last property to a data member of the component's class `C` (registered with
     * instances<C>()), so that typed code reads the member and each property is declared once,
     * next to the member it fills. The member always equals the property's value: it is written
     * when the component is made and on every later set(), before onPropertyChanged.
     * \code
     * r.component("Light", "A light source.")
     *     .instances<LightComponent>()
     *     .property("range", "float", "10", "Fade distance, metres.").bind(&LightComponent::range)
     *     .property("type", "enum", "point", "point or box.").values({"point", "box"})
     *     .bind(&LightComponent::type)   // an enum class in the order of values()
     *     .done();
     * \endcode
     * Members take the property's value type, or a float / int / std::string / enum where the
     * property is a float / int / enum (enum members are the index into values(), so declare the
     * enum in the same order). done() throws when `C` is not the class instances() makes.
     */
    template <class C, class M> ComponentTypeBuilder& bind(M C::*member) {
        return bindWith<C>([member](C& c) -> M& { return c.*member; });
    }
    /** Binds to a field of a struct member (`&Agent::m_tunables`, `&AgentProperties::sightRadius`):
     *  the struct is handed whole to the code that reads it. */
    template <class C, class S, class M> ComponentTypeBuilder& bind(S C::*outer, M S::*field) {
        return bindWith<C>([outer, field](C& c) -> M& { return (c.*outer).*field; });
    }
    /** Binds to a field of one element of an array member (`&MeshComponent::lods`, level 0,
     *  `&LodLevel::mesh`): numbered properties ("lod1Mesh", "lod2Mesh", …) fill one array. */
    template <class C, class S, std::size_t N, class M>
    ComponentTypeBuilder& bind(std::array<S, N> C::*array, std::size_t index, M S::*field) {
        if (index >= N)
            throw core::Error("bind() past the end of an array member of `" + m_type.name + "`");
        return bindWith<C>([array, index, field](C& c) -> M& { return (c.*array)[index].*field; });
    }
    ComponentTypeBuilder&
    serialization(std::function<void(Component&, const io::XmlElement&, core::Diagnostics&)> load,
                  std::function<void(const Component&, io::XmlElement&)> save);
    /** Registers the type (throws core::Error on a bad default or a duplicate name). */
    void done();

private:
    template <class C, class Access> ComponentTypeBuilder& bindWith(Access access);
    void addBinding(std::function<void(Component&, const core::PropertyValue&)> store,
                    std::function<bool(const Component&)> accepts);

    Registries& m_registries;
    ComponentType m_type;
    std::vector<std::string> m_defaultTexts;
    std::vector<std::function<bool(const Component&)>> m_bindingChecks;
};

/** Converts a property's value to the type of a bound member (see ComponentTypeBuilder::bind). */
template <class M>
M boundValue(const core::PropertyValue& value, const std::vector<std::string>& enumValues) {
    if constexpr (std::is_enum_v<M>) {
        const std::string& name = std::get<core::EnumValue>(value).name;
        for (std::size_t i = 0; i < enumValues.size(); ++i)
            if (enumValues[i] == name) return static_cast<M>(i);
        return static_cast<M>(0);
    } else if constexpr (std::is_same_v<M, float>) {
        return static_cast<float>(std::get<double>(value));
    } else if constexpr (std::is_same_v<M, int>) {
        return static_cast<int>(std::get<long long>(value));
    } else if constexpr (std::is_same_v<M, std::string>) {
        if (const auto* e = std::get_if<core::EnumValue>(&value)) return e->name;
        if (const auto* a = std::get_if<core::AssetPath>(&value)) return a->path;
        return std::get<std::string>(value);
    } else {
        return std::get<M>(value);
    }
}

template <class C, class Access>
ComponentTypeBuilder& ComponentTypeBuilder::bindWith(Access access) {
    if (m_type.properties.empty())
        throw core::Error("bind() before any property of `" + m_type.name + "`");
    std::vector<std::string> enumValues = m_type.properties.back().enumValues;
    addBinding(
        [access, enumValues](Component& component, const core::PropertyValue& value) {
            using M = std::remove_reference_t<decltype(access(static_cast<C&>(component)))>;
            access(static_cast<C&>(component)) = boundValue<M>(value, enumValues);
        },
        [](const Component& component) { return dynamic_cast<const C*>(&component) != nullptr; });
    return *this;
}

} // namespace kage::scene
