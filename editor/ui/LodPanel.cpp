#include "editor/ui/LodPanel.h"

#include "editor/model/Document.h"
#include "editor/model/Text.h"

#include "runtime/core/Log.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/ObjFormat.h"
#include "runtime/io/File.h"

#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <glm/trigonometric.hpp>

namespace kage::studio::ui {

namespace {

/** The camera the suggested switch distances assume: 60° vertical field of view, 1080 pixels high.
 */
constexpr float kFovDegrees = 60.0f;
constexpr float kViewportPixels = 1080.0f;
/** The progress bar's steps for the whole job (all levels). */
constexpr int kProgressSteps = 1000;

std::shared_ptr<geometry::Mesh> loadMesh(const model::Document& document,
                                         const QString& packagePath, QString* error) {
    auto file = document.files().tryResolve(toStd(packagePath));
    if (!file) {
        if (error) *error = QObject::tr("%1 is not in the project's packages").arg(packagePath);
        return nullptr;
    }
    core::Diagnostics diagnostics;
    auto mesh = geometry::importMesh(*file, diagnostics, toStd(packagePath));
    if (!mesh) {
        if (error) *error = toQt(diagnostics.toString()).trimmed();
        return nullptr;
    }
    return std::make_shared<geometry::Mesh>(std::move(*mesh));
}

} // namespace

LodPanel::LodPanel(model::Document& document, QWidget* parent)
    : QWidget(parent), m_document(document) {
    auto* layout = new QVBoxLayout(this);
    m_title = new QLabel(this);
    m_title->setWordWrap(true);
    layout->addWidget(m_title);
    m_table = new QTableWidget(0, 5, this);
    m_table->setObjectName("lodTable");
    m_table->setHorizontalHeaderLabels(
        {tr("Level"), tr("Mesh"), tr("Triangles"), tr("Error"), tr("Distance")});
    m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    layout->addWidget(m_table, 1);

    auto* form = new QFormLayout;
    auto* ratios = new QHBoxLayout;
    const double defaults[3] = {0.5, 0.25, 0.1};
    for (int i = 0; i < 3; ++i) {
        m_ratios[i] = new QDoubleSpinBox(this);
        m_ratios[i]->setRange(0.001, 1.0);
        m_ratios[i]->setDecimals(3);
        m_ratios[i]->setSingleStep(0.05);
        m_ratios[i]->setValue(defaults[i]);
        m_ratios[i]->setPrefix(tr("lod%1 ").arg(i + 1));
        m_ratios[i]->setToolTip(
            tr("Fraction of the full mesh's triangles level %1 keeps").arg(i + 1));
        ratios->addWidget(m_ratios[i]);
    }
    form->addRow(tr("Ratios"), ratios);
    auto* buttons = new QHBoxLayout;
    m_generate = new QPushButton(tr("Generate"), this);
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setEnabled(false);
    m_apply = new QPushButton(tr("Apply"), this);
    m_apply->setEnabled(false);
    m_apply->setToolTip(
        tr("Write the generated levels beside the mesh and set the entity's LOD properties"));
    buttons->addWidget(m_generate);
    buttons->addWidget(m_cancel);
    buttons->addWidget(m_apply);
    form->addRow(buttons);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, kProgressSteps);
    m_progress->setValue(0);
    m_progress->setFormat(tr("%p%"));
    form->addRow(m_progress);
    auto* preview = new QHBoxLayout;
    m_previewOn = new QCheckBox(tr("Preview at"), this);
    m_previewDistance = new QDoubleSpinBox(this);
    m_previewDistance->setRange(0, 100000);
    m_previewDistance->setSuffix(tr(" m"));
    m_previewDistance->setValue(30);
    preview->addWidget(m_previewOn);
    preview->addWidget(m_previewDistance, 1);
    form->addRow(tr("LOD preview"), preview);
    layout->addLayout(form);

