#include "editor/model/SceneConsole.h"

#include "editor/model/Document.h"
#include "editor/model/Text.h"

#include "runtime/core/Text.h"
#include "runtime/scene/Console.h"
#include "runtime/scene/EntityManager.h"

#include <QRegularExpression>
#include <QStringList>

namespace kage::studio::model {

namespace {

std::vector<std::string> toStdList(const QStringList& list) {
    std::vector<std::string> out;
    for (const QString& s : list)
        out.push_back(toStd(s));
    return out;
}

QString didYouMean(const QString& word, const QStringList& candidates) {
    return toQt(core::didYouMean(toStd(word), toStdList(candidates)));
}

/** The line without a `#` comment (a `#` inside double quotes is text). */
QString withoutComment(const QString& line) {
    bool quoted = false;
    for (int i = 0; i < line.size(); ++i) {
        if (line[i] == QLatin1Char('"'))
            quoted = !quoted;
        else if (line[i] == QLatin1Char('#') && !quoted)
            return line.left(i);
    }
    return line;
}

} // namespace

ConsoleOutput SceneConsole::execute(const QString& rawLine) {
    auto error = [](const QString& message) { return ConsoleOutput{false, message}; };
    QString line = withoutComment(rawLine).trimmed();
    if (line.isEmpty()) return {};
    int space = line.indexOf(QRegularExpression(QStringLiteral("\\s")));
    QString path = space < 0 ? line : line.left(space);
    QString value = space < 0 ? QString() : line.mid(space + 1).trimmed();
    QStringList parts = path.split(QLatin1Char('.'));
    if (parts.size() != 3 || parts.contains(QString()))
        return error(
            QStringLiteral("expected Entity.Component.property [value], got `%1`").arg(path));
    const QString& entityName = parts[0];
    const QString& componentName = parts[1];
    const QString& member = parts[2];

    if (!m_document.contains(entityName))
        return error(
            QStringLiteral("no entity named `%1`%2").arg(entityName, didYouMean(entityName, [&] {
                                                             QStringList names;
                                                             for (const auto& n :
                                                                  m_document.scene().entityNames())
                                                                 names << toQt(n);
                                                             return names;
                                                         }())));
    auto components = m_document.components(entityName);
    const ComponentInfo* component = m_document.findComponent(components, componentName);
    if (!component) {
        QStringList names;
        for (const ComponentInfo& c : components)
            names << c.name;
        return error(QStringLiteral("entity `%1` has no component `%2`%3")
                         .arg(entityName, componentName, didYouMean(componentName, names)));
    }
    if (!component->type)
        return error(QStringLiteral("unknown component type `%1`").arg(component->typeName));
    const scene::ComponentType& type = *component->type;
    if (!type.property(toStd(member))) {
        if (type.command(toStd(member))) return runCommand(entityName, componentName, line);
        QStringList names;
        for (const std::string& n : type.propertyNames())
            names << toQt(n);
        for (const std::string& n : type.commandNames())
            names << toQt(n);
        return error(QStringLiteral("component type `%1` has no property or command `%2`%3")
                         .arg(toQt(type.name), member, didYouMean(member, names)));
    }
    if (value.isEmpty()) return {true, m_document.valueText(entityName, componentName, member)};
    if (value.size() >= 2 && value.startsWith(QLatin1Char('"')) && value.endsWith(QLatin1Char('"')))
        value = value.mid(1, value.size() - 2);
    QString message;
    if (!m_document.setProperty(entityName, componentName, member, value, &message))
        return error(message);
    return {true, QStringLiteral("%1 = %2").arg(
                      path, m_document.valueText(entityName, componentName, member))};
}

ConsoleOutput SceneConsole::runCommand(const QString& entityName, const QString& componentName,
                                       const QString& line) {
    const scene::SceneEntity* description = m_document.entity(entityName);
    if (!description) return {false, QStringLiteral("no entity named `%1`").arg(entityName)};
    // The entity as it is in the document, alone in a scratch world; the runtime's console runs
    // the line there, exactly as it would in the game.
    scene::EntityManager world(m_document.registries(), m_document.templates());
    scene::ConsoleResult result;
    scene::Entity* live = nullptr;
    try {
        live = &world.create(*description);
        result = scene::Console(world).execute(toStd(line));
    } catch (const std::exception& e) {
        return {
            false,
            QStringLiteral("cannot run `%1` on a copy of %2: %3").arg(line, entityName, e.what())};
    }
    if (!result.ok) return {false, toQt(result.error)};
    // What the command changed becomes overrides of the document, one undo step.
    const scene::Component* component = live->component(toStd(componentName));
    QStringList changed;
    if (component) {
        const scene::ComponentType& type = component->type();
        const scene::PropertyTypeRegistry& types = m_document.registries().propertyTypes;
        for (std::size_t i = 0; i < type.properties.size(); ++i) {
            const scene::PropertyDesc& desc = type.properties[i];
            QString now = toQt(types.format(desc.type, component->get(int(i))));
            QString property = toQt(desc.name);
            if (now != m_document.valueText(entityName, componentName, property))
                changed << property << now;
        }
    }
    QString output = toQt(result.output);
    if (!changed.isEmpty()) {
        UndoStack& undo = m_document.undoStack();
        undo.beginMacro(QStringLiteral("Run %1").arg(line.section(QLatin1Char(' '), 0, 0)));
        QString message;
        for (int i = 0; i + 1 < changed.size(); i += 2)
            if (!m_document.setProperty(entityName, componentName, changed[i], changed[i + 1],
                                        &message))
                output += QStringLiteral("\n%1").arg(message);
        undo.endMacro();
        QStringList edits;
        for (int i = 0; i + 1 < changed.size(); i += 2)
            edits << QStringLiteral("%1.%2.%3 = %4")
                         .arg(entityName, componentName, changed[i], changed[i + 1]);
        output +=
            (output.isEmpty() ? QString() : QStringLiteral("\n")) + edits.join(QLatin1Char('\n'));
    }
    return {true, output};
}

} // namespace kage::studio::model
