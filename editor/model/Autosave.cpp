#include "editor/model/Autosave.h"

#include "editor/model/Document.h"

#include "runtime/core/Log.h"
#include "runtime/io/Xml.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

namespace kage::studio::model {

namespace {
constexpr int kDefaultIntervalSeconds = 60;
}

Autosave::Autosave(Document& document, QObject* parent) : QObject(parent), m_document(document) {
    int interval = QSettings()
                       .value(QStringLiteral("autosave/intervalSeconds"), kDefaultIntervalSeconds)
                       .toInt() *
                   1000;
    bool ok = false;
    int fromEnvironment = qEnvironmentVariableIntValue("KAGE_AUTOSAVE_INTERVAL_MS", &ok);
    if (ok && fromEnvironment > 0) interval = fromEnvironment;
    setIntervalMs(interval);
    connect(&m_timer, &QTimer::timeout, this, [this] { autosaveNow(); });
    connect(&m_document.undoStack(), &UndoStack::indexChanged, this,
            [this] { m_changedSinceAutosave = true; });
    connect(&m_document, &Document::opened, this, [this] {
        m_changedSinceAutosave = false;
        m_written.clear();
        m_created.clear();
    });
    connect(&m_document, &Document::saved, this, [this] {
        m_changedSinceAutosave = false;
        // The file this session wrote (Save As: under the old name) and the new name's.
        if (!m_written.isEmpty()) removeRecovery(m_written);
        discardRecovery();
    });
    m_timer.start();
}

void Autosave::setIntervalMs(int milliseconds) {
    m_timer.setInterval(std::max(10, milliseconds));
}

QString Autosave::stateDirectory() {
    QString base = qEnvironmentVariable("XDG_STATE_HOME");
    if (base.isEmpty() || !QDir::isAbsolutePath(base))
        base = QDir::homePath() + QStringLiteral("/.local/state");
    return base + QStringLiteral("/kage");
}

QString Autosave::recoveryFileFor(const QString& sceneFile) {
    QString absolute = QFileInfo(sceneFile).absoluteFilePath();
    QString hash = QString::fromLatin1(
        QCryptographicHash::hash(absolute.toUtf8(), QCryptographicHash::Sha1).toHex().left(10));
    return stateDirectory() + QLatin1Char('/') + QFileInfo(absolute).completeBaseName() +
           QLatin1Char('-') + hash + QStringLiteral(".kscene.recovery");
}

QString Autosave::templatesFolder() const {
    QString file = recoveryFile();
    return file.isEmpty() ? QString() : file + QStringLiteral(".templates");
}

QString Autosave::recoveryFile() const {
    return m_document.isOpen() ? recoveryFileFor(m_document.sceneFile()) : QString();
}

namespace {

/** fsync of a folder, so that renames in it are on disk. */
void syncFolder(const QString& folder) {
    int fd = ::open(QFile::encodeName(folder).constData(), O_RDONLY | O_DIRECTORY);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

/** Puts `fresh` where `target` is in one step (renameat2 RENAME_EXCHANGE), so that `target`
 * always is either the old or the new folder, complete; the old one is removed afterwards. */
bool replaceFolder(const QString& fresh, const QString& target, std::string* message) {
    QByteArray from = QFile::encodeName(fresh), to = QFile::encodeName(target);
    if (QFileInfo::exists(target)) {
        if (::renameat2(AT_FDCWD, from.constData(), AT_FDCWD, to.constData(), RENAME_EXCHANGE) !=
            0) {
            if (message)
                *message =
                    std::string("cannot replace ") + to.constData() + ": " + std::strerror(errno);
            return false;
        }
        QDir(fresh).removeRecursively(); // the old folder, now under the fresh one's name
    } else if (::rename(from.constData(), to.constData()) != 0) {
        if (message)
            *message =
                std::string("cannot rename to ") + to.constData() + ": " + std::strerror(errno);
        return false;
    }
    syncFolder(QFileInfo(target).absolutePath());
    return true;
}

} // namespace

bool Autosave::autosaveNow(QString* error) {
    if (!m_document.isOpen()) return false;
    QString file = recoveryFile();
    if (!m_document.isModified()) {
        // Undone back to the file on disk: a recovery file this session made has nothing to
        // recover any more. One that was there before (kept at the start, or recovered from)
        // stays until the document is saved or the recovery declined.
        if (m_changedSinceAutosave && m_created.contains(file)) {
            removeRecovery(file);
            m_created.remove(file);
            if (m_written == file) m_written.clear();
        }
        m_changedSinceAutosave = false;
        return false;
    }
    if (!m_changedSinceAutosave && QFileInfo::exists(file)) return false;
    QDir().mkpath(stateDirectory());
    bool existed = QFileInfo::exists(file);
    std::string message;
    // Edited templates first (`Package__Name.ktemplate`) into a fresh folder that then takes the
    // old one's place in one step; then the scene, which marks a recovery. A crash or a failed
    // write anywhere leaves the previous autosave whole.
    QString folder = templatesFolder();
    QDir fresh(folder + QStringLiteral(".new"));
    fresh.removeRecursively(); // a crashed autosave's leftovers
    if (!QDir().mkpath(fresh.path())) message = "cannot create " + fresh.path().toStdString();
    for (const QString& name : m_document.editedTemplates()) {
        if (!message.empty()) break;
        std::string text = m_document.serializeTemplate(name);
        if (text.empty()) continue; // created and undone
        const scene::EntityTemplate* t = m_document.templates().find(name.toStdString());
        auto onDisk = t ? io::readTextFile(t->file, 16u * 1024u * 1024u) : std::nullopt;
        if (onDisk && *onDisk == text) continue;
        QString target =
            fresh.filePath(QString(name).replace(QLatin1Char('/'), QStringLiteral("__")) +
                           QStringLiteral(".ktemplate"));
        if (!io::writeFileAtomically(target.toStdString(), text, &message)) break;
    }
    if (message.empty()) replaceFolder(fresh.path(), folder, &message);
    if (!message.empty() ||
        !io::writeFileAtomically(file.toStdString(), m_document.serialize(), &message)) {
        fresh.removeRecursively();
        if (error) *error = QString::fromStdString(message);
        core::log(core::LogLevel::Warning, "studio",
                  "autosave to " + file.toStdString() + " failed: " + message);
        return false;
    }
    if (!existed) m_created.insert(file);
    m_written = file;
    m_changedSinceAutosave = false;
    Q_EMIT autosaved(file);
    return true;
}

bool Autosave::hasRecovery() const {
    QString file = recoveryFile();
    return !file.isEmpty() && QFileInfo::exists(file);
}

std::optional<std::string> Autosave::recoveryText() const {
    if (!hasRecovery()) return std::nullopt;
    return io::readTextFile(recoveryFile().toStdString(), 64u * 1024u * 1024u);
}

QDateTime Autosave::recoveryTime() const {
    return QFileInfo(recoveryFile()).lastModified();
}

std::vector<std::pair<QString, std::string>> Autosave::recoveredTemplates() const {
    std::vector<std::pair<QString, std::string>> result;
    if (!hasRecovery()) return result;
    QDir folder(templatesFolder());
    for (const QString& entry :
         folder.entryList({QStringLiteral("*.ktemplate")}, QDir::Files, QDir::Name)) {
        QString name = entry.chopped(int(sizeof(".ktemplate") - 1))
                           .replace(QStringLiteral("__"), QStringLiteral("/"));
        if (auto text = io::readTextFile(folder.filePath(entry).toStdString(), 16u * 1024u * 1024u))
            result.emplace_back(name, std::move(*text));
    }
    return result;
}

void Autosave::removeRecovery(const QString& file) {
    if (QFileInfo::exists(file)) QFile::remove(file);
    QDir(file + QStringLiteral(".templates")).removeRecursively();
    QDir(file + QStringLiteral(".templates.new")).removeRecursively();
}

void Autosave::discardRecovery() {
    QString file = recoveryFile();
    if (file.isEmpty()) return;
    removeRecovery(file);
    m_created.remove(file);
    if (m_written == file) m_written.clear();
}

} // namespace kage::studio::model