    auto previewChanged = [this] {
        if (m_preview)
            m_preview(m_previewOn->isChecked() ? std::optional<double>(m_previewDistance->value())
                                               : std::nullopt);
    };
    connect(m_previewOn, &QCheckBox::toggled, this, previewChanged);
    connect(m_previewDistance, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this, previewChanged] {
                if (m_previewOn->isChecked()) previewChanged();
            });
    connect(m_generate, &QPushButton::clicked, this, [this] { generate(); });
    connect(m_cancel, &QPushButton::clicked, this, &LodPanel::cancel);
    connect(m_apply, &QPushButton::clicked, this, [this] {
        QString error;
        if (!apply(&error)) Q_EMIT statusMessage(error);
    });
    connect(&m_watcher, &QFutureWatcher<Result>::finished, this, [this] {
        Result result = m_watcher.result();
        m_poll.stop();
        if (!result.cancelled && result.error.isEmpty()) m_progress->setValue(kProgressSteps);
        m_cancelled = result.cancelled;
        m_generated = std::move(result.levels);
        m_cancel->setEnabled(false);
        m_generate->setEnabled(!meshComponent().isEmpty());
        m_apply->setEnabled(!m_generated.empty() && m_generatedFor == m_entity);
        QString message =
            !result.error.isEmpty() ? result.error
            : m_cancelled ? tr("LOD generation cancelled after %1 level(s)").arg(m_generated.size())
                          : tr("Generated %1 LOD levels").arg(m_generated.size());
        Q_EMIT statusMessage(message);
        fillTable();
        Q_EMIT generationFinished(m_cancelled);
    });
    connect(&m_document, &model::Document::selectionChanged, this, &LodPanel::showEntity);
    connect(&m_document, &model::Document::opened, this, [this] {
        // Another project: an entity of the same name is another entity with other meshes.
        if (m_cancelFlag) m_cancelFlag->store(true);
        m_entity.clear();
        m_base.reset();
        m_generatedFor.clear();
        showEntity();
    });
    // The worker only counts; the bar is moved here, in the GUI thread.
    m_poll.setInterval(50);
    connect(&m_poll, &QTimer::timeout, this, [this] {
        if (m_progressValue) m_progress->setValue(m_progressValue->load());
    });
    connect(&m_document, &model::Document::entityChanged, this, [this](const QString& name) {
        if (name != m_entity) return;
        QString component = meshComponent();
        if (!component.isEmpty() &&
            m_document.valueText(m_entity, component, "mesh") != m_basePath) {
            m_base.reset();         // another mesh: read it again
            m_generatedFor.clear(); // levels generated from the old mesh do not fit
            showEntity();
            return;
        }
        analyse(); // an authored level may have changed
        if (!isRunning()) fillTable();
    });
    connect(&m_analysis, &QFutureWatcher<Analysis>::finished, this, [this] {
        Analysis analysis = m_analysis.result();
        if (m_reanalyse || analysis.entity != m_entity || analysis.basePath != m_basePath) {
            analyse(); // the selection moved on while it ran
            return;
        }
        if (!m_base && analysis.base) m_base = analysis.base;
        m_authored = std::move(analysis.authored);
        if (!analysis.error.isEmpty()) Q_EMIT statusMessage(analysis.error);
        if (!isRunning()) fillTable();
    });
    showEntity();
}

LodPanel::~LodPanel() {
    // The job must not outlive the panel: stop it at its next level and wait.
    if (m_cancelFlag) m_cancelFlag->store(true);
    m_watcher.waitForFinished();
    m_analysis.waitForFinished();
}

void LodPanel::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    analyse();
}

