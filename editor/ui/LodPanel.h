#pragma once

#include "runtime/geometry/Lod.h"

#include <QFutureWatcher>
#include <QString>
#include <QTimer>
#include <QWidget>

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace kage::studio::model {
class Document;
}

namespace kage::studio::ui {

/**
 * The LOD panel: for the selected entity's Mesh component, its levels (the full mesh, then the
 * authored or generated lod1..lod3 meshes) with triangle counts, error estimates (the
 * decimation's for generated levels, a Hausdorff estimate against the full mesh for authored
 * ones, both read in the background) and the switch distances. "Generate" builds the levels in the
 * background with runtime/geometry's decimation by ratio (geometry::generateLod), with a progress
 * bar and Cancel: generateLod's progress callback reports how far the level got and stops it
 * part-way when Cancel is pressed; the job only stores its progress in an atomic, which a timer
 * in the GUI thread shows. "Apply" writes the levels as OBJ files into the project's own package
 * (`<package>/meshes/<mesh>_lodN.obj`, another name if that exists: nothing is overwritten) and
 * sets the lodNMesh / lodNDistance properties in one undo step (the files stay when it is undone);
 * levels a cancelled run did not make are cleared in that step, so no older coarser level is left
 * after the new ones. The distance suggested for a level is where its error projects to under
 * one pixel. A preview distance colours the viewport by the level each entity would use, where
 * the viewport offers it (setLodPreview).
 */
class LodPanel : public QWidget {
    Q_OBJECT
public:
    explicit LodPanel(model::Document& document, QWidget* parent = nullptr);
    ~LodPanel() override;

    /** Called with the preview distance (nullopt: preview off). */
    void setPreviewHandler(std::function<void(std::optional<double>)> handler) {
        m_preview = std::move(handler);
    }

    QString shownEntity() const { return m_entity; }
    QTableWidget* table() const { return m_table; }
    QPushButton* generateButton() const { return m_generate; }
    QPushButton* cancelButton() const { return m_cancel; }
    QPushButton* applyButton() const { return m_apply; }
    QProgressBar* progress() const { return m_progress; }
    QDoubleSpinBox* ratio(int level) const { return m_ratios[level - 1]; }
    bool isRunning() const { return m_watcher.isRunning(); }
    /** Levels of the last finished generation (fewer than asked when cancelled). */
    const std::vector<geometry::LodLevel>& generated() const { return m_generated; }
    bool lastRunCancelled() const { return m_cancelled; }

    /** Starts generating (as the button does); false when no mesh is shown or a job runs. */
    bool generate();
    void cancel();
    /** Writes the generated levels and sets the entity's LOD properties (one undo step). */
    bool apply(QString* error = nullptr);

Q_SIGNALS:
    void statusMessage(const QString& message);
    void generationFinished(bool cancelled);

protected:
    /** Meshes are read only while the panel is seen (a tab behind others reads nothing). */
    void showEvent(QShowEvent* event) override;

private:
    /** The shown entity's meshes read in the background: the full one and the authored levels. */
    struct Analysis {
        QString entity;
        QString basePath;
        std::shared_ptr<geometry::Mesh> base;
        std::map<QString, std::pair<std::size_t, float>> authored; // path → triangles, error
        QString error;
    };
    void analyse();
    struct Result {
        std::vector<geometry::LodLevel> levels;
        bool cancelled = false;
        QString error;
    };
    void showEntity();
    void fillTable();
    QString meshComponent() const;

    model::Document& m_document;
    QString m_entity;
    QLabel* m_title = nullptr;
    QTableWidget* m_table = nullptr;
    QDoubleSpinBox* m_ratios[3] = {};
    QPushButton* m_generate = nullptr;
    QPushButton* m_cancel = nullptr;
    QPushButton* m_apply = nullptr;
    QProgressBar* m_progress = nullptr;
    QCheckBox* m_previewOn = nullptr;
    QDoubleSpinBox* m_previewDistance = nullptr;
    std::function<void(std::optional<double>)> m_preview;

    std::shared_ptr<geometry::Mesh> m_base; // the full mesh of the shown entity
    QString m_basePath;
    std::vector<geometry::LodLevel> m_generated;
    QString m_generatedFor; // entity the generated levels belong to
    bool m_cancelled = false;
    std::shared_ptr<std::atomic<bool>> m_cancelFlag;
    std::shared_ptr<std::atomic<int>> m_progressValue; // written by the job, read by m_poll
    QTimer m_poll;
    QFutureWatcher<Result> m_watcher;
    QFutureWatcher<Analysis> m_analysis;
    std::map<QString, std::pair<std::size_t, float>> m_authored;
    bool m_reanalyse = false; // asked again while one ran
};

} // namespace kage::studio::ui
