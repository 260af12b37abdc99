// kage-studio --screenshot: the PNG is written once the window has rendered, and shows a scene.
#include "TestFolders.h"

#include <QColor>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <set>

class ScreenshotTest : public QObject {
    Q_OBJECT

    static int run(const QStringList& arguments, QByteArray* errors = nullptr) {
        QProcess studio;
        studio.start(KAGE_STUDIO_EXE, arguments);
        if (!studio.waitForFinished(90000)) {
            studio.kill();
            return -1;
        }
        if (errors) *errors = studio.readAllStandardError();
        return studio.exitStatus() == QProcess::NormalExit ? studio.exitCode() : -1;
    }

private Q_SLOTS:
    // The studios it starts keep their settings (recent projects, layout) in the test's own
    // folders.
    void initTestCase() { kage::studio::test::verifyOwnConfigAndState(); }

    void writesAPngOfTheRenderedWindow() {
        QTemporaryDir dir;
        QString file = dir.filePath("studio.png");
        QByteArray errors;
        QCOMPARE(run({"--screenshot", file}, &errors), 0);
        QVERIFY2(QFileInfo::exists(file), errors.constData());
        QImage image(file);
        QVERIFY(!image.isNull());
        QVERIFY(image.width() >= 800 && image.height() >= 500);
        // Not black, not one colour: count bright pixels and distinct colours over a grid of
        // samples.
        int bright = 0, samples = 0;
        std::set<QRgb> colours;
        for (int y = 0; y < image.height(); y += 7)
            for (int x = 0; x < image.width(); x += 7) {
                QColor c = image.pixelColor(x, y);
                ++samples;
                if (c.lightness() > 40) ++bright;
                colours.insert(c.rgb());
            }
        QVERIFY2(bright > samples / 10,
                 qPrintable(QString("%1 bright of %2").arg(bright).arg(samples)));
        QVERIFY(colours.size() > 50);
        // The 3D view in the middle drew the scene: its centre region is not a flat background.
        std::set<QRgb> middle;
        for (int y = image.height() / 3; y < 2 * image.height() / 3; y += 3)
            for (int x = image.width() / 3; x < 2 * image.width() / 3; x += 3)
                middle.insert(image.pixel(x, y));
        QVERIFY2(middle.size() > 20,
                 qPrintable(QString("%1 colours in the view").arg(middle.size())));
    }

    void badInputAndUsage() {
        QCOMPARE(run({"/no/such/project", "--screenshot", "/tmp/never.png"}), 1);
        QCOMPARE(run({"--no-such-option"}), 2);
        QCOMPARE(run({"--help"}), 0);
    }
};

QTEST_GUILESS_MAIN(ScreenshotTest)
#include "ScreenshotTest.moc"
