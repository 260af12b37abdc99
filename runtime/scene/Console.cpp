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

} // namespace

ConsoleResult Console::execute(std::string_view line) {
    ConsoleResult result;
    std::vector<Token> tokens;
    if (!tokenize(line, tokens, result)) return result;
    if (tokens.empty()) return result;

    const Token& target = tokens.front();
    auto parts = core::splitTokens(target.text, ".");
    if (parts.size() != 3 || target.text.find("..") != std::string::npos ||
        target.text.back() == '.') {
        return {false, "",
                "expected Entity.Component.Property or Entity.Component.Command, found `" +
                    target.text + "`",
                target.column};
    }
    int entityColumn = target.column;
    int componentColumn = entityColumn + int(parts[0].size()) + 1;
    int memberColumn = componentColumn + int(parts[1].size()) + 1;

    Entity* entity = m_entities.find(parts[0]);
    if (!entity)
        return {false, "",
                "unknown entity `" + std::string(parts[0]) + "`" +
                    core::didYouMean(parts[0], m_entities.names()),
                entityColumn};
    Component* component = entity->component(parts[1]);
    if (!component)
        return {false, "",
                "entity `" + entity->name() + "` has no component `" + std::string(parts[1]) + "`" +
                    core::didYouMean(parts[1], entity->componentNames()),
                componentColumn};
    const ComponentType& type = component->type();
    const PropertyTypeRegistry& types = m_entities.registries().propertyTypes;
    std::string member(parts[2]);

    if (int index = type.propertyIndex(member); index >= 0) {
        const PropertyDesc& desc = type.properties[std::size_t(index)];
        if (tokens.size() == 1)
            return {true, types.format(desc.type, component->get(index)), "", 0};
        // The value is the rest of the line as written (a quoted string loses its quotes).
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
        if (!value) return {false, "", error, tokens[1].column};
        component->set(index, std::move(*value));
        return result;
    }

    if (const CommandDesc* command = type.command(member)) {
        std::vector<core::PropertyValue> args;
        std::size_t next = 1;
        for (const CommandArg& arg : command->args) {
            if (next >= tokens.size())
                return {false, "",
                        "`" + command->name + "` needs " + std::to_string(command->args.size()) +
                            " argument(s); `" + arg.name + "` (" + arg.type + ") is missing",
                        int(line.size()) + 1};
            const PropertyType* argType = types.find(arg.type);
            std::size_t words = argType ? wordsFor(argType->kind) : 1;
            if (!tokens[next].text.empty() && tokens[next].text.front() == '(') words = 1;
            if (next + words > tokens.size()) words = tokens.size() - next;
            std::string text;
            for (std::size_t k = 0; k < words; ++k)
                text += (k ? " " : "") + tokens[next + k].text;
            std::string error;
            auto value = types.parse(arg.type, text, &error);
            if (!value)
                return {false, "", "argument `" + arg.name + "`: " + error, tokens[next].column};
            args.push_back(std::move(*value));
            next += words;
        }
        if (next < tokens.size())
            return {false, "",
                    "`" + command->name + "` takes " + std::to_string(command->args.size()) +
                        " argument(s)",
                    tokens[next].column};
        CommandResult outcome =
            command->run ? command->run(*component, args) : CommandResult::failure("not runnable");
        if (!outcome.ok) return {false, "", outcome.output, target.column};
        return {true, outcome.output, "", 0};
    }

    std::vector<std::string> members = type.propertyNames();
    for (const std::string& c : type.commandNames())
        members.push_back(c);
    return {false, "",
            "component type `" + type.name + "` has no property or command `" + member + "`" +
                core::didYouMean(member, members),
            memberColumn};
}

ConsoleResult Console::executeScript(std::string_view text) {
    ConsoleResult last;
    std::size_t start = 0;
    int lineNumber = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        ++lineNumber;
        ConsoleResult r = execute(text.substr(start, end - start));
        if (!r.ok) {
            r.error = "line " + std::to_string(lineNumber) + ": " + r.error;
            return r;
        }
        if (!r.output.empty()) last.output += r.output + "\n";
        start = end + 1;
    }
    return last;
}

} // namespace kage::scene
