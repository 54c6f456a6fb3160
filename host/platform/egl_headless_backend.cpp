// The headless backend: an OpenGL context on EGL with no window system at all, rendering into
// framebuffer objects only. libepoxy dispatches both the EGL and the GL calls.
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "platform/gl_backend.h"
#include "platform/current_context.h"
#include "platform/gl_context_check.h"

namespace tamarin {
namespace {

bool has_extension(const char* list, std::string_view name) {
    if (list == nullptr) return false;
    std::string_view rest(list);
    while (!rest.empty()) {
        const auto space = rest.find(' ');
        if (rest.substr(0, space) == name) return true;
        if (space == std::string_view::npos) break;
        rest.remove_prefix(space + 1);
    }
    return false;
}

std::string egl_error_name(EGLint code) {
    switch (code) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    case EGL_BAD_DEVICE_EXT: return "EGL_BAD_DEVICE_EXT";
    default: {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "EGL error 0x%04x", static_cast<unsigned>(code));
        return buffer;
    }
    }
}

std::string last_egl_error() { return egl_error_name(eglGetError()); }

// eglTerminate is not reference-counted and an EGLDisplay is a per-process singleton per
// platform, so one backend terminating the display would break every other live backend.
std::mutex& display_mutex() {
    static std::mutex mutex;
    return mutex;
}

std::map<EGLDisplay, int>& display_refs() {
    static std::map<EGLDisplay, int> refs;
    return refs;
}

// EGL_SUCCESS, or the error eglInitialize raised.
EGLint acquire_display(EGLDisplay display) {
    std::lock_guard lock(display_mutex());
    int& refs = display_refs()[display];
    if (refs == 0) {
        EGLint major = 0;
        EGLint minor = 0;
        if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
            display_refs().erase(display);
            return eglGetError();
        }
    }
    ++refs;
    return EGL_SUCCESS;
}

void release_display(EGLDisplay display) {
    std::lock_guard lock(display_mutex());
    const auto it = display_refs().find(display);
    if (it == display_refs().end()) return;
    if (--it->second == 0) {
        eglTerminate(display);
        display_refs().erase(it);
    }
}

// One way to reach a display: Mesa's surfaceless platform or one EGL device.
struct DisplayCandidate {
    EGLenum platform = EGL_NONE;
    void* native = nullptr;  // EGLDeviceEXT for the device platform
    std::string name;        // "EGL surfaceless" / "EGL device"
};

class EglHeadlessBackend final : public GlBackend {
public:
    // Takes over one reference on the already initialised display.
    EglHeadlessBackend(EGLDisplay display, GlProfile profile)
        : m_display(display), m_profile(profile) {}

    ~EglHeadlessBackend() override {
        if (m_context != EGL_NO_CONTEXT) {
            // Only unbind our own context: another backend may be the current one.
            if (eglGetCurrentContext() == m_context) {
                eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            }
            eglDestroyContext(m_display, m_context);
        }
        if (m_surface != EGL_NO_SURFACE) eglDestroySurface(m_display, m_surface);
        release_display(m_display);
    }

    // Creates the context and makes it current; the error names what failed on which display.
    Status create_context(const DisplayCandidate& candidate, const GlContextRequest& request) {
        const std::string failure = "cannot create " + context_name(request) + " on " +
                                    candidate.name + ": ";
        if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
            return Diagnostic::error(candidate.name + " has no desktop OpenGL: " +
                                     last_egl_error());
        }
        const char* extensions = eglQueryString(m_display, EGL_EXTENSIONS);
        const bool surfaceless = has_extension(extensions, "EGL_KHR_surfaceless_context");
        const bool no_config = has_extension(extensions, "EGL_KHR_no_config_context") ||
                               has_extension(extensions, "EGL_MESA_configless_context");