void LodPanel::analyse() {
    QString component = meshComponent();
    if (m_analysis.isRunning()) {
        m_reanalyse = true;
        return;
    }
    m_reanalyse = false;
    if (component.isEmpty() || m_basePath.isEmpty() || !isVisible()) return;
    auto file = m_document.files().tryResolve(toStd(m_basePath));
    if (!file) return;
    std::vector<std::pair<QString, std::string>> levels; // package path, file
    for (int level = 1; level <= 3; ++level) {
        QString path =
            m_document.valueText(m_entity, component, QStringLiteral("lod%1Mesh").arg(level));
        if (path.isEmpty()) continue;
        if (auto levelFile = m_document.files().tryResolve(toStd(path)))
            levels.push_back({path, *levelFile});
    }
    std::shared_ptr<geometry::Mesh> known = m_base;
    QString entity = m_entity, basePath = m_basePath;
    std::string baseFile = *file;
    m_analysis.setFuture(QtConcurrent::run([entity, basePath, baseFile, levels, known] {
        Analysis analysis{entity, basePath, known, {}, {}};
        core::Diagnostics diagnostics;
        if (!analysis.base) {
            if (auto mesh = geometry::importMesh(baseFile, diagnostics, toStd(basePath)))
                analysis.base = std::make_shared<geometry::Mesh>(std::move(*mesh));
            else
                analysis.error = QObject::tr("Cannot load %1: %2")
                                     .arg(basePath, toQt(diagnostics.toString()).trimmed());
        }
        for (const auto& [path, levelFile] : levels) {
            core::Diagnostics levelDiagnostics;
            auto mesh = geometry::importMesh(levelFile, levelDiagnostics, toStd(path));
            if (!mesh) continue;
            float error =
                analysis.base ? geometry::hausdorffDistance(*analysis.base, *mesh, 20000) : -1.0f;
            analysis.authored[path] = {mesh->triangleCount(), error};
        }
        return analysis;
    }));
}

QString LodPanel::meshComponent() const {
    for (const model::ComponentInfo& c : m_document.components(m_entity))
        if (c.typeName == QLatin1String("Mesh")) return c.name;
    return {};
}

void LodPanel::showEntity() {
    QString entity = m_document.currentEntity();
    if (entity == m_entity && m_base) return;
    m_entity = entity;
    m_base.reset();
    m_basePath.clear();
    QString component = meshComponent();
    if (component.isEmpty()) {
        m_title->setText(m_entity.isEmpty() ? tr("Select an entity with a Mesh component.")
                                            : tr("%1 has no Mesh component.").arg(m_entity));
    } else {
        m_basePath = m_document.valueText(m_entity, component, "mesh");
        m_title->setText(
            tr("<b>%1</b> — %2").arg(m_entity.toHtmlEscaped(), m_basePath.toHtmlEscaped()));
    }
    m_generate->setEnabled(!component.isEmpty() && !m_basePath.isEmpty() && !isRunning());
    m_apply->setEnabled(!m_generated.empty() && m_generatedFor == m_entity && !isRunning());
    m_authored.clear();
    fillTable();
    analyse();
}

void LodPanel::fillTable() {
    m_table->setRowCount(0);
    QString component = meshComponent();
    if (component.isEmpty()) return;
    bool generatedHere = m_generatedFor == m_entity && !m_generated.empty();
    auto addRow = [this](const QString& level, const QString& mesh, const QString& triangles,
                         const QString& error, const QString& distance) {
        int row = m_table->rowCount();
        m_table->insertRow(row);
        const QString cells[5] = {level, mesh, triangles, error, distance};
        for (int c = 0; c < 5; ++c)
            m_table->setItem(row, c, new QTableWidgetItem(cells[c]));
    };
    QString baseTriangles = m_base ? QString::number(m_base->triangleCount()) : tr("(reading…)");
    addRow(tr("0 (full)"), m_basePath, baseTriangles, QStringLiteral("0"), QStringLiteral("0"));
    for (int level = 1; level <= 3; ++level) {
        QString n = QString::number(level);
        if (generatedHere && std::size_t(level) <= m_generated.size()) {
            const geometry::LodLevel& l = m_generated[std::size_t(level - 1)];
            float distance = geometry::lodSwitchDistance(
                l.geometricError, 1.0f, glm::radians(kFovDegrees), kViewportPixels);
            addRow(tr("%1 (generated)").arg(level),
                   tr("ratio %1").arg(m_ratios[level - 1]->value()),
                   QString::number(l.mesh.triangleCount()),
                   QStringLiteral("%1 (%2%)")
                       .arg(l.geometricError, 0, 'g', 3)
                       .arg(l.relativeError * 100.0, 0, 'f', 2),
                   QString::number(distance, 'f', 1));
            continue;
        }
        QString mesh = m_document.valueText(m_entity, component, "lod" + n + "Mesh");
        QString distance = m_document.valueText(m_entity, component, "lod" + n + "Distance");
        if (mesh.isEmpty())
            addRow(tr("%1").arg(level), tr("(none)"), QString(), QString(), distance);
        else if (auto it = m_authored.find(mesh); it != m_authored.end())
            addRow(tr("%1 (authored)").arg(level), mesh, QString::number(it->second.first),
                   it->second.second >= 0 ? QString::number(it->second.second, 'g', 3) : QString(),
                   distance);
        else
            addRow(tr("%1 (authored)").arg(level), mesh, tr("(reading…)"), QString(), distance);
    }
}

