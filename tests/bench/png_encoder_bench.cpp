// PNG encoders on replay's own frames (label bench; never part of the default run). Renders the
// gallery (one 512² frame per technique) and replay_floor_bench's workspace (an animated
// basic_texture sphere, 120 frames 512²) with `tamarin replay`, reads the frames back, then
// encodes every frame with each encoder, the encoders alternating frame by frame and the whole
// set repeated, so machine load hits them alike. Times are the encoding thread's CPU time
// (CLOCK_THREAD_CPUTIME_ID): on a shared machine the wall clock also counts the time another
// process held the core. Per set: milliseconds a frame (the median over the repetitions of the
// set's mean), the speed-up against level 1 (replay's default before the fast encoder) in the
// same repetitions, and the bytes against level 1's. Every encoded frame is decoded back and
// compared with its pixels (a mismatch ends the bench).
//
//   png_encoder_bench [--reps N]
#include <sys/wait.h>

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "image/image.h"
#include "image/png_codec.h"

namespace fs = std::filesystem;
using namespace tamarin;

namespace {

double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Every PNG under `folder`, in path order, as replay wrote them.
std::vector<Image> read_frames(const fs::path& folder) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(folder))
        if (entry.path().extension() == ".png" && entry.path().filename() != "contact_sheet.png")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    std::vector<Image> frames;
    for (const auto& file : files) {
        auto image = load_image(file);
        if (!image) {
            std::fprintf(stderr, "png_encoder_bench: %s\n", format_diagnostic(image.error()).c_str());
            std::exit(2);
        }
        frames.push_back(std::move(*image));
    }
    return frames;
}

void replay(const fs::path& workspace, const fs::path& out) {
    const std::string command = std::string("'") + TAMARIN_EXECUTABLE + "' replay '" + workspace.string() +
                                "' --plugin-path '" + TAMARIN_PLUGIN_DIR + "' --out '" + out.string() +
                                "' --png-compression 0 > /dev/null";
    if (std::system(command.c_str()) != 0) {
        std::fprintf(stderr, "png_encoder_bench: %s failed\n", command.c_str());
        std::exit(2);
    }
}

struct Encoder {
    const char* name;
    int level;
};

// The encoded frame read back (libpng, load_image's PNG path) must be its pixels.
void check_decodes(const std::vector<std::uint8_t>& png, const Image& frame, const fs::path& scratch) {
    const fs::path file = scratch / "check.png";
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(png.data()),
                                                static_cast<std::streamsize>(png.size()));
    auto decoded = load_image(file);
    if (!decoded || decoded->pixels != frame.pixels) {
        std::fprintf(stderr, "png_encoder_bench: a frame does not decode to its pixels\n");
        std::exit(2);
    }
}

void bench_set(const char* name, const std::vector<Image>& frames, int reps, const fs::path& scratch) {
    const std::vector<Encoder> encoders = {{"level 1 (sub, libdeflate 2)", 1},
                                           {"fast (sub, RLE + Huffman)", k_png_fast},
                                           {"level 6", 6}};
    std::vector<std::vector<double>> ms(encoders.size());
    std::vector<double> bytes(encoders.size(), 0.0);
    for (int r = 0; r < reps; ++r) {
        std::vector<double> total(encoders.size(), 0.0);
        for (const Image& frame : frames) {
            for (std::size_t e = 0; e < encoders.size(); ++e) {
                const double start = thread_cpu_ms();
                auto png = detail::encode_png(frame, encoders[e].level);
                total[e] += thread_cpu_ms() - start;
                if (!png) std::exit(2);
                if (r == 0) {
                    bytes[e] += static_cast<double>(png->size());
                    check_decodes(*png, frame, scratch);
                }
            }
        }
        for (std::size_t e = 0; e < encoders.size(); ++e) ms[e].push_back(total[e] / static_cast<double>(frames.size()));
    }
    std::printf("\n%s: %zu frames %dx%d, %d repetitions\n\n| encoder | ms a frame | level 1 / this (speed-up) "
                "| bytes a frame | bytes / level 1's |\n|---|---:|---|---:|---:|\n",
                name, frames.size(), frames[0].width, frames[0].height, reps);
    for (std::size_t e = 0; e < encoders.size(); ++e) {
        std::vector<double> speedup;
        for (int r = 0; r < reps; ++r) speedup.push_back(ms[0][r] / ms[e][r]);
        std::sort(speedup.begin(), speedup.end());
        std::printf("| %s | %.3f | %.2f (%.2f–%.2f) | %.0f | %.3f |\n", encoders[e].name, median(ms[e]),
                    median(speedup), speedup.front(), speedup.back(), bytes[e] / static_cast<double>(frames.size()),
                    bytes[e] / bytes[0]);
    }
    std::fflush(stdout);
}

std::string load_average() {
    std::ifstream in("/proc/loadavg");
    std::string one, five, fifteen;
    in >> one >> five >> fifteen;
    return one + " " + five + " " + fifteen;
}

}  // namespace

int main(int argc, char** argv) {
    int reps = 5;
    for (int a = 1; a < argc; ++a)
        if (std::strcmp(argv[a], "--reps") == 0 && a + 1 < argc) reps = std::max(1, std::atoi(argv[++a]));
    const fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    const fs::path scratch = base / ("tamarin-png-bench-" + std::to_string(::getpid()));
    fs::create_directories(scratch / "sphere");
    std::ofstream(scratch / "sphere" / "workspace.toml")
        << "# replay_floor_bench's workspace: one animated basic_texture technique.\n"
           "[scene.mesh]\nkind = \"uv_sphere\"\nsegments = 64\nrings = 32\n"
           "[scene.transform]\nspin = [0, 45, 0]\n"
           "[[technique]]\nplugin = \"basic_texture\"\n"
           "[technique.textures]\ntex = { generate = \"checker\", size = 256, cells = 8 }\n"
           "[replay]\nsize = [512, 512]\nframes = 120\n";
    replay(fs::path(TAMARIN_SOURCE_DIR) / "workspaces/gallery", scratch / "gallery_out");
    replay(scratch / "sphere", scratch / "sphere_out");
    const std::vector<Image> gallery = read_frames(scratch / "gallery_out");
    const std::vector<Image> sphere = read_frames(scratch / "sphere_out");
    std::printf("PNG encoders on replay's frames; load average at the start: %s\n", load_average().c_str());
    bench_set("The gallery (one frame per technique)", gallery, reps * 8, scratch);
    bench_set("replay_floor_bench's sphere", sphere, reps, scratch);
    std::printf("\nload average at the end: %s\n", load_average().c_str());
    std::error_code ec;
    fs::remove_all(scratch, ec);
    return 0;
}