        EGLConfig config = EGL_NO_CONFIG_KHR;
        if (!surfaceless || !no_config) {
            // A context needs a config unless configless contexts exist, and a 1×1 pbuffer to
            // be current on unless surfaceless contexts exist.
            const EGLint config_attributes[] = {
                EGL_SURFACE_TYPE, surfaceless ? 0 : EGL_PBUFFER_BIT,
                EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                EGL_NONE};
            EGLint count = 0;
            if (eglChooseConfig(m_display, config_attributes, &config, 1, &count) != EGL_TRUE ||
                count < 1) {
                return Diagnostic::error(failure + "no OpenGL config" +
                                         (surfaceless ? "" : " with pbuffers"));
            }
            if (!surfaceless) {
                const EGLint pbuffer_attributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
                m_surface = eglCreatePbufferSurface(m_display, config, pbuffer_attributes);
                if (m_surface == EGL_NO_SURFACE) {
                    return Diagnostic::error(failure + "cannot create a pbuffer: " +
                                             last_egl_error());
                }
            }
        }

        std::vector<EGLint> attributes = {EGL_CONTEXT_MAJOR_VERSION_KHR, request.major,
                                          EGL_CONTEXT_MINOR_VERSION_KHR, request.minor};
        if (has_profiles(request)) {
            attributes.push_back(EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR);
            attributes.push_back(request.profile == GlProfile::core
                                     ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR
                                     : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT_KHR);
        }
        if (request.debug) {
            attributes.push_back(EGL_CONTEXT_FLAGS_KHR);
            attributes.push_back(EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR);
        }
        attributes.push_back(EGL_NONE);
        m_context = eglCreateContext(m_display, config, EGL_NO_CONTEXT, attributes.data());
        if (m_context == EGL_NO_CONTEXT) return Diagnostic::error(failure + last_egl_error());
        release_current_window_context();
        if (eglMakeCurrent(m_display, m_surface, m_surface, m_context) != EGL_TRUE) {
            return Diagnostic::error(failure + "eglMakeCurrent: " + last_egl_error());
        }

        if (const std::string problem = check_current_context(request); !problem.empty()) {
            return Diagnostic::error(failure + problem);
        }
        m_description = candidate.name + ": " + current_gl_string(GL_RENDERER) + ", OpenGL " +
                        current_gl_string(GL_VERSION);
        return ok_status();
    }

    std::string description() const override { return m_description; }
    GlProfile profile() const override { return m_profile; }

    void make_current() override {
        release_current_window_context();
        eglBindAPI(EGL_OPENGL_API);
        eglMakeCurrent(m_display, m_surface, m_surface, m_context);
    }

    bool has_window() const override { return false; }
    void framebuffer_size(int& width, int& height) const override {
        width = 0;
        height = 0;
    }
    void present() override {}
    bool should_close() const override { return false; }
    void wait_events(double) override {}
    void set_title(const std::string&) override {}
    void set_callbacks(WindowCallbacks) override {}

private:
    EGLDisplay m_display;
    EGLContext m_context = EGL_NO_CONTEXT;
    EGLSurface m_surface = EGL_NO_SURFACE;  // a 1×1 pbuffer where surfaceless contexts are not
    GlProfile m_profile;
    std::string m_description;
};

std::vector<DisplayCandidate> find_candidates(HeadlessPlatform platform) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    // eglGetPlatformDisplayEXT itself comes with EGL_EXT_platform_base.
    const bool platform_base = has_extension(client, "EGL_EXT_platform_base");
    const bool surfaceless =
        platform_base && has_extension(client, "EGL_MESA_platform_surfaceless");
    const bool device = platform_base && has_extension(client, "EGL_EXT_platform_device") &&
                        (has_extension(client, "EGL_EXT_device_enumeration") ||
                         has_extension(client, "EGL_EXT_device_base"));
    const bool device_query = has_extension(client, "EGL_EXT_device_query") ||
                              has_extension(client, "EGL_EXT_device_base");

    std::vector<DisplayCandidate> hardware_devices;
    std::vector<DisplayCandidate> software_devices;
    if (device && platform != HeadlessPlatform::surfaceless) {
        EGLint count = 0;
        if (eglQueryDevicesEXT(0, nullptr, &count) == EGL_TRUE && count > 0) {
            std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
            eglQueryDevicesEXT(count, devices.data(), &count);
            devices.resize(static_cast<std::size_t>(count));
            for (EGLDeviceEXT handle : devices) {
                // Mesa marks its llvmpipe device; without device queries we cannot tell.
                const bool software =
                    !device_query ||
                    has_extension(eglQueryDeviceStringEXT(handle, EGL_EXTENSIONS),
                                  "EGL_MESA_device_software");
                (software ? software_devices : hardware_devices)
                    .push_back({EGL_PLATFORM_DEVICE_EXT, handle, "EGL device"});
            }
        }
    }

    std::vector<DisplayCandidate> candidates = std::move(hardware_devices);
    if (surfaceless && platform != HeadlessPlatform::device) {
        candidates.push_back({EGL_PLATFORM_SURFACELESS_MESA, nullptr, "EGL surfaceless"});
    }
    for (auto& candidate : software_devices) candidates.push_back(std::move(candidate));
    return candidates;
}

