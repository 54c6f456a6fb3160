// A fence around every call into plugin code, in the manner of cr.h's crash protection: a
// plugin that segfaults, aborts, divides by zero or hangs inside describe(), create(), update(),
// destroy() or shade_reference() fails that call with a message naming the plugin, the call and
// the signal (or the time limit), and the host goes on. A plugin that calls exit() inside a
// guarded call ends the process with exit code 2 and says so, never with the plugin's code.
//
// How: sigsetjmp before the call, handlers for SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT and
// SIGALRM (the time limit, an interval timer) that siglongjmp back, on an alternate signal stack
// so a stack overflow is caught too (core/process_signals installs them; the jump is here). The plugin's own state may be broken afterwards, so a
// caller must not call that plugin again (PluginLibrary marks itself failed). A crash inside the
// dynamic loader (a library constructor during dlopen), where jumping out would leave the
// loader's lock held, is caught beforehand by probe_plugin_load instead. Calls are from the host's one plugin thread (see plugin.h);
// guarded calls do not nest.
#pragma once

#include <chrono>
#include <functional>
#include <string>

#include "core/expected.h"

namespace tamarin {

// Long enough for any honest describe() or frame update, short enough that a hung plugin is
// noticed; a watchdog, not a budget.
constexpr std::chrono::milliseconds k_plugin_call_limit{10000};

// Runs `call`; an error names `plugin_file`, `plugin` and `what` ("describe()") when it crashed,
// hung past `limit` or was interrupted. `call` must not own objects with destructors that matter:
// on a crash the stack between here and the fault is abandoned.
Status guarded_plugin_call(const std::string& plugin_file, const std::string& plugin, const char* what,
                           const std::function<void()>& call,
                           std::chrono::milliseconds limit = k_plugin_call_limit);

// What the fence above cannot cover: a library constructor that crashes, exits or hangs inside
// dlopen. The library is loaded first in a forked child, which reports back through a pipe once
// dlopen has returned; a child that dies, exits before reporting or outlives `limit` (killed)
// is an error naming the file and what happened, and the host never maps the library. A
// dlopen that merely fails (a missing symbol) is left for the caller's own dlopen to explain.
// The error names `named` (the file a shadow copy was made from), or `plugin_file` when empty.
Status probe_plugin_load(const std::string& plugin_file, std::chrono::milliseconds limit = k_plugin_call_limit,
                         const std::string& named = {});

}  // namespace tamarin
