// The driver-log parser: any bytes as a compile or link log (Mesa, NVIDIA, AMD/Intel lines and
// everything else), mapped to three source strings.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "gl/info_log.h"
#include "scratch_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::vector<std::string> files{"shader.frag", "common.glsl", "light.glsl"};
    const std::string log(tamarin::fuzz::as_text(data, size));
    const tamarin::Diagnostics diagnostics = tamarin::gl::parse_info_log(log, files, "program");
    for (const tamarin::Diagnostic& d : diagnostics.items())
        if (d.file.empty() || d.line < 0 || d.column < 0) std::abort();
    return 0;
}