bool LodPanel::generate() {
    if (isRunning() || m_entity.isEmpty() || m_basePath.isEmpty()) return false;
    if (!m_base) {
        QString error;
        m_base = loadMesh(m_document, m_basePath, &error);
        if (!m_base) {
            Q_EMIT statusMessage(tr("Cannot load %1: %2").arg(m_basePath, error));
            return false;
        }
    }
    m_generated.clear();
    m_generatedFor = m_entity;
    m_cancelled = false;
    m_cancelFlag = std::make_shared<std::atomic<bool>>(false);
    std::vector<float> ratios;
    for (QDoubleSpinBox* spin : m_ratios)
        ratios.push_back(float(spin->value()));
    m_progress->setRange(0, kProgressSteps);
    m_progress->setValue(0);
    m_progressValue = std::make_shared<std::atomic<int>>(0);
    m_poll.start();
    m_generate->setEnabled(false);
    m_apply->setEnabled(false);
    m_cancel->setEnabled(true);
    std::shared_ptr<const geometry::Mesh> base = m_base;
    std::shared_ptr<std::atomic<bool>> cancel = m_cancelFlag;
    std::shared_ptr<std::atomic<int>> progress = m_progressValue;
    m_watcher.setFuture(QtConcurrent::run([base, cancel, ratios, progress] {
        Result result;
        // generateLod reports its progress and is asked to go on every few hundred collapses:
        // Cancel stops the level being built, not only the ones after it.
        const double levels = double(ratios.size());
        for (std::size_t i = 0; i < ratios.size(); ++i) {
            if (cancel->load()) {
                result.cancelled = true;
                break;
            }
            geometry::LodOptions options{};
            options.ratio = ratios[i];
            options.progress = [&](float fraction) {
                progress->store(int((double(i) + double(fraction)) / levels * kProgressSteps));
                return !cancel->load();
            };
            try {
                geometry::LodLevel level = geometry::generateLod(*base, options);
                if (level.cancelled) {
                    result.cancelled = true;
                    break;
                }
                result.levels.push_back(std::move(level));
            } catch (const std::exception& e) {
                result.error = QObject::tr("LOD generation failed: %1").arg(e.what());
                break;
            }
        }
        if (cancel->load() && result.levels.size() < ratios.size()) result.cancelled = true;
        return result;
    }));
    Q_EMIT statusMessage(tr("Generating LOD levels of %1…").arg(m_basePath));
    fillTable();
    return true;
}

void LodPanel::cancel() {
    if (m_cancelFlag) m_cancelFlag->store(true);
    m_cancel->setEnabled(false);
}

