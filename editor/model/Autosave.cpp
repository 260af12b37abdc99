#include "editor/model/Autosave.h"

#include "editor/model/Document.h"
#include "editor/model/Text.h"

#include "runtime/core/Log.h"
#include "runtime/io/File.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>

#include <charconv>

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
        m_foreign = hasRecovery();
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

QString Autosave::recoveryFile() const {
    return m_document.isOpen() ? recoveryFileFor(m_document.sceneFile()) : QString();
}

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
    if (!m_changedSinceAutosave && QFileInfo::exists(file) && !m_foreign) return false;
    return write(false, error);
}

void Autosave::keepDiscarded() {
    // Only this session's autosave, brought up to date and marked; none is made for it.
    if (!m_document.isOpen() || !m_document.isModified() || m_foreign || !hasRecovery()) return;
    write(true, nullptr);
}

bool Autosave::write(bool discarded, QString* error) {
    QString file = recoveryFile();
    QDir().mkpath(stateDirectory());
    std::string message;
    if (m_foreign && QFileInfo::exists(file)) {
        // Not this session's to overwrite: keep it beside, under the time it was written.
        QString aside = file + QStringLiteral(".previous-") +
                        QFileInfo(file).lastModified().toString(QStringLiteral("yyyyMMdd-hhmmss"));
        QFile::remove(aside);
        if (!QFile::rename(file, aside)) {
            message = "cannot move the earlier recovery " + toStd(file) + " aside";
        } else {
            removeRecovery(file); // an earlier version's templates folder, if any
            core::log(core::LogLevel::Warning, "studio",
                      "an earlier autosave of this scene that was not recovered was kept as " +
                          toStd(aside));
        }
    }
    if (message.empty()) {
        m_foreign = false;
        RecoveryContents contents;
        contents.discarded = discarded;
        contents.scene = m_document.serialize();
        for (const QString& name : m_document.editedTemplates()) {
            std::string text = m_document.serializeTemplate(name);
            if (text.empty()) continue; // created and undone
            const scene::EntityTemplate* t = m_document.templates().find(toStd(name));
            auto onDisk = t ? io::readTextFile(t->file, 16u * 1024u * 1024u) : std::nullopt;
            if (onDisk && *onDisk == text) continue;
            contents.templates.emplace_back(name, std::move(text));
        }
        bool existed = QFileInfo::exists(file);
        // One atomic write (temp, fsync, rename, folder fsync): the scene and its templates
        // together, or the previous autosave whole.
        if (io::writeFileAtomically(toStd(file), encode(contents), &message)) {
            if (!existed) m_created.insert(file);
            m_written = file;
            m_changedSinceAutosave = false;
            Q_EMIT autosaved(file);
            return true;
        }
    }
    if (error) *error = toQt(message);
    core::log(core::LogLevel::Warning, "studio",
              "autosave to " + toStd(file) + " failed: " + message);
    return false;
}

namespace {
constexpr char kMagic[] = "KAGE-RECOVERY 1\n";
constexpr std::size_t kMaxRecoveryBytes = 80u * 1024u * 1024u;
} // namespace

std::string Autosave::encode(const RecoveryContents& contents) {
    std::string out = kMagic;
    if (contents.discarded) out += "discarded\n";
    auto section = [&out](const std::string& header, const std::string& text) {
        out += header + ' ' + std::to_string(text.size()) + '\n';
        out += text;
        out += '\n';
    };
    section("scene", contents.scene);
    for (const auto& [name, text] : contents.templates)
        section("template " + toStd(name), text);
    return out;
}

std::optional<RecoveryContents> Autosave::decode(const std::string& text) {
    RecoveryContents contents;
    if (text.rfind(kMagic, 0) != 0) {
        contents.scene = text; // an earlier version's recovery: the bare scene
        return contents;
    }
    std::size_t at = sizeof(kMagic) - 1;
    bool sawScene = false;
    while (at < text.size()) {
        std::size_t eol = text.find('\n', at);
        if (eol == std::string::npos) return std::nullopt;
        std::string header = text.substr(at, eol - at);
        at = eol + 1;
        if (header == "discarded") {
            contents.discarded = true;
            continue;
        }
        std::size_t space = header.rfind(' ');
        if (space == std::string::npos) return std::nullopt;
        std::size_t length = 0;
        auto [end, ec] =
            std::from_chars(header.data() + space + 1, header.data() + header.size(), length);
        if (ec != std::errc() || end != header.data() + header.size() ||
            length > text.size() - at || at + length >= text.size() || text[at + length] != '\n')
            return std::nullopt; // truncated or not written by Kage
        std::string body = text.substr(at, length);
        at += length + 1;
        std::string kind = header.substr(0, space);
        if (kind == "scene") {
            contents.scene = std::move(body);
            sawScene = true;
        } else if (kind.rfind("template ", 0) == 0 && kind.size() > 9) {
            contents.templates.emplace_back(toQt(kind.substr(9)), std::move(body));
        } else {
            return std::nullopt;
        }
    }
    if (!sawScene) return std::nullopt;
    return contents;
}

bool Autosave::hasRecovery() const {
    QString file = recoveryFile();
    return !file.isEmpty() && QFileInfo::exists(file);
}

std::optional<RecoveryContents> Autosave::readRecovery() const {
    if (!hasRecovery()) return std::nullopt;
    const QString file = recoveryFile();
    auto text = io::readTextFile(toStd(file), kMaxRecoveryBytes);
    if (!text) return std::nullopt;
    auto contents = decode(*text);
    if (!contents || text->rfind(kMagic, 0) == 0) return contents;
    // An earlier version's recovery: the templates beside it, `Package__Name.ktemplate` (a
    // package name has no "__" in what that version wrote unambiguously; the first one splits).
    QDir folder(file + QStringLiteral(".templates"));
    for (const QString& entry :
         folder.entryList({QStringLiteral("*.ktemplate")}, QDir::Files, QDir::Name)) {
        QString name = entry.chopped(int(sizeof(".ktemplate") - 1));
        int split = name.indexOf(QStringLiteral("__"));
        if (split <= 0) continue;
        name.replace(split, 2, QLatin1Char('/'));
        if (auto body = io::readTextFile(toStd(folder.filePath(entry)), 16u * 1024u * 1024u))
            contents->templates.emplace_back(name, std::move(*body));
    }
    return contents;
}

QDateTime Autosave::recoveryTime() const {
    return QFileInfo(recoveryFile()).lastModified();
}

void Autosave::removeRecovery(const QString& file) {
    if (QFileInfo::exists(file)) QFile::remove(file);
    QDir(file + QStringLiteral(".templates")).removeRecursively();
    QDir(file + QStringLiteral(".templates.new")).removeRecursively();
}

void Autosave::discardRecovery() {
    QString file = recoveryFile();
    m_foreign = false;
    if (file.isEmpty()) return;
    removeRecovery(file);
    m_created.remove(file);
    if (m_written == file) m_written.clear();
}

} // namespace kage::studio::model
