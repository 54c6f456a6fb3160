// The fence around plugin calls: a call that crashes, aborts or hangs is an error naming the
// plugin, the call and the cause, and the process (this test) goes on.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>

#include "plugin/plugin_guard.h"

namespace tamarin {
namespace {

using namespace std::chrono_literals;

std::string message_of(const Status& status) { return status ? "" : status.error().message; }

TEST(PluginGuard, AnHonestCallPassesThrough) {
    int calls = 0;
    EXPECT_TRUE(guarded_plugin_call("p.so", "p", "describe()", [&] { ++calls; }).ok());
    EXPECT_EQ(calls, 1);
}

TEST(PluginGuard, ASegfaultIsAnErrorAndTheHostGoesOn) {
    const auto status = guarded_plugin_call("/x/p.so", "p", "describe()", [] {
        volatile int* null_pointer = nullptr;
        *null_pointer = 1;
    });
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().file, "/x/p.so");
    EXPECT_NE(message_of(status).find("plugin 'p' crashed (SIGSEGV"), std::string::npos) << message_of(status);
    EXPECT_NE(message_of(status).find("in describe()"), std::string::npos);
    // The guard is re-armed for the next call.
    EXPECT_TRUE(guarded_plugin_call("p.so", "p", "update()", [] {}).ok());
}

TEST(PluginGuard, AnAbortIsAnError) {
    const auto status = guarded_plugin_call("p.so", "p", "create()", [] { std::abort(); });
    EXPECT_NE(message_of(status).find("aborted (SIGABRT) in create()"), std::string::npos) << message_of(status);
}

// Deep enough to overflow any thread stack; the compiler cannot see that it never ends.
volatile int g_depth_limit = 1 << 30;
int recurse(int depth) {
    volatile char pad[4096];
    pad[0] = static_cast<char>(depth);
    if (depth >= g_depth_limit) return pad[0];
    return recurse(depth + 1) + pad[0];
}

TEST(PluginGuard, AStackOverflowIsCaughtOnTheAlternateStack) {
    const auto status = guarded_plugin_call("p.so", "p", "update()", [] { (void)recurse(0); });
    EXPECT_NE(message_of(status).find("crashed (SIGSEGV"), std::string::npos) << message_of(status);
}

TEST(PluginGuard, AHangIsStoppedAtTheLimit) {
    const auto status = guarded_plugin_call(
        "p.so", "p", "update()",
        [] {
            volatile bool forever = true;
            while (forever) {
            }
        },
        200ms);
    EXPECT_NE(message_of(status).find("did not return within 200 ms"), std::string::npos) << message_of(status);
}

TEST(PluginGuard, OutsideAGuardedCallAFaultIsTheDefault) {
    // After guarded calls, the host's own crash still kills the process with the signal.
    (void)guarded_plugin_call("p.so", "p", "describe()", [] { std::abort(); });
    EXPECT_EXIT(std::abort(), ::testing::KilledBySignal(SIGABRT), "");
}

TEST(PluginGuard, ExitInsideAPluginCallIsExitCode2AndSaysSo) {
    EXPECT_EXIT((void)guarded_plugin_call("/x/p.so", "p", "describe()", [] { std::exit(0); }),
                ::testing::ExitedWithCode(2), "plugin 'p' \\(/x/p.so\\) in describe\\(\\) called exit\\(\\)");
}

}  // namespace
}  // namespace tamarin

TEST(PluginLoadProbe, AConstructorThatHangsInsideDlopenIsKilledAndReportedNotWaitedFor) {
    const std::string file = std::string(TAMARIN_TEST_PLUGIN_DIR) + "/misbehaving.so";
    ::setenv("TAMARIN_TEST_MISBEHAVE", "load-hang", 1);
    auto hung = tamarin::probe_plugin_load(file, std::chrono::milliseconds(300));
    ::setenv("TAMARIN_TEST_MISBEHAVE", "reference", 1);
    auto fine = tamarin::probe_plugin_load(file, std::chrono::milliseconds(10000));
    ::unsetenv("TAMARIN_TEST_MISBEHAVE");
    ASSERT_FALSE(hung.ok());
    EXPECT_EQ(hung.error().file, file);
    EXPECT_NE(hung.error().message.find("did not finish loading within 300 ms"), std::string::npos) << hung.error().message;
    EXPECT_TRUE(fine.ok()) << tamarin::format_diagnostic(fine.error());
}
