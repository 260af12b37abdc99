#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace kage::core {

/** Linear RGBA colour, components nominally 0..1. */
struct Colour {
    float r = 1, g = 1, b = 1, a = 1;
    bool operator==(const Colour&) const = default;
};

/** One value of an enumeration; the allowed names live in the property's description. */
struct EnumValue {
    std::string name;
    bool operator==(const EnumValue&) const = default;
};

/** A file inside a package: "Base/meshes/crate.obj". Resolved by io::PackageFileSystem. */
struct AssetPath {
    std::string path;
    bool operator==(const AssetPath&) const = default;
};

/**
 * A reference to a component: `@this.HealthTransform` (a component of the same entity) or
 * `@Player.Health` (a component of another entity). `entity` is "this" for the former.
 */
struct ComponentRef {
    std::string entity;
    std::string component;
    bool isSelf() const { return entity == "this"; }
    bool operator==(const ComponentRef&) const = default;
};

/** A value of a property type registered by a module; kept in its canonical text form. */
struct CustomValue {
    std::string type;
    std::string text;
    bool operator==(const CustomValue&) const = default;
};

using PropertyValue =
    std::variant<bool, long long, double, std::string, glm::vec2, glm::vec3, glm::vec4, glm::quat,
                 Colour, EnumValue, AssetPath, ComponentRef, CustomValue>;

/** The built-in kinds of value, in the order of PropertyValue's alternatives. */
enum class PropertyKind {
    Bool,
    Int,
    Float,
    String,
    Vec2,
    Vec3,
    Vec4,
    Quat,
    Colour,
    Enum,
    AssetPath,
    Reference,
    Custom
};

PropertyKind kindOf(const PropertyValue& value);
/** "bool", "int", "float", "string", "vec2", "vec3", "vec4", "quat", "colour", "enum", "asset",
 * "reference". */
const char* kindName(PropertyKind kind);

/**
 * Text forms, the same in files, in the command language and in the studio:
 * bool `true`/`false`; int `42`; float shortest round trip (`0.1`); vectors `1 2 3` (commas
 * and parentheses are accepted when reading: `(2,2,1)`); quat `w x y z`; colour `r g b a`
 * (or `#rrggbb[aa]` when reading); enum its name; asset path `Package/dir/file`; reference
 * `@Entity.Component`.
 */
std::string formatValue(const PropertyValue& value);

/** Parses text as a value of the given kind; nullopt with `error` filled when it does not fit. */
std::optional<PropertyValue> parseValue(PropertyKind kind, std::string_view text,
                                        std::string* error = nullptr);

/** Parses `@Entity.Component` / `@this.Component`. */
std::optional<ComponentRef> parseReference(std::string_view text);

/** The zero value of a kind (false, 0, "", identity quaternion, white, ...). */
PropertyValue defaultValueOf(PropertyKind kind);

} // namespace kage::core
