#include "core/watchdog.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <vector>

#include "core/process_memory.h"

namespace tamarin::watchdog {

namespace {

using Clock = std::chrono::steady_clock;

// ---- The child's side -------------------------------------------------------------------------

int g_report_fd = -1;  // the pipe to the supervisor; -1 when not supervised
int g_stage_depth = 0;
bool g_quarantine_active = true;
std::vector<std::pair<std::string, std::string>> g_quarantine;  // technique, reason

void report(const std::string& line) {
    // One write of less than PIPE_BUF bytes arrives whole. A supervisor that is gone (it never
    // is while we live: PR_SET_PDEATHSIG) would make this fail, which changes nothing here.
    std::size_t done = 0;
    while (done < line.size()) {
        const ssize_t n = ::write(g_report_fd, line.data() + done, line.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;
        done += static_cast<std::size_t>(n);
    }
}

// ---- The supervisor's side --------------------------------------------------------------------

int g_signal_pipe[2] = {-1, -1};  // SIGCHLD and the stop signals, as (signal, sent-to-us) bytes
constexpr std::array k_stop_signals{SIGINT, SIGTERM, SIGHUP, SIGQUIT};

void on_supervisor_signal(int signal_number, siginfo_t* info, void*) {
    const int saved = errno;
    // A terminal's Ctrl-C reaches the whole foreground group, the child included (SI_KERNEL);
    // only a signal sent to this process alone (kill PID) is passed on to the child.
    const bool sent_to_us = info && (info->si_code == SI_USER || info->si_code == SI_QUEUE || info->si_code == SI_TKILL);
    const char record[2] = {static_cast<char>(signal_number), static_cast<char>(sent_to_us ? 1 : 0)};
    [[maybe_unused]] const ssize_t ignored = ::write(g_signal_pipe[1], record, sizeof record);
    errno = saved;
}

bool install_supervisor_signals() {
    if (g_signal_pipe[0] >= 0) return true;
    if (::pipe2(g_signal_pipe, O_NONBLOCK | O_CLOEXEC) != 0) return false;
    struct sigaction action {};
    action.sa_sigaction = on_supervisor_signal;
    action.sa_flags = SA_SIGINFO | SA_RESTART | SA_NOCLDSTOP;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGCHLD, &action, nullptr);
    ::sigaction(SIGCONT, &action, nullptr);
    for (int s : k_stop_signals) ::sigaction(s, &action, nullptr);
    return true;
}

void restore_default_signals() {
    ::signal(SIGCHLD, SIG_DFL);
    ::signal(SIGCONT, SIG_DFL);
    for (int s : k_stop_signals) ::signal(s, SIG_DFL);
}

const char* signal_description(int signal_number) {
    switch (signal_number) {
    case SIGSEGV: return "SIGSEGV, an invalid memory access";
    case SIGBUS: return "SIGBUS, a bus error";
    case SIGFPE: return "SIGFPE, an arithmetic fault";
    case SIGILL: return "SIGILL, an illegal instruction";
    case SIGABRT: return "SIGABRT, an abort";
    case SIGKILL: return "SIGKILL: killed, e.g. by the kernel when memory ran out";
    default: return strsignal(signal_number);
    }
}

struct StageState {
    bool active = false;
    StageKind kind = StageKind::compile;
    long frame = -1;
    std::string technique;
    Clock::time_point since;