// --device N: the Nth EGL device, whatever it is (tamarin devices lists them in this order).
Expected<DisplayCandidate> egl_device_candidate(int index) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_EXT_platform_device") || !has_extension(client, "EGL_EXT_device_enumeration"))
        return Diagnostic::error("--device " + std::to_string(index) +
                                 ": EGL has no EGL_EXT_platform_device with EGL_EXT_device_enumeration");
    EGLint count = 0;
    if (eglQueryDevicesEXT(0, nullptr, &count) != EGL_TRUE) count = 0;
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(std::max(count, 0)));
    if (count > 0) eglQueryDevicesEXT(count, devices.data(), &count);
    if (index >= count)
        return Diagnostic::error("--device " + std::to_string(index) + ": EGL lists " + std::to_string(count) +
                                 " device" + (count == 1 ? "" : "s") + " (see tamarin devices)");
    return DisplayCandidate{EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(index)],
                            "EGL device " + std::to_string(index)};
}

std::string no_candidate_message(HeadlessPlatform platform) {
    switch (platform) {
    case HeadlessPlatform::surfaceless:
        return "no headless OpenGL: EGL has no EGL_MESA_platform_surfaceless";
    case HeadlessPlatform::device:
        return "no headless OpenGL: EGL has no EGL_EXT_platform_device or lists no devices";
    case HeadlessPlatform::automatic:
        break;
    }
    return "no headless OpenGL: EGL has neither EGL_MESA_platform_surfaceless nor "
           "EGL_EXT_platform_device";
}

}  // namespace

void release_current_egl_context() {
    {
        // Nothing to release, and no reason to load libEGL, while no backend holds a display.
        std::lock_guard lock(display_mutex());
        if (display_refs().empty()) return;
    }
    if (eglGetCurrentContext() != EGL_NO_CONTEXT) {
        eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
}

Expected<std::unique_ptr<GlBackend>> create_headless_backend(const GlContextRequest& request) {
    return create_headless_backend(request, HeadlessPlatform::automatic);
}

Expected<std::unique_ptr<GlBackend>> create_headless_backend(const GlContextRequest& request,
                                                             HeadlessPlatform platform) {
    std::vector<DisplayCandidate> candidates;
    if (request.device_index >= 0) {
        auto device = egl_device_candidate(request.device_index);
        if (!device) return device.error();
        candidates.push_back(*device);
    } else {
        candidates = find_candidates(platform);
    }
    if (candidates.empty()) return Diagnostic::error(no_candidate_message(platform));

    // Each display is tried in turn; if all fail, the first error from a display that did
    // initialise says most (a context problem rather than a missing driver).
    std::string open_error;
    std::string context_error;
    for (const DisplayCandidate& candidate : candidates) {
        EGLDisplay display = eglGetPlatformDisplayEXT(candidate.platform, candidate.native,
                                                      nullptr);
        if (display == EGL_NO_DISPLAY) {
            if (open_error.empty()) {
                open_error = "cannot open " + candidate.name + ": " + last_egl_error();
            }
            continue;
        }
        if (const EGLint error = acquire_display(display); error != EGL_SUCCESS) {
            if (open_error.empty()) {
                open_error = "cannot initialise " + candidate.name + ": " + egl_error_name(error);
            }
            continue;
        }
        auto backend = std::make_unique<EglHeadlessBackend>(display, request.profile);
        Status status = backend->create_context(candidate, request);
        if (status) return std::unique_ptr<GlBackend>(std::move(backend));
        if (context_error.empty()) context_error = status.error().message;
    }
    return Diagnostic::error(!context_error.empty() ? context_error : open_error);
}

}  // namespace tamarin
