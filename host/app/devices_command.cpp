// tamarin devices: the EGL devices (EGL_EXT_device_enumeration) in the order --device N takes
// them, each with the renderer a context on it reports and its device key. Mesa's software
// device (llvmpipe) is always among them; a GPU appears where its driver offers EGL devices.
#include <cstdio>

#include "app/commands.h"
#include "platform/egl_devices.h"

namespace tamarin {

int devices_command() {
    std::string problem;
    const auto devices = list_egl_devices(problem);
    if (devices.empty()) {
        print_diagnostic(Diagnostic::error(problem));
        return k_exit_error;
    }
    for (const auto& d : devices) {
        std::printf("%d: %s%s%s\n", d.index, d.software ? "software" : "hardware",
                    d.drm_file.empty() ? "" : ", ", d.drm_file.c_str());
        if (d.error.empty())
            std::printf("   %s | %s | %s\n   device key: %s\n", d.gl.vendor.c_str(), d.gl.renderer.c_str(),
                        d.gl.version.c_str(), d.gl.key.c_str());
        else
            std::printf("   cannot open an OpenGL context on it: %s\n", d.error.c_str());
    }
    const int picked = pick_device_for_slot(devices, 0);
    std::printf("--device auto: %s\n", picked < 0 ? "no hardware device; the automatic choice (Mesa)"
                                                  : ("device " + std::to_string(picked) + " for the first shard; shard K "
                                                     "(or Slurm's SLURM_LOCALID) takes hardware device K modulo their count")
                                                        .c_str());
    return k_exit_ok;
}

}  // namespace tamarin
