#include "app/stop_signal.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>

namespace tamarin {

namespace {

int g_pipe[2] = {-1, -1};
volatile sig_atomic_t g_stop = 0;

void on_stop_signal(int) {
    const int saved = errno;  // write() may change it under the interrupted code
    g_stop = 1;
    const char byte = 1;
    [[maybe_unused]] const ssize_t ignored = ::write(g_pipe[1], &byte, 1);
    errno = saved;
}

}  // namespace

int install_stop_signals() {
    if (g_pipe[0] >= 0) return g_pipe[0];
    if (::pipe2(g_pipe, O_NONBLOCK | O_CLOEXEC) != 0) return -1;
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    ::sigaction(SIGINT, &action, nullptr);
    ::sigaction(SIGTERM, &action, nullptr);
    return g_pipe[0];
}

bool stop_requested() { return g_stop != 0; }

}  // namespace tamarin
