// Tamarin against its floor (label bench; never part of the default run). Runs, alternately in one
// session so that machine load hits both alike: `tamarin replay` of one animated basic_texture
// technique, `replay_floor` (the same draws on raw EGL, encoded on one thread with Tamarin's PNG
// encoder) and `replay_floor_oiio` (the same, encoded through OpenImageIO at zlib level 6, as
// Tamarin did before issue 17), once with the fast PNG encoder (the default) and once with
// level 1 (the default before it), both Tamarin and the floor; each row shows how the floor's
// time splits between draw, read-back, encode and write. Then `tamarin --help` against the floor's start, peak RSS, and the
// reload latency benchmark (its `run` row needs DISPLAY). Wall time: exec to exit; CPU: user +
// system of the child (wait4); each figure is the median over the repetitions, and each ratio the
// median of the per-repetition ratios (pairs run back to back), with the smallest and largest
// beside it. Outputs go to /dev/shm when it exists (the encoder is measured, not the disk).
// Then frames out: the same replay (512², 120 frames) to PNG files, to each kind of video
// (--video) and to each stdout stream (--out -, into /dev/null), alternately, as frames per
// second and the ratio to PNG files'.
//
//   replay_floor_bench [--reps N] [--no-reload] [--outputs-only] [--read-ring-only]
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

struct Sample {
    double wall_s = 0, cpu_s = 0, rss_mib = 0;
};

Sample run(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    const auto start = Clock::now();
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
        std::fprintf(stderr, "bench: cannot start %s\n", argv[0]);
        std::exit(2);
    }
    int status = 0;
    rusage usage{};
    ::wait4(pid, &status, 0, &usage);
    Sample s;
    s.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    posix_spawn_file_actions_destroy(&actions);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::fprintf(stderr, "bench: %s failed (status %d)\n", argv[0], status);
        std::exit(2);
    }
    const auto seconds = [](const timeval& t) {
        return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6;
    };
    s.cpu_s = seconds(usage.ru_utime) + seconds(usage.ru_stime);
    s.rss_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
    return s;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Stat {
    double median = 0, low = 0, high = 0;
};

Stat spread(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return {median(v), v.front(), v.back()};
}

template <class F>
std::vector<double> each(const std::vector<Sample>& samples, F f) {
    std::vector<double> out;
    for (const auto& s : samples) out.push_back(f(s));
    return out;
}

std::vector<double> ratios(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<double> out;
    for (std::size_t i = 0; i < a.size(); ++i) out.push_back(a[i] / b[i]);
    return out;
}

std::string ratio_text(const std::vector<double>& a, const std::vector<double>& b) {
    const Stat s = spread(ratios(a, b));
    char text[64];
    std::snprintf(text, sizeof text, "%.2f (%.2f–%.2f)", s.median, s.low, s.high);
    return text;
}

void write_workspace(const fs::path& dir, int size, int frames) {
    fs::create_directories(dir);
    std::ofstream(dir / "workspace.toml")
        << "# Written by replay_floor_bench: one animated basic_texture technique.\n"
           "[scene.mesh]\nkind = \"uv_sphere\"\nsegments = 64\nrings = 32\n"
           "[scene.transform]\nspin = [0, 45, 0]\n"
           "[[technique]]\nplugin = \"basic_texture\"\n"
           "[technique.textures]\ntex = { generate = \"checker\", size = 256, cells = 8 }\n"
           "[replay]\nsize = [" << size << ", " << size << "]\nframes = " << frames << "\n";
}

