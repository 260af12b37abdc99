#include "runtime/core/Property.h"

#include "runtime/core/Text.h"

#include <cctype>

namespace kage::core {

PropertyKind kindOf(const PropertyValue& value) {
    return static_cast<PropertyKind>(value.index());
}

const char* kindName(PropertyKind kind) {
    switch (kind) {
    case PropertyKind::Bool:
        return "bool";
    case PropertyKind::Int:
        return "int";
    case PropertyKind::Float:
        return "float";
    case PropertyKind::String:
        return "string";
    case PropertyKind::Vec2:
        return "vec2";
    case PropertyKind::Vec3:
        return "vec3";
    case PropertyKind::Vec4:
        return "vec4";
    case PropertyKind::Quat:
        return "quat";
    case PropertyKind::Colour:
        return "colour";
    case PropertyKind::Enum:
        return "enum";
    case PropertyKind::AssetPath:
        return "asset";
    case PropertyKind::Reference:
        return "reference";
    case PropertyKind::Custom:
        return "custom";
    }
    return "custom";
}

namespace {

std::string joinNumbers(std::initializer_list<float> values) {
    std::string text;
    for (float v : values) {
        if (!text.empty()) text += ' ';
        text += formatFloat(v);
    }
    return text;
}

/** Reads n floats from "1 2 3", "1,2,3" or "(1, 2, 3)". */
bool readFloats(std::string_view text, float* out, std::size_t n, std::string* error) {
    std::string_view body = trim(text);
    if (!body.empty() && body.front() == '(') {
        if (body.back() != ')') {
            if (error) *error = "unbalanced parenthesis";
            return false;
        }
        body = body.substr(1, body.size() - 2);
    }
    auto tokens = splitTokens(body, " ,\t\r\n");
    if (tokens.size() != n) {
        if (error)
            *error = "expected " + std::to_string(n) + " numbers, found " +
                     std::to_string(tokens.size());
        return false;
    }
    for (std::size_t i = 0; i < n; ++i) {
        auto number = parseDouble(tokens[i]);
        if (!number) {
            if (error) *error = "`" + std::string(tokens[i]) + "` is not a number";
            return false;
        }
        out[i] = static_cast<float>(*number);
    }
    return true;
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

bool isIdentifier(std::string_view text) {
    if (text.empty()) return false;
    for (char c : text) {
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
    }
    return true;
}

} // namespace

std::string formatValue(const PropertyValue& value) {
    struct Formatter {
        std::string operator()(bool v) const { return v ? "true" : "false"; }
        std::string operator()(long long v) const { return std::to_string(v); }
        std::string operator()(double v) const { return formatNumber(v); }
        std::string operator()(const std::string& v) const { return v; }
        std::string operator()(const glm::vec2& v) const { return joinNumbers({v.x, v.y}); }
        std::string operator()(const glm::vec3& v) const { return joinNumbers({v.x, v.y, v.z}); }
        std::string operator()(const glm::vec4& v) const {
            return joinNumbers({v.x, v.y, v.z, v.w});
        }
        std::string operator()(const glm::quat& q) const {
            return joinNumbers({q.w, q.x, q.y, q.z});
        }
        std::string operator()(const Colour& c) const { return joinNumbers({c.r, c.g, c.b, c.a}); }
        std::string operator()(const EnumValue& e) const { return e.name; }
        std::string operator()(const AssetPath& a) const { return a.path; }
        std::string operator()(const ComponentRef& r) const {
            return "@" + r.entity + "." + r.component;
        }
        std::string operator()(const CustomValue& c) const { return c.text; }
    };
    return std::visit(Formatter{}, value);
}

std::optional<ComponentRef> parseReference(std::string_view text) {
    text = trim(text);
    if (text.size() < 4 || text.front() != '@') return std::nullopt;
    text.remove_prefix(1);
    std::size_t dot = text.find('.');
    if (dot == std::string_view::npos) return std::nullopt;
    std::string_view entity = text.substr(0, dot);
    std::string_view component = text.substr(dot + 1);
    if (!isIdentifier(entity) || !isIdentifier(component)) return std::nullopt;
    return ComponentRef{std::string(entity), std::string(component)};
}

std::optional<PropertyValue> parseValue(PropertyKind kind, std::string_view text,
                                        std::string* error) {
    auto fail = [&](std::string message) -> std::optional<PropertyValue> {
        if (error) *error = std::move(message);
        return std::nullopt;
    };
    std::string_view t = trim(text);
    switch (kind) {
    case PropertyKind::Bool:
        if (t == "true" || t == "1") return PropertyValue(true);
        if (t == "false" || t == "0") return PropertyValue(false);
        return fail("`" + std::string(t) + "` is not a bool (true or false)");
    case PropertyKind::Int: {
        auto v = parseInteger(t);
        if (!v) return fail("`" + std::string(t) + "` is not an integer");
        return PropertyValue(*v);
    }
    case PropertyKind::Float: {
        auto v = parseDouble(t);
        if (!v) return fail("`" + std::string(t) + "` is not a number");
        return PropertyValue(*v);
    }
    case PropertyKind::String:
        return PropertyValue(std::string(text));
    case PropertyKind::Vec2: {
        float f[2];
        std::string why;
        if (!readFloats(t, f, 2, &why))
            return fail("`" + std::string(t) + "` is not a vec2: " + why);
        return PropertyValue(glm::vec2(f[0], f[1]));
    }
    case PropertyKind::Vec3: {
        float f[3];
        std::string why;
        if (!readFloats(t, f, 3, &why))
            return fail("`" + std::string(t) + "` is not a vec3: " + why);
        return PropertyValue(glm::vec3(f[0], f[1], f[2]));
    }
    case PropertyKind::Vec4: {
        float f[4];
        std::string why;
        if (!readFloats(t, f, 4, &why))
            return fail("`" + std::string(t) + "` is not a vec4: " + why);
        return PropertyValue(glm::vec4(f[0], f[1], f[2], f[3]));
    }
    case PropertyKind::Quat: {
        float f[4];
        std::string why;
        if (!readFloats(t, f, 4, &why))
            return fail("`" + std::string(t) + "` is not a quaternion (w x y z): " + why);
        return PropertyValue(glm::quat(f[0], f[1], f[2], f[3]));
    }
    case PropertyKind::Colour: {
        if (!t.empty() && t.front() == '#') {
            std::string_view hex = t.substr(1);
            if (hex.size() != 6 && hex.size() != 8)
                return fail("`" + std::string(t) + "` is not #rrggbb or #rrggbbaa");
            float c[4] = {1, 1, 1, 1};
            for (std::size_t i = 0; i < hex.size() / 2; ++i) {
                int hi = hexDigit(hex[2 * i]), lo = hexDigit(hex[2 * i + 1]);
                if (hi < 0 || lo < 0)
                    return fail("`" + std::string(t) + "` has a character that is not hexadecimal");
                c[i] = float(hi * 16 + lo) / 255.0f;
            }
            return PropertyValue(Colour{c[0], c[1], c[2], c[3]});
        }
        float f[4] = {1, 1, 1, 1};
        auto tokens = splitTokens(t, " ,()\t");
        std::string why;
        if (tokens.size() == 3) {
            if (!readFloats(t, f, 3, &why))
                return fail("`" + std::string(t) + "` is not a colour: " + why);
        } else if (!readFloats(t, f, 4, &why)) {
            return fail("`" + std::string(t) + "` is not a colour (r g b [a] or #rrggbb): " + why);
        }
        return PropertyValue(Colour{f[0], f[1], f[2], f[3]});
    }
    case PropertyKind::Enum:
        if (!isIdentifier(t)) return fail("`" + std::string(t) + "` is not a name");
        return PropertyValue(EnumValue{std::string(t)});
    case PropertyKind::AssetPath:
        if (t.empty()) return PropertyValue(AssetPath{});
        if (t.front() == '/' || t.find('\\') != std::string_view::npos)
            return fail("`" + std::string(t) + "` is not a package path (Package/dir/file)");
        return PropertyValue(AssetPath{std::string(t)});
    case PropertyKind::Reference: {
        if (t.empty()) return PropertyValue(ComponentRef{});
        auto ref = parseReference(t);
        if (!ref)
            return fail("`" + std::string(t) +
                        "` is not a component reference (@Entity.Component or @this.Component)");
        return PropertyValue(*ref);
    }
    case PropertyKind::Custom:
        return PropertyValue(CustomValue{"", std::string(t)});
    }
    return fail("unknown property kind");
}

PropertyValue defaultValueOf(PropertyKind kind) {
    switch (kind) {
    case PropertyKind::Bool:
        return false;
    case PropertyKind::Int:
        return 0LL;
    case PropertyKind::Float:
        return 0.0;
    case PropertyKind::String:
        return std::string();
    case PropertyKind::Vec2:
        return glm::vec2(0);
    case PropertyKind::Vec3:
        return glm::vec3(0);
    case PropertyKind::Vec4:
        return glm::vec4(0);
    case PropertyKind::Quat:
        return glm::quat(1, 0, 0, 0);
    case PropertyKind::Colour:
        return Colour{};
    case PropertyKind::Enum:
        return EnumValue{};
    case PropertyKind::AssetPath:
        return AssetPath{};
    case PropertyKind::Reference:
        return ComponentRef{};
    case PropertyKind::Custom:
        return CustomValue{};
    }
    return false;
}

} // namespace kage::core
