#pragma once

#include <string>

namespace kage::render::test {

/**
 * An OpenGL 3.3 core context with no window: EGL on Mesa's surfaceless platform
 * (EGL_PLATFORM_SURFACELESS_MESA, llvmpipe without a GPU), so render tests run without X.
 * It renders into its own framebuffer object of the requested size (RGBA8 + depth), which
 * stays bound.
 */
class EglContext {
public:
    EglContext(int width, int height);
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    bool ok() const { return m_ok; }
    const std::string& error() const { return m_error; }
    void resize(int width, int height);

private:
    void* m_display = nullptr;
    void* m_context = nullptr;
    unsigned m_framebuffer = 0, m_colour = 0, m_depth = 0;
    bool m_ok = false;
    std::string m_error;
};

} // namespace kage::render::test