// Frames per second of one replay to each output, against PNG files in the same repetitions.
void frames_out(const fs::path& scratch, int reps) {
    constexpr int frames = 120;
    const fs::path ws = scratch / "ws_outputs";
    write_workspace(ws, 512, frames);
    const std::string tamarin = TAMARIN_EXECUTABLE, plugins = TAMARIN_PLUGIN_DIR;
    const fs::path out = scratch / "out_outputs";
    struct Output {
        const char* name;
        std::vector<std::string> args;
    };
    const std::vector<Output> outputs = {
        {"PNG files", {"--out", out.string()}},
        {"--video .mp4 (H.264, quality 75)", {"--video", (out / "clip.mp4").string()}},
        {"--video .webm (VP9, quality 75)", {"--video", (out / "clip.webm").string()}},
        {"--video .mkv --lossless (FFV1)", {"--video", (out / "clip.mkv").string(), "--lossless"}},
        {"--video .png (APNG)", {"--video", (out / "clip.png").string()}},
        {"--out - (y4m)", {"--out", "-"}},
        {"--out - --stream raw", {"--out", "-", "--stream", "raw"}},
        {"--out - --stream png", {"--out", "-", "--stream", "png"}},
    };
    std::vector<std::vector<Sample>> samples(outputs.size());
    for (int r = 0; r < reps; ++r) {
        for (std::size_t i = 0; i < outputs.size(); ++i) {
            fs::remove_all(out);
            std::vector<std::string> args = {tamarin, "replay", ws.string(), "--plugin-path", plugins};
            args.insert(args.end(), outputs[i].args.begin(), outputs[i].args.end());
            samples[i].push_back(run(args));
        }
    }
    fs::remove_all(out);
    const auto fps = [&](const Sample& s) { return frames / s.wall_s; };
    std::printf("\nFrames out: one replay of %d frames 512², to each output; %d alternating repetitions, median "
                "(smallest–largest)\n\n| output | wall s | frames/s | frames/s against PNG files | CPU s |\n"
                "|---|---:|---:|---|---:|\n",
                frames, reps);
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        std::printf("| %s | %.3f | %.1f | %s | %.2f |\n", outputs[i].name,
                    median(each(samples[i], [](const Sample& s) { return s.wall_s; })), median(each(samples[i], fps)),
                    ratio_text(each(samples[i], fps), each(samples[0], fps)).c_str(),
                    median(each(samples[i], [](const Sample& s) { return s.cpu_s; })));
    }
    std::fflush(stdout);
}

