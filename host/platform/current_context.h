// libglvnd lets a thread have an EGL or a GLX context current, never both: eglMakeCurrent
// fails with EGL_BAD_ACCESS while a GLFW (GLX) context is current. So each backend releases
// the other API's current context before making its own current.
#pragma once

namespace tamarin {

// Makes no EGL context current on this thread, if a headless backend's is (egl_headless_backend.cpp).
void release_current_egl_context();

// Makes no GLFW context current on this thread, if a window's is (glfw_window_backend.cpp).
void release_current_window_context();

}  // namespace tamarin
