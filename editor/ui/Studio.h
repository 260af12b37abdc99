#pragma once

class QApplication;

namespace kage::studio::ui {

/**
 * Runs Kage Studio: `kage-studio [PROJECT] [--screenshot FILE]`. With no PROJECT it opens the
 * bundled demo (projects/SilenceOfNight under io::dataRoot()). With --screenshot it waits until
 * the window is exposed and the 3D view has rendered, writes the window as a PNG and returns.
 * Returns the process exit code: 0 on success, 1 on bad input (a project that does not open, a
 * PNG that cannot be written), 2 on bad usage.
 */
int runStudio(QApplication& app);

} // namespace kage::studio::ui
