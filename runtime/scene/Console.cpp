#include "runtime/scene/Console.h"

#include "runtime/core/Text.h"
#include "runtime/scene/EntityManager.h"

namespace kage::scene {

namespace {

struct Token {
    std::string text;
    int column = 0; // 1-based
    bool quoted = false;
};

/** Splits a line into words; "double quotes" group words and `#` outside quotes ends the line. */
bool tokenize(std::string_view line, std::vector<Token>& tokens, ConsoleResult& result) {
    std::size_t i = 0;
    while (i < line.size()) {
        char c = line[i];
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
            ++i;
            continue;
        }
        if (c == '#') break;
        Token token;
        token.column = int(i) + 1;
        if (c == '"') {
            token.quoted = true;
            ++i;
            while (i < line.size() && line[i] != '"') {
                if (line[i] == '\\' && i + 1 < line.size()) ++i;
                token.text += line[i++];
            }
            if (i >= line.size()) {
                result = {false, "", "unterminated string", token.column};
                return false;
            }
            ++i;
        } else if (c == '(') {
            while (i < line.size() && line[i] != ')')
                token.text += line[i++];
            if (i >= line.size()) {
                result = {false, "", "missing `)`", token.column};
                return false;
            }
            token.text += line[i++];
        } else {
            while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' &&
                   line[i] != '\n')
                token.text += line[i++];
        }
        tokens.push_back(std::move(token));
    }
    return true;
}

/** How many words a value of this kind takes when written unparenthesised. */
std::size_t wordsFor(core::PropertyKind kind) {
    switch (kind) {
    case core::PropertyKind::Vec2:
        return 2;
    case core::PropertyKind::Vec3:
        return 3;
    case core::PropertyKind::Vec4:
    case core::PropertyKind::Quat:
        return 4;
    default:
        return 1;
    }
}

ConsoleResult failure(std::string message, int column) {
    return {false, "", std::move(message), column};
}

/** A property write: the value is the rest of the line as written (a quoted string loses its
 *  quotes), parsed with the property's range and enum names. */
ConsoleResult resolveWrite(std::string_view line, const std::vector<Token>& tokens,
                           const PropertyTypeRegistry& types, const PropertyDesc& desc,
                           ResolvedCommand& out) {
    std::string text;
    if (tokens.size() == 2 && tokens[1].quoted) {
        text = tokens[1].text;
    } else {
        std::size_t start = std::size_t(tokens[1].column - 1);
        std::string_view rest = line.substr(start);
        std::size_t comment = rest.find('#');
        text = std::string(core::trim(rest.substr(0, comment)));
    }
    std::string error;
    auto value = types.parse(desc.type, text, &error, &desc);
    if (!value) return failure(error, tokens[1].column);
    out.action = ResolvedCommand::Action::Write;
    out.values.push_back(std::move(*value));
    return {};
}

/** A command call: one value per argument, each taking as many words as its type needs. */
ConsoleResult resolveCall(std::string_view line, const std::vector<Token>& tokens,
                          const PropertyTypeRegistry& types, const CommandDesc& command,
                          ResolvedCommand& out) {
    std::size_t next = 1;
    for (const CommandArg& arg : command.args) {
        if (next >= tokens.size())
            return failure("`" + command.name + "` needs " + std::to_string(command.args.size()) +
                               " argument(s); `" + arg.name + "` (" + arg.type + ") is missing",
                           int(line.size()) + 1);
        const PropertyType* argType = types.find(arg.type);
        std::size_t words = argType ? wordsFor(argType->kind) : 1;
        if (!tokens[next].text.empty() && tokens[next].text.front() == '(') words = 1;
        if (next + words > tokens.size()) words = tokens.size() - next;
        std::string text;
        for (std::size_t k = 0; k < words; ++k)
            text += (k ? " " : "") + tokens[next + k].text;
        std::string error;
        auto value = types.parse(arg.type, text, &error);
        if (!value) return failure("argument `" + arg.name + "`: " + error, tokens[next].column);
        out.values.push_back(std::move(*value));
        next += words;
    }
    if (next < tokens.size())
        return failure("`" + command.name + "` takes " + std::to_string(command.args.size()) +
                           " argument(s)",
                       tokens[next].column);
    out.action = ResolvedCommand::Action::Call;
    return {};
}

