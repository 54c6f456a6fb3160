// SIGINT and SIGTERM as a readable file descriptor (the self-pipe trick), so a loop blocked in
// poll() stops cleanly: the change set in progress finishes, images are never left half-written.
#pragma once

namespace tamarin {

// Installs the handlers (once) and returns the descriptor that becomes readable on the first
// signal; -1 when no pipe could be made. A second signal acts as if no handler were installed,
// so a stuck process still dies on a second Ctrl-C.
int install_stop_signals();
bool stop_requested();

}  // namespace tamarin
