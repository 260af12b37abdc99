// The project browser in a real window (xvfb-run): the packages by kind and the filter, a
// template dragged by its name, and opening another scene from it asks about unsaved changes.
#include "tests/editor/StudioFixture.h"

#include "editor/ui/MainWindow.h"
#include "editor/ui/ProjectBrowser.h"

#include <QApplication>
#include <QLineEdit>
#include <QMessageBox>
#include <QMimeData>
#include <QTreeWidget>
#include <QtTest>

using namespace kage::studio::test;

class ProjectBrowserTest : public StudioFixture {
    Q_OBJECT

public:
    ProjectBrowserTest() : StudioFixture("KageStudioPanelTest") {}

private Q_SLOTS:
    void projectBrowserListsPackagesByKind() {
        auto* browser = m_window->projectBrowser();
        QTreeWidget* tree = browser->view();
        QStringList packages;
        for (int i = 0; i < tree->topLevelItemCount(); ++i)
            packages << tree->topLevelItem(i)->text(0);
        QCOMPARE(packages, (QStringList{"Base", "Reference", "SilenceOfNight"}));
        QTreeWidgetItem* village = browser->findItem("SilenceOfNight/scenes/Village.kscene");
        QVERIFY(village);
        QVERIFY(village->parent()->text(0).startsWith("Scenes"));
        QTreeWidgetItem* guard = browser->findItem("SilenceOfNight/meshes/guard.obj");
        QVERIFY(guard && guard->parent()->text(0).startsWith("Meshes"));
        QTreeWidgetItem* samurai = browser->findItem("SilenceOfNight/Samurai");
        QVERIFY(samurai && samurai->parent()->text(0).startsWith("Templates"));
        // The filter keeps matches (and their package and kind).
        browser->filter()->setText("guard.obj");
        QVERIFY(!guard->isHidden() && !guard->parent()->isHidden());
        QVERIFY(village->isHidden());
        browser->filter()->clear();
        QVERIFY(!village->isHidden());
        // Another asset is described: its file, and a mesh's triangles.
        QString line = browser->describe("SilenceOfNight/meshes/guard.obj", "meshes");
        QVERIFY2(line.contains("guard.obj") && line.contains("triangles"), qPrintable(line));
    }

    void draggingATemplateCarriesItsName() {
        auto* browser = m_window->projectBrowser();
        QTreeWidgetItem* samurai = browser->findItem("SilenceOfNight/Samurai");
        QVERIFY(samurai->flags() & Qt::ItemIsDragEnabled);
        QVERIFY(!(browser->findItem("SilenceOfNight/meshes/guard.obj")->flags() &
                  Qt::ItemIsDragEnabled));
        // The MIME data the tree's drag carries (a real drag cannot be driven under Xvfb).
        QAbstractItemModel* model = browser->view()->model();
        browser->view()->setCurrentItem(samurai);
        QModelIndex index = browser->view()->currentIndex();
        std::unique_ptr<QMimeData> data(model->mimeData({index}));
        QVERIFY(data);
        QVERIFY(data->hasFormat(kage::studio::ui::kTemplateMimeType));
        QCOMPARE(QString::fromUtf8(data->data(kage::studio::ui::kTemplateMimeType)),
                 QString("SilenceOfNight/Samurai"));
    }

    void openingAnotherSceneFromTheBrowserAsksAboutUnsavedChanges() {
        QVERIFY(document().setProperty("Guard1", "Health", "maxHealth", "11"));
        auto* browser = m_window->projectBrowser();
        QTreeWidgetItem* other = browser->findItem("Reference/scenes/Templates.kscene");
        QVERIFY(other);
        QString asked;
        answerNextMessageBox(QMessageBox::Cancel, &asked);
        browser->activate(other);
        QVERIFY(asked.contains("unsaved changes"));
        QCOMPARE(document().scenePackagePath(), QString("SilenceOfNight/scenes/Village.kscene"));
        answerNextMessageBox(QMessageBox::Discard);
        browser->activate(other);
        QCOMPARE(document().scenePackagePath(), QString("Reference/scenes/Templates.kscene"));
        QVERIFY(!document().isModified());
        QString error;
        QVERIFY2(m_window->openScene("SilenceOfNight/scenes/Village.kscene", &error),
                 qPrintable(error));
        QCOMPARE(readAll(m_sceneFile), m_original); // discarded, never written
    }
};

KAGE_STUDIO_TEST_MAIN(ProjectBrowserTest)
#include "ProjectBrowserTest.moc"
