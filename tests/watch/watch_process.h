// `tamarin watch` (or run) as a child process whose output goes to a file the test reads while
// it runs, a scratch folder per test, and the small file and image helpers the watch tests
// share. Every wait is bounded (generous, for loaded machines) and none is a timed assertion.
#pragma once

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "image/image.h"

extern char** environ;

namespace tamarin::testing {

namespace fs = std::filesystem;

constexpr auto k_patience = std::chrono::seconds(60);

inline std::string read_bytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::size_t count_of(const std::string& text, const std::string& part) {
    std::size_t n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++n;
    return n;
}

// Waits (bounded) for `condition`; true when it held in time.
template <class Condition>
bool eventually(Condition condition, std::chrono::steady_clock::duration patience = k_patience) {
    const auto deadline = std::chrono::steady_clock::now() + patience;
    for (;;) {
        if (condition()) return true;
        if (std::chrono::steady_clock::now() >= deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

class ChildProcess {
public:
    // Runs `program` with `arguments`, stdout and stderr both into `log`.
    ChildProcess(const fs::path& program, const std::vector<std::string>& arguments, const fs::path& log)
        : m_log(log) {
        std::vector<std::string> args{program.string()};
        args.insert(args.end(), arguments.begin(), arguments.end());
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&actions, 1, 2);
        if (posix_spawn(&m_pid, program.c_str(), &actions, nullptr, argv.data(), environ) != 0) m_pid = -1;
        posix_spawn_file_actions_destroy(&actions);
    }
    ~ChildProcess() {
        if (m_pid > 0 && !m_exit_code) {
            ::kill(m_pid, SIGKILL);
            int status = 0;
            ::waitpid(m_pid, &status, 0);
        }
    }
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    bool started() const { return m_pid > 0; }
    std::string output() const { return read_bytes(m_log); }
    bool wait_for_output(const std::string& text, std::size_t times = 1) {
        return eventually([&] { return count_of(output(), text) >= times || exited(); }) &&
               count_of(output(), text) >= times;
    }
    // True once the process has ended (its exit code is then known).
    bool exited() {
        if (m_exit_code) return true;
        int status = 0;
        if (m_pid <= 0 || ::waitpid(m_pid, &status, WNOHANG) != m_pid) return m_pid <= 0;
        m_exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        return true;
    }
    // Sends `signal` (none when 0) and waits for the end: the exit code, or -1 when it had to
    // be killed.
    int finish(int signal = SIGTERM) {
        if (m_pid <= 0) return -1;
        if (signal != 0 && !exited()) ::kill(m_pid, signal);
        if (!eventually([&] { return exited(); })) {
            ::kill(m_pid, SIGKILL);
            int status = 0;
            ::waitpid(m_pid, &status, 0);
            m_exit_code = -1;
        }
        return *m_exit_code;
    }

private:
    pid_t m_pid = -1;
    fs::path m_log;
    std::optional<int> m_exit_code;
};

// A folder per test under the system temp dir, kept when the test fails (for its log).
class ScratchTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        for (char& c : name)
            if (c == '/') c = '_';  // parameterised tests are called Name/0
        m_dir = fs::temp_directory_path() / ("tamarin_watch_" + std::to_string(::getpid()) + "_" + name);
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
        m_dir = fs::canonical(m_dir);
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(m_dir);
        else std::printf("kept %s\n", m_dir.c_str());
    }
    // Creates or truncates, then writes (what most programs do).
    void write(const fs::path& name, const std::string& text) {
        fs::create_directories((m_dir / name).parent_path());
        std::ofstream(m_dir / name, std::ios::binary | std::ios::trunc) << text;
    }

    fs::path m_dir;
};

using Rgb = std::array<int, 3>;

// The colour at the image's centre; nullopt when it cannot be read (not written yet).
inline std::optional<Rgb> centre_colour(const fs::path& file) {
    std::error_code ec;
    if (!fs::exists(file, ec)) return std::nullopt;
    auto image = load_image(file);
    if (!image || image->type != PixelType::u8 || image->channels < 3) return std::nullopt;
    const std::size_t at = (static_cast<std::size_t>(image->height / 2) * image->width + image->width / 2) *
                           image->bytes_per_pixel();
    return Rgb{image->pixels[at], image->pixels[at + 1], image->pixels[at + 2]};
}

inline std::string describe(const std::optional<Rgb>& c) {
    if (!c) return "(no image)";
    return "(" + std::to_string((*c)[0]) + ", " + std::to_string((*c)[1]) + ", " + std::to_string((*c)[2]) + ")";
}

}  // namespace tamarin::testing