/** The entities of a manager, as a line that runs sees them. */
class LiveTargets : public CommandTargets {
public:
    explicit LiveTargets(const EntityManager& entities) : m_entities(entities) {}
    bool hasEntity(std::string_view entity) const override {
        return m_entities.find(entity) != nullptr;
    }
    std::vector<std::string> entityNames() const override { return m_entities.names(); }
    const ComponentType* componentType(std::string_view entity,
                                       std::string_view component) const override {
        const Entity* e = m_entities.find(entity);
        const Component* c = e ? e->component(component) : nullptr;
        return c ? &c->type() : nullptr;
    }
    std::vector<std::string> componentNames(std::string_view entity) const override {
        const Entity* e = m_entities.find(entity);
        return e ? e->componentNames() : std::vector<std::string>{};
    }

private:
    const EntityManager& m_entities;
};

} // namespace

ConsoleResult resolveCommand(std::string_view line, const CommandTargets& targets,
                             const PropertyTypeRegistry& types, ResolvedCommand& out) {
    out = {};
    ConsoleResult result;
    std::vector<Token> tokens;
    if (!tokenize(line, tokens, result)) return result;
    if (tokens.empty()) return result;

    const Token& target = tokens.front();
    out.column = target.column;
    auto parts = core::splitTokens(target.text, ".");
    if (parts.size() != 3 || target.text.find("..") != std::string::npos ||
        target.text.back() == '.') {
        return failure("expected Entity.Component.Property or Entity.Component.Command, found `" +
                           target.text + "`",
                       target.column);
    }
    int entityColumn = target.column;
    int componentColumn = entityColumn + int(parts[0].size()) + 1;
    int memberColumn = componentColumn + int(parts[1].size()) + 1;

    out.entity = std::string(parts[0]);
    out.component = std::string(parts[1]);
    if (!targets.hasEntity(out.entity))
        return failure("unknown entity `" + out.entity + "`" +
                           core::didYouMean(out.entity, targets.entityNames()),
                       entityColumn);
    out.type = targets.componentType(out.entity, out.component);
    if (!out.type)
        return failure("entity `" + out.entity + "` has no component `" + out.component + "`" +
                           core::didYouMean(out.component, targets.componentNames(out.entity)),
                       componentColumn);
    const ComponentType& type = *out.type;
    std::string member(parts[2]);

    if (int index = type.propertyIndex(member); index >= 0) {
        out.property = index;
        if (tokens.size() == 1) {
            out.action = ResolvedCommand::Action::Read;
            return result;
        }
        return resolveWrite(line, tokens, types, type.properties[std::size_t(index)], out);
    }
    if (const CommandDesc* command = type.command(member)) {
        out.command = command;
        return resolveCall(line, tokens, types, *command, out);
    }
    std::vector<std::string> members = type.propertyNames();
    for (const std::string& c : type.commandNames())
        members.push_back(c);
    return failure("component type `" + type.name + "` has no property or command `" + member +
                       "`" + core::didYouMean(member, members),
                   memberColumn);
}

std::vector<std::string_view> commandLines(std::string_view text) {
    std::vector<std::string_view> lines;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

ConsoleResult Console::check(std::string_view line) const {
    ResolvedCommand resolved;
    return resolveCommand(line, LiveTargets(m_entities), m_entities.registries().propertyTypes,
                          resolved);
}

ConsoleResult Console::execute(std::string_view line) {
    ResolvedCommand resolved;
    const PropertyTypeRegistry& types = m_entities.registries().propertyTypes;
    ConsoleResult result = resolveCommand(line, LiveTargets(m_entities), types, resolved);
    if (!result.ok || resolved.action == ResolvedCommand::Action::Nothing) return result;
    // Resolved against these very entities: the entity and its component exist.
    Component& component = *m_entities.find(resolved.entity)->component(resolved.component);
    switch (resolved.action) {
    case ResolvedCommand::Action::Read: {
        const PropertyDesc& desc = resolved.type->properties[std::size_t(resolved.property)];
        return {true, types.format(desc.type, component.get(resolved.property)), "", 0};
    }
    case ResolvedCommand::Action::Write:
        component.set(resolved.property, std::move(resolved.values.front()));
        return result;
    case ResolvedCommand::Action::Call: {
        const CommandDesc& command = *resolved.command;
        CommandResult outcome = command.run ? command.run(component, resolved.values)
                                            : CommandResult::failure("not runnable");
        if (!outcome.ok) return {false, "", outcome.output, resolved.column};
        return {true, outcome.output, "", 0};
    }
    case ResolvedCommand::Action::Nothing:
        break;
    }
    return result;
}

ConsoleResult Console::executeScript(std::string_view text) {
    ConsoleResult last;
    int lineNumber = 0;
    for (std::string_view line : commandLines(text)) {
        ++lineNumber;
        ConsoleResult r = execute(line);
        if (!r.ok) {
            r.error = "line " + std::to_string(lineNumber) + ": " + r.error;
            return r;
        }
        if (!r.output.empty()) last.output += r.output + "\n";
    }
    return last;
}

} // namespace kage::scene
