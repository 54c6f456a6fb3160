#include "platform/egl_devices.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <cctype>

#include "platform/gl_backend.h"
#include "platform/gl_context_check.h"

namespace tamarin {

namespace {

bool lists_extension(const char* list, const std::string& name) {
    if (!list) return false;
    const std::string all = std::string(" ") + list + " ";
    return all.find(" " + name + " ") != std::string::npos;
}

}  // namespace

std::string device_key(const std::string& vendor, const std::string& renderer) {
    std::string base = renderer.substr(0, renderer.find(" ("));
    std::string key;
    for (const std::string& part : {vendor, base}) {
        if (!key.empty() && key.back() != '-') key += '-';
        for (const unsigned char c : part) {
            if (std::isalnum(c)) key += static_cast<char>(std::tolower(c));
            else if (!key.empty() && key.back() != '-') key += '-';
        }
    }
    while (!key.empty() && key.back() == '-') key.pop_back();
    return key.empty() ? "unknown-device" : key;
}

GlDeviceInfo current_gl_device() {
    GlDeviceInfo info{current_gl_string(GL_VENDOR), current_gl_string(GL_RENDERER), current_gl_string(GL_VERSION), ""};
    info.key = device_key(info.vendor, info.renderer);
    return info;
}

std::vector<EglDeviceEntry> list_egl_devices(std::string& problem) {
    std::vector<EglDeviceEntry> entries;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!lists_extension(client, "EGL_EXT_device_enumeration") || !lists_extension(client, "EGL_EXT_platform_device")) {
        problem = "EGL has no EGL_EXT_device_enumeration and EGL_EXT_platform_device: no devices to list";
        return entries;
    }
    const bool query = lists_extension(client, "EGL_EXT_device_query");
    EGLint count = 0;
    if (eglQueryDevicesEXT(0, nullptr, &count) != EGL_TRUE || count <= 0) {
        problem = "EGL lists no devices";
        return entries;
    }
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    eglQueryDevicesEXT(count, devices.data(), &count);
    for (EGLint i = 0; i < count; ++i) {
        EglDeviceEntry entry;
        entry.index = i;
        if (query) {
            const char* extensions = eglQueryDeviceStringEXT(devices[static_cast<std::size_t>(i)], EGL_EXTENSIONS);
            entry.extensions = extensions ? extensions : "";
            entry.software = lists_extension(extensions, "EGL_MESA_device_software");
            if (lists_extension(extensions, "EGL_EXT_device_drm")) {
                const char* file =
                    eglQueryDeviceStringEXT(devices[static_cast<std::size_t>(i)], EGL_DRM_DEVICE_FILE_EXT);
                entry.drm_file = file ? file : "";
            }
        }
        GlContextRequest request;
        request.device_index = i;
        auto backend = create_headless_backend(request);
        if (backend) {
            (*backend)->make_current();
            entry.gl = current_gl_device();
        } else {
            entry.error = backend.error().message;
        }
        entries.push_back(std::move(entry));
    }
    return entries;
}

int pick_device_for_slot(const std::vector<EglDeviceEntry>& devices, int slot) {
    std::vector<int> hardware;
    for (const auto& d : devices)
        if (!d.software && d.error.empty()) hardware.push_back(d.index);
    if (hardware.empty()) return -1;
    return hardware[static_cast<std::size_t>(std::max(slot, 0)) % hardware.size()];
}

}  // namespace tamarin
