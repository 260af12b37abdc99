#pragma once

#include <QDateTime>
#include <QObject>
#include <QSet>
#include <QString>
#include <QTimer>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kage::studio::model {

class Document;

/**
 * No lost work: every interval (60 s; the QSettings value `autosave/intervalSeconds`, or the
 * environment's KAGE_AUTOSAVE_INTERVAL_MS, which tests shorten) a modified document's scene is
 * written atomically to a recovery file in the user's state folder (`$XDG_STATE_HOME/kage/`,
 * default `~/.local/state/kage/`), named after the document. The file is never written over the
 * document itself, survives the studio quitting or crashing, and is removed once the document is
 * saved or the user declines to recover it; undoing back to what is on disk removes only a
 * file this session made. Templates edited in the session are autosaved beside it
 * (templatesFolder()), written as a whole new folder that then replaces the old one atomically. At
 * the next start the studio finds it (hasRecovery) and offers it (Document::applyRecovery). \code
 * Autosave autosave(document);
 * if (autosave.hasRecovery()) document.applyRecovery(*autosave.recoveryText());
 * \endcode
 */
class Autosave : public QObject {
    Q_OBJECT
public:
    explicit Autosave(Document& document, QObject* parent = nullptr);

    /** `$XDG_STATE_HOME/kage`, else `~/.local/state/kage`. */
    static QString stateDirectory();
    /** The recovery file of a scene file: `<state>/<scene>-<hash of its absolute
     * path>.kscene.recovery`. */
    static QString recoveryFileFor(const QString& sceneFile);
    QString recoveryFile() const;
    /** Edited templates are autosaved beside it, one file each: `<recovery file>.templates/`. */
    QString templatesFolder() const;

    int intervalMs() const { return m_timer.interval(); }
    void setIntervalMs(int milliseconds);

    /** Writes the recovery file when the document changed since it was saved or last autosaved. */
    bool autosaveNow(QString* error = nullptr);
    bool hasRecovery() const;
    std::optional<std::string> recoveryText() const;
    /** The autosaved templates: qualified name and canonical text. */
    std::vector<std::pair<QString, std::string>> recoveredTemplates() const;
    QDateTime recoveryTime() const;
    /** Removes the recovery file (the document was saved, or the user declined it). */
    void discardRecovery();
    /** Removes the recovery file of `sceneFile` and its templates, whoever wrote them. */
    static void removeRecoveryOf(const QString& sceneFile) {
        removeRecovery(recoveryFileFor(sceneFile));
    }

Q_SIGNALS:
    void autosaved(const QString& file);

private:
    /** Removes a recovery file and its templates folder. */
    static void removeRecovery(const QString& file);

    Document& m_document;
    QTimer m_timer;
    bool m_changedSinceAutosave = false;
    QString m_written;       // the recovery file this session last wrote (Save As renames)
    QSet<QString> m_created; // recovery files this session made (none was there before)
};

} // namespace kage::studio::model
