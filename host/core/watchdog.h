// The watchdog: a compile or a frame that runs past its time or memory budget, or that takes the
// process down (a driver crash, a plugin's thread faulting), fails its own technique and the
// rest of the workspace goes on.
//
// Mechanism: replay, watch, run and bench fork at start-up, before any thread, library or GL
// context exists. The child does the work and tells the parent through a pipe which stage it is
// in (building technique X, drawing frame N of X). The parent only supervises: while a stage
// runs it checks the stage's age and the child's resident memory every 50 ms, and when the child
// dies or is killed inside a stage it starts a fresh child (fork again from the pristine parent)
// with that technique left out, "quarantined", and its reason reported in the technique's place.
// Idle (watch waiting for a save), the parent sleeps in poll() with no timeout, so an idle
// session still costs no CPU. Why a process and not a thread: a GL compile or draw cannot be
// interrupted from inside, and a fault inside the driver leaves no state fit to go on with.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace tamarin::watchdog {

struct Budgets {
    bool enabled = true;
    std::chrono::milliseconds compile{60'000};  // building a technique: shaders, textures, targets
    std::chrono::milliseconds frame{20'000};    // drawing one frame of it and reading it back
    std::size_t memory_mib = 0;                 // resident memory during a stage; 0 = the default
};

// The default memory budget: 4 GiB, or three quarters of physical memory when that is less.
std::size_t default_memory_mib();

// Runs `command` in a supervised child process and returns the exit code the process should
// end with. Call it before any thread or GL context exists. Disabled budgets run `command` here.
int run_supervised(const Budgets& budgets, const std::function<int()>& command);

enum class StageKind { compile, frame };

// Marks what this process does now for the supervisor (no effect when not supervised). Scopes
// may nest; the outermost one is the stage.
class Stage {
public:
    Stage(StageKind kind, std::string_view technique, long frame = -1);
    ~Stage();
    Stage(const Stage&) = delete;
    Stage& operator=(const Stage&) = delete;
};

// Why the supervisor left `technique` out of this child ("" when it did not): the child reports
// it in the technique's place instead of building it again.
std::string quarantine_reason(std::string_view technique);
// In a child that replaced one a technique took down: "technique 'X' <why>" (else ""). Output
// that cannot be taken back (frames streamed to stdout) must not start again.
std::string restart_reason();
// A live session calls this once its first build is done: what the user changes next is tried.
void end_quarantine();

}  // namespace tamarin::watchdog
