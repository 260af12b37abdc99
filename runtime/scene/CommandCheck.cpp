#include "runtime/scene/CommandCheck.h"

#include "runtime/io/File.h"
#include "runtime/scene/Registry.h"
#include "runtime/scene/Scene.h"
#include "runtime/scene/Template.h"

#include <charconv>
#include <optional>

namespace kage::scene {

// ---- the scene's entities ---------------------------------------------------------------------

SceneCommandTargets::SceneCommandTargets(const SceneDescription& scene,
                                         const TemplateLibrary& templates) {
    const ComponentTypeRegistry& types = templates.registries().componentTypes;
    for (const auto* list : {&scene.primary, &scene.entities}) {
        for (const SceneEntity& entity : *list) {
            if (m_entities.count(entity.name)) continue; // a duplicate name, reported by the reader
            m_names.push_back(entity.name);
            Entry& entry = m_entities[entity.name];
            if (!entity.templateName.empty()) {
                core::Diagnostics ignored; // checkScene reports a template that does not resolve
                const ResolvedTemplate* resolved = templates.resolve(entity.templateName, ignored);
                entry.known = resolved != nullptr;
                if (resolved)
                    for (const ComponentDecl& c : resolved->components)
                        entry.components.emplace_back(c.name, types.find(c.type));
            }
            for (const SceneComponent& c : entity.components)
                if (!c.type.empty()) entry.components.emplace_back(c.name, types.find(c.type));
        }
    }
}

bool SceneCommandTargets::hasEntity(std::string_view entity) const {
    return m_entities.find(entity) != m_entities.end();
}

const ComponentType* SceneCommandTargets::componentType(std::string_view entity,
                                                        std::string_view component) const {
    auto it = m_entities.find(entity);
    if (it == m_entities.end()) return nullptr;
    for (const auto& [name, type] : it->second.components)
        if (name == component) return type;
    return nullptr;
}

std::vector<std::string> SceneCommandTargets::componentNames(std::string_view entity) const {
    std::vector<std::string> names;
    auto it = m_entities.find(entity);
    if (it != m_entities.end())
        for (const auto& [name, type] : it->second.components)
            names.push_back(name);
    return names;
}

bool SceneCommandTargets::knowsComponents(std::string_view entity) const {
    auto it = m_entities.find(entity);
    return it == m_entities.end() || it->second.known;
}

// ---- lines ------------------------------------------------------------------------------------

namespace {

/** Any entity, with one component of a given type: the guess that checks the rest of a line
 *  whose entity is unknown. */
class GuessedTargets : public CommandTargets {
public:
    GuessedTargets(std::string component, const ComponentType* type)
        : m_component(std::move(component)), m_type(type) {}
    bool hasEntity(std::string_view) const override { return true; }
    std::vector<std::string> entityNames() const override { return {}; }
    const ComponentType* componentType(std::string_view,
                                       std::string_view component) const override {
        return component == m_component ? m_type : nullptr;
    }
    std::vector<std::string> componentNames(std::string_view) const override {
        return {m_component};
    }

private:
    std::string m_component;
    const ComponentType* m_type;
};

} // namespace

std::vector<CommandProblem> checkCommands(std::string_view text, const CommandTargets& targets,
                                          const PropertyTypeRegistry& types,
                                          const ComponentTypeRegistry* componentTypes) {
    std::vector<CommandProblem> problems;
    int number = 0;
    for (std::string_view line : commandLines(text)) {
        ++number;
        std::size_t start = std::size_t(line.data() - text.data());
        ResolvedCommand resolved;
        auto add = [&](const ConsoleResult& r) {
            int column = r.column > 0 ? r.column : 1;
            problems.push_back(
                {number, column, start + std::size_t(column - 1), resolved.entity, r.error});
        };
        ConsoleResult result = resolveCommand(line, targets, types, resolved);
        if (result.ok) continue;
        add(result);
        bool unknownEntity = !resolved.entity.empty() && !targets.hasEntity(resolved.entity);
        const ComponentType* guess =
            unknownEntity && componentTypes ? componentTypes->find(resolved.component) : nullptr;
        if (!guess) continue;
        ConsoleResult rest =
            resolveCommand(line, GuessedTargets(resolved.component, guess), types, resolved);
        if (!rest.ok) add(rest);
    }
    return problems;
}

// ---- positions in files -----------------------------------------------------------------------

namespace {

/** Bytes of the UTF-8 encoding of a code point. */
std::size_t utf8Length(unsigned long code) {
    return code < 0x80 ? 1 : code < 0x800 ? 2 : code < 0x10000 ? 3 : 4;
}

/** How many bytes an entity reference (`&amp;`, `&#10;`, `&#x41;`) stands for, or 0. */
std::size_t referenceLength(std::string_view reference) {
    if (reference == "amp" || reference == "lt" || reference == "gt" || reference == "quot" ||
        reference == "apos")
        return 1;
    if (reference.size() < 2 || reference[0] != '#') return 0;
    bool hex = reference[1] == 'x' || reference[1] == 'X';
    std::string_view digits = reference.substr(hex ? 2 : 1);
    unsigned long code = 0;
    auto [end, error] =
        std::from_chars(digits.data(), digits.data() + digits.size(), code, hex ? 16 : 10);
    if (digits.empty() || error != std::errc() || end != digits.data() + digits.size()) return 0;
    return utf8Length(code);
}

/** The position of byte `offset` of `value` as written in `source` from `at` (the attribute's
 *  name), or nullopt when the text there does not read as `value`. */
std::optional<core::SourceLocation> locateInSource(const core::SourceLocation& attribute,
                                                   std::string_view value, std::size_t offset,
                                                   std::string_view source) {
    std::size_t at = 0;
    for (int line = 1; line < attribute.line; ++line) {
        at = source.find('\n', at);
        if (at == std::string_view::npos) return std::nullopt;
        ++at;
    }
    int line = attribute.line, column = attribute.column;
    at += std::size_t(column - 1);
    auto advance = [&](std::size_t bytes) {
        for (std::size_t k = 0; k < bytes && at < source.size(); ++k, ++at) {
            if (source[at] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
    };
    std::size_t equals = source.find('=', at);
    if (equals == std::string_view::npos) return std::nullopt;
    advance(equals - at + 1);
    while (at < source.size() && (source[at] == ' ' || source[at] == '\t' || source[at] == '\n'))
        advance(1);
    if (at >= source.size() || (source[at] != '"' && source[at] != '\'')) return std::nullopt;
    char quote = source[at];
    advance(1);
    std::optional<core::SourceLocation> found;
    std::size_t decoded = 0; // bytes of the value read so far
    while (at < source.size() && source[at] != quote) {
        if (decoded == offset && !found) found = core::SourceLocation{attribute.file, line, column};
        std::size_t raw = 1, stands = 1;
        if (source[at] == '&') {
            std::size_t semicolon = source.find(';', at);
            if (semicolon == std::string_view::npos || semicolon - at > 12) return std::nullopt;
            raw = semicolon - at + 1;
            stands = referenceLength(source.substr(at + 1, semicolon - at - 1));
            if (stands == 0) return std::nullopt;
        } else if (source[at] == '\r' && at + 1 < source.size() && source[at + 1] == '\n') {
            raw = 2; // read as one line break
        }
        decoded += stands;
        advance(raw);
    }
    if (at >= source.size() || decoded != value.size()) return std::nullopt;
    if (!found) found = core::SourceLocation{attribute.file, line, column}; // the end of the value
    return found;
}

/** Columns an escaped byte takes in the canonical form of an attribute (io's writer). */
int canonicalWidth(char c) {
    switch (c) {
    case '&':
    case '\n':
    case '\r':
        return 5; // &amp; &#10; &#13;
    case '<':
    case '>':
    case '\t':
        return 4; // &lt; &gt; &#9;
    case '"':
        return 6; // &quot;
    default:
        return 1;
    }
}

} // namespace

core::SourceLocation locateInAttribute(const core::SourceLocation& attribute, std::string_view name,
                                       std::string_view value, std::size_t offset,
                                       const std::string* source) {
    if (attribute.line <= 0 || attribute.column <= 0) return attribute;
    if (source)
        if (auto exact = locateInSource(attribute, value, offset, *source)) return *exact;
    int column = attribute.column + int(name.size()) + 2; // after `name="`
    for (std::size_t k = 0; k < offset && k < value.size(); ++k)
        column += canonicalWidth(value[k]);
    return {attribute.file, attribute.line, column};
}

// ---- scenes -----------------------------------------------------------------------------------

namespace {

/** A command text of one entity's property and where it was written. */
struct CommandValue {
    std::string text;
    core::SourceLocation where;
    bool inAttribute = false; // `where` is a `value` attribute (else the entity: a type default)
    std::string fromTemplate;
};

std::optional<CommandValue> commandValue(const SceneEntity& entity,
                                         const ResolvedTemplate* resolved,
                                         const std::string& component, const PropertyDesc& desc) {
    if (const ValueDecl* o = entity.override(component, desc.name))
        return CommandValue{o->text, o->where, true, ""};
    if (resolved)
        if (const ResolvedTemplate::Value* v = resolved->value(component, desc.name))
            return CommandValue{v->decl.text, v->decl.where, true, v->fromTemplate};
    if (const auto* text = std::get_if<std::string>(&desc.defaultValue); text && !text->empty())
        return CommandValue{*text, entity.where, false, ""};
    return std::nullopt;
}

/** The files the errors point into, each read once, only when something is reported. */
class SourceCache {
public:
    const std::string* text(const std::string& file) {
        auto it = m_files.find(file);
        if (it == m_files.end())
            it = m_files.emplace(file, io::readTextFile(file, 16u * 1024u * 1024u)).first;
        return it->second ? &*it->second : nullptr;
    }

private:
    std::map<std::string, std::optional<std::string>> m_files;
};

void reportValue(const std::string& key, const CommandValue& value,
                 const SceneCommandTargets& targets, const Registries& registries,
                 SourceCache& sources, core::Diagnostics& diagnostics) {
    std::vector<CommandProblem> problems =
        checkCommands(value.text, targets, registries.propertyTypes, &registries.componentTypes);
    if (problems.empty()) return;
    bool severalLines = value.text.find('\n') != std::string::npos;
    for (const CommandProblem& p : problems) {
        // A line naming an entity whose template does not resolve is not judged.
        if (!targets.knowsComponents(p.entity)) continue;
        core::SourceLocation where =
            value.inAttribute ? locateInAttribute(value.where, "value", value.text, p.offset,
                                                  sources.text(value.where.file))
                              : value.where;
        std::string subject = "`" + key + "`";
        if (!value.fromTemplate.empty()) subject += " (from template `" + value.fromTemplate + "`)";
        if (severalLines) subject += ", line " + std::to_string(p.line);
        diagnostics.error(where, subject + ": " + p.message);
    }
}

} // namespace

void checkSceneCommands(const SceneDescription& scene, const TemplateLibrary& templates,
                        core::Diagnostics& diagnostics) {
    const Registries& registries = templates.registries();
    SceneCommandTargets targets(scene, templates);
    SourceCache sources;
    for (const auto* list : {&scene.primary, &scene.entities}) {
        for (const SceneEntity& entity : *list) {
            core::Diagnostics ignored;
            const ResolvedTemplate* resolved =
                entity.templateName.empty() ? nullptr
                                            : templates.resolve(entity.templateName, ignored);
            for (const std::string& component : targets.componentNames(entity.name)) {
                const ComponentType* type = targets.componentType(entity.name, component);
                if (!type) continue; // an unknown type, reported by checkScene
                for (const PropertyDesc& desc : type->properties) {
                    if (!desc.holdsCommands) continue;
                    if (auto value = commandValue(entity, resolved, component, desc))
                        reportValue(entity.name + "." + component + "." + desc.name, *value,
                                    targets, registries, sources, diagnostics);
                }
            }
        }
    }
}

} // namespace kage::scene