bool LodPanel::apply(QString* error) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    if (m_generated.empty() || m_generatedFor != m_entity) return fail(tr("Generate levels first"));
    QString component = meshComponent();
    auto file = m_document.files().tryResolve(toStd(m_basePath));
    auto packagePath = m_basePath;
    if (component.isEmpty() || !file) return fail(tr("%1 has no loadable mesh").arg(m_entity));
    QFileInfo base(toQt(*file));
    // Written into the project's own package (never a dependency such as Base), under names no
    // file has yet: an authored level is never overwritten.
    const std::vector<std::string>& packages = m_document.project().packages;
    if (packages.empty()) return fail(tr("The project has no package to write levels into"));
    QString ownPackage = toQt(packages.back());
    auto ownFolder = m_document.files().packageFolder(packages.back());
    if (!ownFolder) return fail(tr("No folder for package %1").arg(ownPackage));
    QString folderPath = ownPackage + QStringLiteral("/meshes");
    QString folder = toQt(*ownFolder) + QStringLiteral("/meshes");
    std::vector<std::pair<QString, QString>> files;      // file, text
    std::vector<std::pair<QString, QString>> properties; // name, value
    for (std::size_t i = 0; i < m_generated.size(); ++i) {
        QString n = QString::number(i + 1);
        QString name = QStringLiteral("%1_lod%2.obj").arg(base.completeBaseName(), n);
        for (int k = 2; QFileInfo::exists(folder + QLatin1Char('/') + name) ||
                        m_document.files().exists(toStd(folderPath + QLatin1Char('/') + name));
             ++k)
            name = QStringLiteral("%1_lod%2_%3.obj").arg(base.completeBaseName(), n).arg(k);
        files.push_back(
            {folder + QLatin1Char('/') + name, toQt(geometry::writeObj(m_generated[i].mesh))});
        float distance = geometry::lodSwitchDistance(m_generated[i].geometricError, 1.0f,
                                                     glm::radians(kFovDegrees), kViewportPixels);
        // Distances must grow with the level; a coarse level with a tiny error still comes later.
        float previous = properties.empty() ? 0.0f : properties.back().second.toFloat();
        distance = std::max(distance, previous + 1.0f);
        properties.push_back(
            {QStringLiteral("lod%1Mesh").arg(n), folderPath + QLatin1Char('/') + name});
        properties.push_back(
            {QStringLiteral("lod%1Distance").arg(n), QString::number(std::ceil(distance), 'f', 0)});
    }
    QDir().mkpath(folder);
    for (const auto& [path, text] : files) {
        std::string message;
        if (!io::writeFileAtomically(toStd(path), toStd(text), &message))
            return fail(tr("Cannot write %1: %2").arg(path, toQt(message)));
    }
    model::UndoStack& undo = m_document.undoStack();
    undo.beginMacro(tr("Apply %1 LOD levels to %2").arg(m_generated.size()).arg(m_entity));
    QString message;
    bool ok = true;
    for (const auto& [property, value] : properties)
        ok = m_document.setProperty(m_entity, component, property, value, &message) && ok;
    // Fewer levels than three (a cancelled run): the later authored ones go in the same step, or
    // the game would draw an old coarser mesh after a new one, from a distance below the new
    // one's. No override of them is left (an empty mesh only when a template gives one).
    for (std::size_t level = m_generated.size() + 1; level <= 3; ++level) {
        QString mesh = QStringLiteral("lod%1Mesh").arg(level);
        m_document.resetProperty(m_entity, component, mesh);
        if (!m_document.valueText(m_entity, component, mesh).isEmpty())
            ok = m_document.setProperty(m_entity, component, mesh, {}, &message) && ok;
        m_document.resetProperty(m_entity, component, QStringLiteral("lod%1Distance").arg(level));
    }
    undo.endMacro();
    if (!ok) return fail(message);
    m_generatedFor.clear(); // applied: the levels are the entity's authored ones now
    m_apply->setEnabled(false);
    fillTable();
    core::log(core::LogLevel::Info, "studio",
              "wrote " + std::to_string(m_generated.size()) + " LOD levels of " +
                  toStd(m_basePath));
    Q_EMIT statusMessage(tr("Applied %1 LOD levels to %2").arg(m_generated.size()).arg(m_entity));
    return true;
}

} // namespace kage::studio::ui