// Read-back overlapped with drawing (a ring of pixel-pack buffers, the default --read-ring 2)
// against each frame read before the next draws (--read-ring 0), alternately.
void read_ring_rows(const fs::path& scratch, int reps) {
    const std::string tamarin = TAMARIN_EXECUTABLE, plugins = TAMARIN_PLUGIN_DIR;
    std::printf("\nRead-back: frame N read while N+1 draws (ring of 2 and 4 pixel-pack buffers) against reading each "
                "frame before the next draws (--read-ring 0); 120 frames, PNG files; %d alternating repetitions, "
                "median (smallest–largest)\n\n| size | --read-ring | wall s | against 0, wall | CPU s | against 0, CPU |\n"
                "|---|---:|---:|---|---:|---|\n",
                reps);
    for (int size : {512, 1024}) {
        const fs::path ws = scratch / ("ws_ring_" + std::to_string(size)), out = scratch / "out_ring";
        write_workspace(ws, size, 120);
        const char* depths[] = {"0", "2", "4"};
        std::vector<Sample> samples[3];
        for (int r = 0; r < reps; ++r) {
            for (int d = 0; d < 3; ++d) {
                fs::remove_all(out);
                samples[d].push_back(run({tamarin, "replay", ws.string(), "--plugin-path", plugins, "--out",
                                          out.string(), "--read-ring", depths[d]}));
            }
        }
        fs::remove_all(out);
        const auto wall = [](const Sample& x) { return x.wall_s; };
        const auto cpu = [](const Sample& x) { return x.cpu_s; };
        for (int d = 0; d < 3; ++d)
            std::printf("| %d² | %s | %.3f | %s | %.2f | %s |\n", size, depths[d], median(each(samples[d], wall)),
                        ratio_text(each(samples[d], wall), each(samples[0], wall)).c_str(), median(each(samples[d], cpu)),
                        ratio_text(each(samples[d], cpu), each(samples[0], cpu)).c_str());
    }
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    int reps = 5;
    bool reload = true, outputs_only = false, read_ring_only = false;
    for (int a = 1; a < argc; ++a) {
        if (std::strcmp(argv[a], "--reps") == 0 && a + 1 < argc) reps = std::max(1, std::atoi(argv[++a]));
        if (std::strcmp(argv[a], "--no-reload") == 0) reload = false;
        if (std::strcmp(argv[a], "--outputs-only") == 0) outputs_only = true;
        if (std::strcmp(argv[a], "--read-ring-only") == 0) read_ring_only = true;
    }
    const fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    const fs::path scratch = base / ("tamarin-floor-bench-" + std::to_string(::getpid()));
    const std::string tamarin = TAMARIN_EXECUTABLE, floor = REPLAY_FLOOR, floor_oiio = REPLAY_FLOOR_OIIO;
    const std::string plugins = TAMARIN_PLUGIN_DIR;

    if (outputs_only || read_ring_only) {
        if (read_ring_only) read_ring_rows(scratch, reps);
        else frames_out(scratch, reps);
        std::error_code ec;
        fs::remove_all(scratch, ec);
        return 0;
    }
    std::printf("Tamarin against the floor: %d alternating repetitions; median (smallest–largest). Each row's "
                "encoder is Tamarin's and the floor's; the shares are the floor's wall time, frame by frame, in the "
                "draw (to glFinish), the read-back (glReadPixels and the row flip), the encode and the write.\n\n",
                reps);
    std::printf("| work | PNG encoder | Tamarin wall s | floor wall s | Tamarin/floor wall | Tamarin/floor CPU | "
                "floor draw / read-back / encode / write | floor (OIIO, zlib 6) wall s | Tamarin/that floor wall | "
                "Tamarin RSS MiB | floor RSS MiB |\n");
    std::printf("|---|---|---:|---:|---|---|---|---:|---|---:|---:|\n");
    for (int size : {512, 1024}) {
        for (int frames : {1, 120}) {
            const fs::path ws = scratch / ("ws_" + std::to_string(size) + "_" + std::to_string(frames));
            write_workspace(ws, size, frames);
            for (const char* level : {"fast", "1"}) {
                std::vector<Sample> t, f, o;
                double shares[4] = {};  // summed seconds over the repetitions
                for (int r = 0; r < reps; ++r) {
                    for (const char who : {'t', 'f', 'o'}) {
                        const fs::path out = scratch / ("out_" + std::string(1, who));
                        fs::remove_all(out);
                        if (who == 't') {
                            t.push_back(run({tamarin, "replay", ws.string(), "--out", out.string(), "--plugin-path",
                                             plugins, "--png-compression", level}));
                        } else if (who == 'f') {
                            const fs::path timings = scratch / "timings.txt";
                            f.push_back(run({floor, ws.string(), "--out", out.string(), "--png-compression", level,
                                             "--timings", timings.string()}));
                            std::ifstream in(timings);
                            for (double& share : shares) {
                                double v = 0;
                                in >> v;
                                share += v;
                            }
                        } else {
                            o.push_back(run({floor_oiio, ws.string(), "--out", out.string()}));
                        }
                        fs::remove_all(out);
                    }
                }
                const double total = shares[0] + shares[1] + shares[2] + shares[3];
                char split[64];
                std::snprintf(split, sizeof split, "%.0f / %.0f / %.0f / %.0f %%", 100 * shares[0] / total,
                              100 * shares[1] / total, 100 * shares[2] / total, 100 * shares[3] / total);
                const auto wall = [](const Sample& s) { return s.wall_s; };
                const auto cpu = [](const Sample& s) { return s.cpu_s; };
                const auto rss = [](const Sample& s) { return s.rss_mib; };
                std::printf("| %d frame%s %d² | %s | %.3f | %.3f | %s | %s | %s | %.3f | %s | %.0f | %.0f |\n", frames,
                            frames == 1 ? "" : "s", size, level[0] == 'f' ? "fast" : "level 1", median(each(t, wall)),
                            median(each(f, wall)), ratio_text(each(t, wall), each(f, wall)).c_str(),
                            ratio_text(each(t, cpu), each(f, cpu)).c_str(), split, median(each(o, wall)),
                            ratio_text(each(t, wall), each(o, wall)).c_str(), median(each(t, rss)),
                            median(each(f, rss)));
                std::fflush(stdout);
            }
        }
    }

    read_ring_rows(scratch, reps);
    frames_out(scratch, reps);

    // Start-up: the executable's whole dependency closure is loaded before main().
    std::vector<Sample> t, f;
    for (int r = 0; r < 4 * reps; ++r) {
        t.push_back(run({tamarin, "--help"}));
        f.push_back(run({floor, "--help"}));
    }
    const auto wall = [](const Sample& s) { return s.wall_s * 1000.0; };
    const Stat ts = spread(each(t, wall)), fs_ = spread(each(f, wall));
    std::printf("\n`tamarin --help`: %.1f ms (%.1f–%.1f), the floor's start and exit: %.1f ms (%.1f–%.1f), "
                "ratio %s; peak RSS %.1f MiB against %.1f MiB\n",
                ts.median, ts.low, ts.high, fs_.median, fs_.low, fs_.high,
                ratio_text(each(t, wall), each(f, wall)).c_str(),
                median(each(t, [](const Sample& s) { return s.rss_mib; })),
                median(each(f, [](const Sample& s) { return s.rss_mib; })));
    std::fflush(stdout);
    std::error_code ec;
    fs::remove_all(scratch, ec);

    if (reload) {
        std::printf("\n");
        std::fflush(stdout);
        const std::string command = std::string(RELOAD_LATENCY_BENCH) + " --saves 10 --process-saves 20";
        return std::system(command.c_str()) == 0 ? 0 : 2;
    }
    return 0;
}
