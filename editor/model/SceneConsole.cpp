#include "editor/model/SceneConsole.h"

#include "editor/model/Document.h"

#include "runtime/core/Text.h"

#include <QRegularExpression>
#include <QStringList>

namespace kage::studio::model {

namespace {

std::vector<std::string> toStd(const QStringList& list) {
    std::vector<std::string> out;
    for (const QString& s : list) out.push_back(s.toStdString());
    return out;
}

QString didYouMean(const QString& word, const QStringList& candidates) {
    return QString::fromStdString(core::didYouMean(word.toStdString(), toStd(candidates)));
}

/** The line without a `#` comment (a `#` inside double quotes is text). */
QString withoutComment(const QString& line) {
    bool quoted = false;
    for (int i = 0; i < line.size(); ++i) {
        if (line[i] == QLatin1Char('"')) quoted = !quoted;
        else if (line[i] == QLatin1Char('#') && !quoted) return line.left(i);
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
        return error(QStringLiteral("expected Entity.Component.property [value], got `%1`").arg(path));
    const QString& entityName = parts[0];
    const QString& componentName = parts[1];
    const QString& member = parts[2];

    if (!m_document.contains(entityName))
        return error(QStringLiteral("no entity named `%1`%2")
                         .arg(entityName, didYouMean(entityName,
                                                     [&] {
                                                         QStringList names;
                                                         for (const auto& n : m_document.scene().entityNames())
                                                             names << QString::fromStdString(n);
                                                         return names;
                                                     }())));
    auto components = m_document.components(entityName);
    const ComponentInfo* component = m_document.findComponent(components, componentName);
    if (!component) {
        QStringList names;
        for (const ComponentInfo& c : components) names << c.name;
        return error(QStringLiteral("entity `%1` has no component `%2`%3")
                         .arg(entityName, componentName, didYouMean(componentName, names)));
    }
    if (!component->type) return error(QStringLiteral("unknown component type `%1`").arg(component->typeName));
    const scene::ComponentType& type = *component->type;
    if (!type.property(member.toStdString())) {
        if (type.command(member.toStdString()))
            return error(QStringLiteral("`%1` is a command of `%2`: commands run on live entities, which the studio "
                                        "has once play in editor arrives")
                             .arg(member, type.name.c_str()));
        QStringList names;
        for (const std::string& n : type.propertyNames()) names << QString::fromStdString(n);
        for (const std::string& n : type.commandNames()) names << QString::fromStdString(n);
        return error(QStringLiteral("component type `%1` has no property or command `%2`%3")
                         .arg(QString::fromStdString(type.name), member, didYouMean(member, names)));
    }
    if (value.isEmpty()) return {true, m_document.valueText(entityName, componentName, member)};
    if (value.size() >= 2 && value.startsWith(QLatin1Char('"')) && value.endsWith(QLatin1Char('"')))
        value = value.mid(1, value.size() - 2);
    QString message;
    if (!m_document.setProperty(entityName, componentName, member, value, &message)) return error(message);
    return {true, QStringLiteral("%1 = %2").arg(path, m_document.valueText(entityName, componentName, member))};
}

} // namespace kage::studio::model
