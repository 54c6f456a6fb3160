// The watchdog: a stage of work that runs past its time or memory budget, or that takes the
// process down (a driver crash, a plugin's thread faulting), fails its own subject and the rest
// of the work goes on.
//
// Mechanism: replay, watch, run and bench fork at start-up, before any thread, library or GL
// context exists. The child (the worker) does the work and tells the parent through a pipe which
// stage it is in: a neutral label (core/stage_reporter.h) naming what to blame (for the renderer,
// a technique) and what it is doing (building, drawing frame N). The parent only supervises:
// while a stage runs it checks the stage's age and the child's resident memory every 50 ms, and
// when the child dies or is killed inside a stage it starts a fresh child (fork again from the
// pristine parent) with that subject left out, "quarantined", and its reason reported in the
// subject's place. Idle (watch waiting for a save), the parent sleeps in poll() with no timeout,
// so an idle session still costs no CPU. Why a process and not a thread: a GL compile or draw
// cannot be interrupted from inside, and a fault inside the driver leaves no state fit to go on
// with.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>

#include "core/stage_reporter.h"

namespace tamarin::watchdog {

struct Budgets {
    bool enabled = true;
    std::chrono::milliseconds compile{60'000};  // StageBudget::compile: building, e.g. shaders, textures, targets
    std::chrono::milliseconds frame{20'000};    // StageBudget::frame: drawing one frame and reading it back
    std::size_t memory_mib = 0;                 // resident memory during a stage; 0 = the default
};

// The default memory budget: 4 GiB, or three quarters of physical memory when that is less.
std::size_t default_memory_mib();

// Runs `command` in a supervised child process and returns the exit code the process should
// end with. Call it before any thread or GL context exists. `command` gets the reporter it hands
// to whatever builds or draws; disabled budgets run `command` here, with a reporter that reports
// nothing.
int run_supervised(const Budgets& budgets, const std::function<int(const StageReporter&)>& command);

}  // namespace tamarin::watchdog
