#pragma once

// The one place kage_render includes OpenGL: functions come through libepoxy, which resolves
// them from whatever context the host made current (GLX, EGL or a Qt widget's).
#include <epoxy/gl.h>