    std::string where() const {
        return kind == StageKind::compile ? "while it was being built" : "in frame " + std::to_string(frame);
    }
};

// "B c|f FRAME NAME\n" begins a stage, "E\n" ends it.
void apply_report_line(std::string_view line, StageState& stage) {
    if (line == "E") {
        stage.active = false;
        return;
    }
    if (line.size() < 4 || line[0] != 'B') return;
    const std::size_t frame_end = line.find(' ', 4);
    if (frame_end == std::string_view::npos) return;
    stage.active = true;
    stage.kind = line[2] == 'f' ? StageKind::frame : StageKind::compile;
    stage.frame = std::strtol(std::string(line.substr(4, frame_end - 4)).c_str(), nullptr, 10);
    stage.technique = std::string(line.substr(frame_end + 1));
    stage.since = Clock::now();
}

// Reads what the worker wrote and applies each whole line; closes `report_fd` (sets it to -1)
// at the end of the pipe.
void read_reports(int& report_fd, std::string& buffer, StageState& stage) {
    char chunk[4096];
    const ssize_t n = ::read(report_fd, chunk, sizeof chunk);
    if (n > 0) {
        buffer.append(chunk, static_cast<std::size_t>(n));
        std::size_t newline;
        while ((newline = buffer.find('\n')) != std::string::npos) {
            apply_report_line(std::string_view(buffer).substr(0, newline), stage);
            buffer.erase(0, newline + 1);
        }
    } else if (n == 0 || errno != EINTR) {
        ::close(report_fd);
        report_fd = -1;
    }
}

struct ChildEnd {
    int status = 0;
    StageState stage;     // what it was doing when it ended
    std::string stopped;  // why we killed it; "" when we did not
};

ChildEnd supervise(pid_t child, int report_fd, const Budgets& budgets, std::size_t memory_mib) {
    ChildEnd end;
    std::string buffer;
    bool reaped = false;
    while (!reaped) {
        std::array<pollfd, 2> fds{pollfd{g_signal_pipe[0], POLLIN, 0}, pollfd{report_fd, POLLIN, 0}};
        const nfds_t count = report_fd >= 0 ? 2 : 1;
        const int timeout = end.stage.active && end.stopped.empty() ? 50 : -1;
        const int ready = ::poll(fds.data(), count, timeout);
        if (ready < 0 && errno != EINTR) {
            // Cannot supervise any more: wait for the child as a plain parent would.
            ::waitpid(child, &end.status, 0);
            return end;
        }
        if (count == 2 && (fds[1].revents & (POLLIN | POLLHUP))) read_reports(report_fd, buffer, end.stage);
        if (fds[0].revents & POLLIN) {
            char records[64];
            const ssize_t n = ::read(g_signal_pipe[0], records, sizeof records);
            for (ssize_t i = 0; i + 1 < n; i += 2) {
                const int signal_number = records[i];
                // Continued after Ctrl-Z: the time stopped is not the stage's.
                if (signal_number == SIGCONT) end.stage.since = Clock::now();
                else if (signal_number != SIGCHLD && records[i + 1]) ::kill(child, signal_number);
            }
        }
        if (::waitpid(child, &end.status, WNOHANG) == child) {
            reaped = true;
            // What it said last may still be in the pipe: a stage it ended before dying is not
            // the stage it died in.
            for (pollfd left{report_fd, POLLIN, 0}; report_fd >= 0 && ::poll(&left, 1, 0) > 0;)
                read_reports(report_fd, buffer, end.stage);
        }
        if (reaped || !end.stage.active || !end.stopped.empty()) continue;
        const auto age = Clock::now() - end.stage.since;
        const bool compiling = end.stage.kind == StageKind::compile;
        const auto budget = compiling ? budgets.compile : budgets.frame;
        char reason[256] = {};
        if (age > budget) {
            std::snprintf(reason, sizeof reason, "took longer to %s than the %s budget of %.3g s (%s) and was stopped",
                          compiling ? "build" : ("draw frame " + std::to_string(end.stage.frame)).c_str(),
                          compiling ? "compile" : "frame", static_cast<double>(budget.count()) / 1000.0,
                          compiling ? "--compile-timeout" : "--frame-timeout");
        } else if (const std::size_t resident = resident_kib(child) / 1024; resident > memory_mib) {
            std::snprintf(reason, sizeof reason,
                          "used more than the memory budget of %zu MiB (--memory-limit) %s and was stopped", memory_mib,
                          end.stage.where().c_str());
        }
        if (reason[0] != '\0') {
            end.stopped = reason;
            ::kill(child, SIGKILL);
        }
    }
    if (report_fd >= 0) ::close(report_fd);
    return end;
}

}  // namespace

std::size_t default_memory_mib() {
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page_size = ::sysconf(_SC_PAGESIZE);
    std::size_t mib = 4096;
    if (pages > 0 && page_size > 0)
        mib = std::min(mib, static_cast<std::size_t>(pages) / 1024 * static_cast<std::size_t>(page_size) / 1024 * 3 / 4);
    return std::max<std::size_t>(mib, 256);
}

int run_supervised(const Budgets& budgets, const std::function<int()>& command) {
    if (!budgets.enabled || !install_supervisor_signals()) return command();
    const std::size_t memory_mib = budgets.memory_mib > 0 ? budgets.memory_mib : default_memory_mib();
    const pid_t supervisor = ::getpid();
    constexpr int k_most_restarts = 64;
    for (int restarts = 0;; ++restarts) {
        int report_pipe[2];
        if (::pipe2(report_pipe, O_CLOEXEC) != 0) {
            restore_default_signals();
            return command();  // cannot supervise: work unguarded rather than not at all
        }
        std::fflush(nullptr);  // the child must not write what this process buffered
        const pid_t child = ::fork();
        if (child < 0) {
            ::close(report_pipe[0]);
            ::close(report_pipe[1]);
            restore_default_signals();
            return command();
        }
        if (child == 0) {
            // The worker: ends with the supervisor, and handles signals as an unsupervised run.
            ::prctl(PR_SET_PDEATHSIG, SIGKILL);
            if (::getppid() != supervisor) ::_exit(2);
            restore_default_signals();
            ::close(g_signal_pipe[0]);
            ::close(g_signal_pipe[1]);
            ::close(report_pipe[0]);
            g_report_fd = report_pipe[1];
            return command();
        }
        ::close(report_pipe[1]);
        ChildEnd end = supervise(child, report_pipe[0], budgets, memory_mib);
        if (WIFEXITED(end.status)) return WEXITSTATUS(end.status);
        const int signal_number = WIFSIGNALED(end.status) ? WTERMSIG(end.status) : SIGKILL;
        const bool stop_signal = std::find(k_stop_signals.begin(), k_stop_signals.end(), signal_number) !=
                                 k_stop_signals.end();
        if (end.stopped.empty() && (stop_signal || signal_number == SIGPIPE)) {
            // Stopped from outside (Ctrl-C, kill): end the same way, as the shell expects.
            restore_default_signals();
            ::raise(signal_number);
            return 128 + signal_number;
        }
        if (end.stopped.empty() && !end.stage.active) {
            std::fprintf(stderr, "tamarin: error: the renderer crashed (%s) outside any technique's build or frame\n",
                         signal_description(signal_number));
            return 2;
        }
        std::string reason = end.stopped.empty() ? std::string("crashed the renderer (") +
                                                       signal_description(signal_number) + ") " + end.stage.where()
                                                 : end.stopped;
        if (restarts + 1 >= k_most_restarts) {
            std::fprintf(stderr, "tamarin: error: technique '%s' %s; the renderer was restarted %d times, giving up\n",
                         end.stage.technique.c_str(), reason.c_str(), k_most_restarts);
            return 2;
        }
        auto known = std::find_if(g_quarantine.begin(), g_quarantine.end(),
                                  [&](const auto& q) { return q.first == end.stage.technique; });
        if (known != g_quarantine.end()) known->second = std::move(reason);
        else g_quarantine.emplace_back(end.stage.technique, std::move(reason));
    }
}

Stage::Stage(StageKind kind, std::string_view technique, long frame) {
    if (g_report_fd < 0 || g_stage_depth++ > 0) return;
    std::string line = "B ";
    line += kind == StageKind::compile ? 'c' : 'f';
    line += ' ' + std::to_string(frame) + ' ';
    line += technique.substr(0, 512);
    std::replace(line.begin(), line.end(), '\n', ' ');
    report(line + '\n');
}

Stage::~Stage() {
    if (g_report_fd < 0 || --g_stage_depth > 0) return;
    report("E\n");
}

std::string quarantine_reason(std::string_view technique) {
    if (!g_quarantine_active) return {};
    for (const auto& [name, reason] : g_quarantine)
        if (name == technique) return reason;
    return {};
}

std::string restart_reason() {
    if (g_quarantine.empty()) return {};
    return "technique '" + g_quarantine.back().first + "' " + g_quarantine.back().second;
}

void end_quarantine() { g_quarantine_active = false; }

}  // namespace tamarin::watchdog
