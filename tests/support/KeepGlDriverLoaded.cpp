// Linked into every executable of the sanitizer build (CMakeLists.txt, KAGE_SANITIZE).
//
// LeakSanitizer names the module of each leaked allocation when the process exits. Mesa's GL
// driver is unloaded before that (libglvnd and the DRI loader dlclose it), so its allocations
// would come from an unknown module that no suppression can name, and the GL tests could only
// run without leak detection. Opening the driver's libraries once with RTLD_NODELETE keeps
// them mapped for the process's life, so tests/lsan-system.supp names them (never Kage code).
// A library that is not installed is skipped.

#include <dlfcn.h>

namespace {

__attribute__((constructor)) void keepGlDriverLoaded() {
    const char* libraries[] = {
        "libGLX_mesa.so.0",
        "libEGL_mesa.so.0",
        "libglapi.so.0",
        "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so",
    };
    for (const char* library : libraries)
        dlopen(library, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
}

} // namespace
