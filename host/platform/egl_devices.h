// Which GPU (or software rasteriser) renders: the EGL devices this machine offers, and the
// strings of the current context that reports record as the device key goldens are filed under.
#pragma once

#include <string>
#include <vector>

namespace tamarin {

struct GlDeviceInfo {
    std::string vendor, renderer, version;  // GL_VENDOR, GL_RENDERER, GL_VERSION
    std::string key;                        // device_key(vendor, renderer)
};

// A folder name that stays the same across runs and driver updates of one device: vendor and
// renderer, lower case, with the renderer's parenthesised build details (llvmpipe's LLVM version
// and vector width) and anything but letters and digits dropped: "mesa-llvmpipe",
// "nvidia-corporation-nvidia-h100-80gb-hbm3-pcie-sse2". The version is recorded beside it.
std::string device_key(const std::string& vendor, const std::string& renderer);

// The current context's strings; needs a current GL context.
GlDeviceInfo current_gl_device();

struct EglDeviceEntry {
    int index = 0;            // what --device N takes
    bool software = false;    // EGL_MESA_device_software (llvmpipe)
    std::string drm_file;     // EGL_DRM_DEVICE_FILE_EXT, "" when it has none
    std::string extensions;   // the device's own extension string
    GlDeviceInfo gl;          // from a context opened on it
    std::string error;        // why no context opened, else ""
};

// Every device eglQueryDevicesEXT lists, each opened once to read its renderer. Empty when EGL
// lacks EGL_EXT_device_enumeration (then `problem` says so).
std::vector<EglDeviceEntry> list_egl_devices(std::string& problem);

// --device auto: the hardware device `slot` selects among the hardware devices (slot modulo
// their count), e.g. one shard per GPU; -1 (automatic choice) when there is none.
int pick_device_for_slot(const std::vector<EglDeviceEntry>& devices, int slot);

}  // namespace tamarin
