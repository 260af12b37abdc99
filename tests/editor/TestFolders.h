#pragma once

#include <QSettings>
#include <QtTest>

namespace kage::studio::test {

/**
 * Verifies (QVERIFY: call it from a test function, then check QTest::currentTestFailed()) that
 * QSettings and the autosave's state folder of this process, and of any studio it starts, are
 * the test's own: CTest gives each studio test its own XDG_CONFIG_HOME and XDG_STATE_HOME, so
 * clearing them never clears the user's settings or recovery files.
 */
inline void verifyOwnConfigAndState() {
    QVERIFY(qEnvironmentVariableIsSet("XDG_STATE_HOME")); // never the user's own state folder
    QVERIFY(qEnvironmentVariableIsSet("XDG_CONFIG_HOME"));
    QVERIFY(QSettings().fileName().startsWith(qEnvironmentVariable("XDG_CONFIG_HOME")));
}

} // namespace kage::studio::test
