// kage-studio [PROJECT] [--screenshot FILE]
#include "editor/ui/Studio.h"

#include <QApplication>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(
        QVTKOpenGLNativeWidget::defaultFormat()); // before the QApplication
    QApplication app(argc, argv);
    return kage::studio::ui::runStudio(app);
}
