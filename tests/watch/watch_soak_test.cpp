// The soak (label soak): $TAMARIN_SOAK_CYCLES (default 10,000) save → reload cycles through a real
// `tamarin watch`, each save a shader text it has not compiled before, each waited for until its
// image is written. What a long session must keep flat is read from `watch --stats`: open files
// and live GL objects (counted by GL itself) exactly, resident memory within a bound per cycle.
//
// The bound comes from the same run: a raw GL loop in this process (no Tamarin code between it
// and Mesa) compiles, links, draws and deletes programs of the same texts, and its growth per
// program is Mesa's own; Tamarin may add at most a few hundred bytes a cycle to it. (Mesa's
// growth, ~1.2 KB of heap a program on llvmpipe, follows new constant values: programs that
// differ only in a comment or a uniform's name grow it by nothing. It stays with the context.)
#include "watch_fixture.h"

#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <regex>

#include <epoxy/gl.h>

#include "core/process_memory.h"
#include "platform/gl_backend.h"

namespace tamarin::testing {
namespace {

// What Tamarin may keep per reload over Mesa's growth per program: a leaked diagnostic string, a
// kept copy of the shader text or of the plan would each be more.
constexpr double k_own_heap_bytes_per_cycle = 256.0;
constexpr double k_own_resident_bytes_per_cycle = 1024.0;
// Resident memory also moves by whole pages and by what the allocator's arenas (one per thread,
// Mesa's included) keep of freed memory: a few MiB either way, whatever the number of cycles.
constexpr double k_resident_noise_bytes = 4.0 * 1024 * 1024;

int soak_cycles() {
    const char* text = std::getenv("TAMARIN_SOAK_CYCLES");
    const int cycles = text ? std::atoi(text) : 10000;
    return cycles >= 100 ? cycles : 100;
}

// The same text with a different constant each time, and a salt of this run's: a program Mesa
// has never compiled (its shader cache would make a text seen in an earlier run cost nothing).
std::string fragment_number(int i) {
    static const std::string salt = std::to_string(std::random_device{}()) + "-" + std::to_string(::getpid());
    char rgb[64];
    std::snprintf(rgb, sizeof rgb, "%d.0 / 1048576.0, 0.5, 0.25", i);
    return colour_shader(rgb, "soak " + salt);
}

// Reads a growing log from where it last stopped (reading all of it each time would make a
// 10,000-cycle run quadratic).
class LogTail {
public:
    explicit LogTail(fs::path file) : m_file(std::move(file)) {}
    // New complete lines since the last call.
    std::vector<std::string> lines() {
        std::ifstream in(m_file, std::ios::binary);
        in.seekg(static_cast<std::streamoff>(m_offset));
        std::string chunk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        m_offset += chunk.size();
        m_pending += chunk;
        std::vector<std::string> complete;
        std::size_t newline;
        while ((newline = m_pending.find('\n')) != std::string::npos) {
            complete.push_back(m_pending.substr(0, newline));
            m_pending.erase(0, newline + 1);
        }
        return complete;
    }

private:
    fs::path m_file;
    std::size_t m_offset = 0;
    std::string m_pending;
};

struct Stats {
    std::size_t resident_kib = 0, heap_kib = 0, fds = 0;
    std::string gl;  // "programs 1, shaders 0, …"
};

std::optional<std::pair<int, Stats>> parse_stats(const std::string& line) {
    static const std::regex stats_re(
        R"(tamarin: stats after (\d+) change sets: resident (\d+) KiB, heap (\d+) KiB, fds (\d+), GL (.*))");
    std::smatch m;
    if (!std::regex_match(line, m, stats_re)) return std::nullopt;
    Stats s;
    s.resident_kib = std::stoul(m[2]);
    s.heap_kib = std::stoul(m[3]);
    s.fds = std::stoul(m[4]);
    s.gl = m[5];
    return std::pair{std::stoi(m[1]), s};
}

struct Growth {
    double resident = 0, heap = 0;  // bytes a program
};

std::size_t heap_bytes() {
    const struct mallinfo2 heap = ::mallinfo2();
    return heap.uordblks + heap.hblkhd;
}

// Mesa's own growth per new program: the loop a reload makes, in raw GL, in this process.
Growth mesa_growth_per_program(int programs) {
    GlContextRequest request;
    request.profile = GlProfile::compatibility;
    auto backend = create_headless_backend(request);
    if (!backend) return {-1e9, -1e9};
    (*backend)->make_current();
    GLuint framebuffer = 0, colour = 0, vertex_array = 0;
    glCreateFramebuffers(1, &framebuffer);
    glCreateRenderbuffers(1, &colour);
    glNamedRenderbufferStorage(colour, GL_RGBA8, 16, 16);
    glNamedFramebufferRenderbuffer(framebuffer, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    glCreateVertexArrays(1, &vertex_array);
    const char* vertex = "#version 450 core\nvoid main() { gl_Position = vec4(vec2(gl_VertexID & 1, gl_VertexID >> 1) * 4.0 - 1.0, 0.0, 1.0); }\n";
    unsigned char pixels[16 * 16 * 4];
    std::size_t baseline = 0, heap_baseline = 0;
    const int warm_up = programs / 5;
    for (int i = 0; i < programs; ++i) {
        if (i == warm_up) {
            ::malloc_trim(0);
            baseline = resident_kib();
            heap_baseline = heap_bytes();
        }
        const std::string fragment = fragment_number(i);
        const char* fragment_text = fragment.c_str();
        const GLuint vs = glCreateShader(GL_VERTEX_SHADER), fs_ = glCreateShader(GL_FRAGMENT_SHADER);
        glShaderSource(vs, 1, &vertex, nullptr);
        glShaderSource(fs_, 1, &fragment_text, nullptr);
        glCompileShader(vs);
        glCompileShader(fs_);
        const GLuint program = glCreateProgram();
        glAttachShader(program, vs);
        glAttachShader(program, fs_);
        glLinkProgram(program);
        glDeleteShader(vs);
        glDeleteShader(fs_);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glViewport(0, 0, 16, 16);
        glUseProgram(program);
        glBindVertexArray(vertex_array);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
        glUseProgram(0);
        glDeleteProgram(program);
    }
    ::malloc_trim(0);
    Growth growth;
    growth.resident = (static_cast<double>(resident_kib()) - static_cast<double>(baseline)) * 1024.0 / (programs - warm_up);
    growth.heap = (static_cast<double>(heap_bytes()) - static_cast<double>(heap_baseline)) / (programs - warm_up);
    glDeleteVertexArrays(1, &vertex_array);
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteRenderbuffers(1, &colour);
    return growth;
}

class WatchSoak : public WatchTest {};

TEST_F(WatchSoak, SavesKeepFilesAndGlObjectsFlatAndMemoryWithinMesasOwnGrowth) {
    const int cycles = soak_cycles();
    const int every = cycles / 20;
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", fragment_number(0));
    ASSERT_NO_FATAL_FAILURE(start({"--stats", std::to_string(every)}));
    LogTail log(m_dir / "watch.log");
    const std::string written_line = image("a").string();
    std::map<int, Stats> stats;
    int images = 0;
    const auto take = [&] {
        for (const auto& line : log.lines()) {
            if (line == written_line) ++images;
            else if (auto s = parse_stats(line)) stats[s->first] = s->second;
        }
    };
    const auto start_time = std::chrono::steady_clock::now();
    for (int i = 1; i <= cycles; ++i) {
        write("ws/a.frag", fragment_number(i));
        // Each save is waited for (a burst would be one change set, not a cycle), checking every
        // millisecond: eventually()'s 10 ms would be most of a cycle.
        const auto deadline = std::chrono::steady_clock::now() + k_patience;
        bool seen = false;
        while (!seen && std::chrono::steady_clock::now() < deadline && !m_watch->exited()) {
            take();
            seen = images >= i + 1;
            if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        ASSERT_TRUE(seen && images >= i + 1) << "cycle " << i << " not written; output tail:\n"
                                             << output().substr(output().size() > 4000 ? output().size() - 4000 : 0);
    }
    ASSERT_TRUE(eventually([&] {
        take();
        return stats.count(cycles) > 0;
    })) << "no stats line after " << cycles << " change sets";
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();

    // From a fifth of the way in: Mesa's and the allocator's first growth has settled by then.
    const int from = (cycles / 5 / every) * every;
    ASSERT_TRUE(stats.count(0) && stats.count(from));
    const Stats& start = stats.at(from);
    const Stats& end = stats.at(cycles);
    // Mesa's shader cache writes its files from a thread of its own, so one sample may catch
    // one open for a moment: the fewest open in the first and the last four samples must agree.
    const auto fewest_fds = [&](int first, int last) {
        std::size_t fewest = SIZE_MAX;
        for (const auto& [n, s] : stats)
            if (n >= first && n <= last) fewest = std::min(fewest, s.fds);
        return fewest;
    };
    EXPECT_EQ(fewest_fds(cycles - 3 * every, cycles), fewest_fds(from, from + 3 * every)) << "open files grew";
    EXPECT_EQ(end.gl, start.gl) << "live GL objects changed";
    EXPECT_EQ(end.gl, stats.at(0).gl) << "live GL objects changed since the first build";
    const auto per_cycle = [&](std::size_t Stats::*field) {
        return (static_cast<double>(end.*field) - static_cast<double>(start.*field)) * 1024.0 / (cycles - from);
    };
    const double resident = per_cycle(&Stats::resident_kib), heap = per_cycle(&Stats::heap_kib);
    const Growth raw = mesa_growth_per_program(std::min(cycles, 2500));
    ASSERT_GT(raw.resident, -1e8) << "no GL context for the raw loop";
    std::printf("soak: %d cycles in %.0f s (%.1f ms a cycle); from cycle %d: resident %+.0f B a cycle, heap %+.0f B; "
                "the raw GL loop: resident %+.0f B a program, heap %+.0f B; fds %zu, GL %s\n",
                cycles, seconds, seconds * 1000.0 / cycles, from, resident, heap, raw.resident, raw.heap, end.fds,
                end.gl.c_str());
    // The heap is counted to the byte; resident memory moves by pages and by the allocator's
    // free lists, so it gets a wider margin, and the noise spread over the cycles measured.
    EXPECT_LE(heap, std::max(raw.heap, 0.0) + k_own_heap_bytes_per_cycle)
        << "the heap grew " << heap << " B a cycle; Mesa's own loop grew " << raw.heap << " B a program";
    EXPECT_LE(resident, std::max(raw.resident, 0.0) + k_own_resident_bytes_per_cycle +
                            k_resident_noise_bytes / (cycles - from))
        << "resident memory grew " << resident << " B a cycle; Mesa's own loop grew " << raw.resident << " B a program";
}

}  // namespace
}  // namespace tamarin::testing
