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
 * environment's KAGE_AUTOSAVE_INTERVAL_MS, which tests shorten) a modified document is written
 * atomically to a recovery file in the user's state folder (`$XDG_STATE_HOME/kage/`, default
 * `~/.local/state/kage/`), named after the document. One file holds the scene and every
 * template edited in the session (see RecoveryContents), so a crash at any moment leaves either
 * the previous autosave or the new one, never a scene paired with other templates. The file is
 * never written over the document itself, survives the studio quitting or crashing, and is
 * removed once the document is saved or the user declines to recover it; undoing back to what
 * is on disk removes only a file this session made. A recovery that was there when the
 * document opened and was neither recovered nor declined (kept for later, or refused) is never
 * written over: the first autosave moves it aside to `<file>.previous-<time>` and logs where.
 * At the next start the studio finds it (hasRecovery) and offers it (Document::applyRecovery).
 * \code
 * Autosave autosave(document);
 * if (auto kept = autosave.readRecovery()) document.applyRecovery(kept->scene, &error,
 * kept->templates); \endcode
 */
/** What a recovery file holds. */
struct RecoveryContents {
    std::string scene; // the scene, canonical text
    std::vector<std::pair<QString, std::string>>
        templates; // edited templates: qualified name, text
    /** The user closed the document choosing not to save these changes (the file is kept all the
     *  same: a recovery survives a clean quit), so the next offer does not default to recovering.
     */
    bool discarded = false;
};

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

    int intervalMs() const { return m_timer.interval(); }
    void setIntervalMs(int milliseconds);

    /** Writes the recovery file when the document changed since it was saved or last autosaved. */
    bool autosaveNow(QString* error = nullptr);
    /** The user closes the modified document without saving: this session's autosave, if there
     *  is one, is brought up to date and marked as discarded, so the next start asks with "No"
     *  as the default. */
    void keepDiscarded();
    bool hasRecovery() const;
    /** The recovery file's contents (also the format of earlier versions: a bare scene file
     *  with a `.templates/` folder beside it); nullopt when there is none or it cannot be read. */
    std::optional<RecoveryContents> readRecovery() const;
    QDateTime recoveryTime() const;
    /** The recovery that was there at open is now the document's (it was recovered). */
    void adoptRecovery() { m_foreign = false; }
    /** Removes the recovery file (the document was saved, or the user declined it). */
    void discardRecovery();

    /** The file format: `KAGE-RECOVERY 1`, optional `discarded`, then length-prefixed sections
     *  (`scene N` / `template NAME N`, N bytes, a newline). */
    static std::string encode(const RecoveryContents& contents);
    static std::optional<RecoveryContents> decode(const std::string& text);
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
    bool write(bool discarded, QString* error);

    bool m_changedSinceAutosave = false;
    bool m_foreign = false;  // a recovery was there at open, neither recovered nor declined
    QString m_written;       // the recovery file this session last wrote (Save As renames)
    QSet<QString> m_created; // recovery files this session made (none was there before)
};

} // namespace kage::studio::model
