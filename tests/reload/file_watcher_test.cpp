// The watcher against every way editors save: each reports exactly the saved file, never the
// temporaries and backups beside it, and never a file whose bytes did not change. Waits are
// bounded (2 s for an event to arrive, on a shared machine); nothing asserts on speed.
#include <gtest/gtest.h>

#include <poll.h>
#include <sys/stat.h>

#include <chrono>
#include <functional>
#include <optional>
#include <set>

#include "reload/content_hash.h"
#include "reload/file_watcher.h"
#include "reload_temp_folder.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::TempFolder;
using testing::write_file;
using testing::write_with_flags;
using Paths = std::set<fs::path>;

constexpr auto arrival = 2000ms;  // generous: the event is expected well before
constexpr auto quiet = 300ms;     // how long "nothing is reported" is watched for

Paths as_set(const std::vector<fs::path>& paths) { return Paths(paths.begin(), paths.end()); }

struct ReloadWatcherFixture : ::testing::Test {
    TempFolder folder;
    fs::path shader = folder.path() / "shader.frag";
    std::optional<FileWatcher> watcher;

    void SetUp() override {
        write_file(shader, "void main() { gl_FragColor = vec4(1.0); }\n");
        start();
    }

    void start() {
        watcher.reset();
        auto created = FileWatcher::create(folder.path());
        ASSERT_TRUE(created.ok()) << format_diagnostic(created.error());
        watcher.emplace(std::move(created).value());
    }

    // Every change set until `done` holds (at most `arrival`), plus whatever is still queued:
    // a slow step between two syscalls of one save may split it into two sets.
    Paths changes_until(const std::function<bool()>& done) {
        Paths seen;
        const auto deadline = std::chrono::steady_clock::now() + arrival;
        while (!done()) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                deadline - std::chrono::steady_clock::now());
            if (left <= 0ms) break;
            for (const fs::path& path : watcher->wait(left)) seen.insert(path);
        }
        for (const fs::path& path : watcher->poll()) seen.insert(path);
        return seen;
    }
    Paths changes_until_content(const fs::path& file, std::string_view bytes) {
        return changes_until([&] { return watcher->content_hash(file) == ContentHash::of(bytes); });
    }
    Paths changes_until_gone(const fs::path& file) {
        return changes_until([&] { return !watcher->content_hash(file).has_value(); });
    }
};

using ReloadWatcher = ReloadWatcherFixture;

TEST_F(ReloadWatcher, KnowsTheFilesItStartedWith) {
    EXPECT_EQ(watcher->root(), folder.path());
    EXPECT_EQ(watcher->file_count(), 1u);
    EXPECT_EQ(watcher->folder_count(), 1u);
    EXPECT_EQ(watcher->content_hash(shader),
              ContentHash::of("void main() { gl_FragColor = vec4(1.0); }\n"));
    EXPECT_EQ(watcher->content_hash("shader.frag"), watcher->content_hash(shader));
    EXPECT_FALSE(watcher->content_hash(folder.path() / "other.frag").has_value());
}

// --- Save styles ------------------------------------------------------------------------------

TEST_F(ReloadWatcher, InPlaceRewriteIsReported) {
    const std::string bytes = "void main() { gl_FragColor = vec4(0.5); }\n";  // same length
    ASSERT_TRUE(write_with_flags(shader, bytes, O_WRONLY));
    EXPECT_EQ(changes_until_content(shader, bytes), Paths{shader});
}

TEST_F(ReloadWatcher, TruncateThenWriteIsReported) {
    const std::string bytes = "void main() {}\n";
    ASSERT_TRUE(write_with_flags(shader, bytes, O_WRONLY | O_TRUNC));
    EXPECT_EQ(changes_until_content(shader, bytes), Paths{shader});
}

TEST_F(ReloadWatcher, TemporaryRenamedOverReportsOnlyTheTarget) {
    // VS Code / GLib (gedit) / JetBrains / Tamarin's own atomic writes.
    int version = 0;
    for (const char* temporary : {"shader.frag.tmp", ".goutputstream-Q7XK2C", "shader.frag___jb_tmp___",
                                  ".shader.frag.tmp-4242-0.frag"}) {
        const std::string bytes = "// version " + std::to_string(++version) + "\n";
        const fs::path temp = folder.path() / temporary;
        write_file(temp, bytes);
        fs::rename(temp, shader);
        EXPECT_EQ(changes_until_content(shader, bytes), Paths{shader}) << temporary;
    }
}

TEST_F(ReloadWatcher, JetBrainsSafeWriteReportsOnlyTheTarget) {
    const std::string bytes = "// safe write\n";
    const fs::path temp = folder.path() / "shader.frag___jb_tmp___";
    const fs::path old = folder.path() / "shader.frag___jb_old___";
    write_file(temp, bytes);
    fs::rename(shader, old);
    fs::rename(temp, shader);
    fs::remove(old);
    EXPECT_EQ(changes_until_content(shader, bytes), Paths{shader});
}

TEST_F(ReloadWatcher, VimBackupRenameThenNewFileReportsOnlyTheTarget) {
    // vim with backupcopy=no: probe the folder with 4913, swap file, rename to a backup, write
    // a new file under the name, drop the backup.
    const std::string bytes = "// written by vim\n";
    const fs::path swap = folder.path() / ".shader.frag.swp";
    write_file(swap, "swap");
    write_file(folder.path() / "4913", "");
    fs::remove(folder.path() / "4913");
    const fs::path backup = folder.path() / "shader.frag~";
    fs::rename(shader, backup);
    write_file(shader, bytes);
    fs::remove(backup);
    write_file(swap, "swap again");
    EXPECT_EQ(changes_until_content(shader, bytes), Paths{shader});
    fs::remove(swap);
    EXPECT_TRUE(watcher->wait(quiet).empty());
}

TEST_F(ReloadWatcher, DeleteThenCreateIsReported) {
    const std::string bytes = "// recreated\n";
    fs::remove(shader);
    write_file(shader, bytes);
    EXPECT_EQ(changes_until_content(shader, bytes), Paths{shader});
}

// --- What is not a change ---------------------------------------------------------------------

TEST_F(ReloadWatcher, UnchangedBytesAreNotReported) {
    const auto before = watcher->content_hash(shader);
    write_file(shader, "void main() { gl_FragColor = vec4(1.0); }\n");  // same bytes
    fs::last_write_time(shader, fs::file_time_type::clock::now() + 1h);  // touch
    fs::permissions(shader, fs::perms::owner_exec, fs::perm_options::add);  // chmod
    EXPECT_TRUE(watcher->wait(quiet).empty());
    EXPECT_EQ(watcher->content_hash(shader), before);
}

TEST_F(ReloadWatcher, EditorNoiseAloneIsNotReported) {
    write_file(folder.path() / "shader.frag~", "backup");
    write_file(folder.path() / ".shader.frag.swp", "swap");
    write_file(folder.path() / "#shader.frag#", "autosave");
    write_file(folder.path() / "4913", "");
    write_file(folder.path() / "shader.frag.tmp", "temp");
    EXPECT_TRUE(watcher->wait(quiet).empty());
    EXPECT_EQ(watcher->file_count(), 1u);
}

TEST_F(ReloadWatcher, TemporaryThatComesAndGoesInABurstIsNotReported) {
    // Not on the noise list: still invisible, since it is gone when the burst has settled.
    write_file(folder.path() / "sedAb12Cd", "x");
    fs::remove(folder.path() / "sedAb12Cd");
    const std::string bytes = "// after\n";
    write_file(shader, bytes);
    EXPECT_EQ(changes_until_content(shader, bytes), Paths{shader});
}

// --- Bursts and sets --------------------------------------------------------------------------

TEST_F(ReloadWatcher, HundredSavesInABurstAreOneChangeSet) {
    std::string last;
    for (int i = 0; i < 100; ++i) {
        last = "// save " + std::to_string(i) + "\n";
        write_file(shader, last);
    }
    // All events are queued before wait() starts, so the first set has everything.
    EXPECT_EQ(as_set(watcher->wait(arrival)), Paths{shader});
    EXPECT_EQ(watcher->content_hash(shader), ContentHash::of(last));
    EXPECT_TRUE(watcher->poll().empty());
}

TEST_F(ReloadWatcher, TwoFilesChangedTogetherAreOneSet) {
    const fs::path vertex = folder.path() / "shader.vert";
    write_file(vertex, "// vertex\n");
    EXPECT_EQ(changes_until_content(vertex, "// vertex\n"), Paths{vertex});

    write_file(shader, "// fragment 2\n");
    write_file(vertex, "// vertex 2\n");
    const auto set = watcher->wait(arrival);
    EXPECT_EQ(set, (std::vector<fs::path>{shader, vertex}));  // sorted
}

// --- Folders ----------------------------------------------------------------------------------

TEST_F(ReloadWatcher, FileInANewSubfolderIsReported) {
    const fs::path include = folder.path() / "include" / "lighting.glsl";
    fs::create_directory(include.parent_path());
    write_file(include, "// lighting\n");  // possibly before the new folder is watched
    EXPECT_EQ(changes_until_content(include, "// lighting\n"), Paths{include});
    EXPECT_EQ(watcher->folder_count(), 2u);

    write_file(include, "// lighting 2\n");  // through the new folder's own watch
    EXPECT_EQ(changes_until_content(include, "// lighting 2\n"), Paths{include});
}

TEST_F(ReloadWatcher, DeeplyNestedNewTreeIsReported) {
    const fs::path deep = folder.path() / "a" / "b" / "c" / "deep.glsl";
    fs::create_directories(deep.parent_path());
    write_file(deep, "// deep\n");
    EXPECT_EQ(changes_until_content(deep, "// deep\n"), Paths{deep});
    EXPECT_EQ(watcher->folder_count(), 4u);

    const fs::path later = deep.parent_path() / "later.glsl";
    write_file(later, "// later\n");
    EXPECT_EQ(changes_until_content(later, "// later\n"), Paths{later});
}

TEST_F(ReloadWatcher, FolderMovedInIsReported) {
    TempFolder outside;
    fs::create_directories(outside.path() / "pack" / "inner");
    write_file(outside.path() / "pack" / "one.glsl", "1");
    write_file(outside.path() / "pack" / "inner" / "two.glsl", "2");
    fs::rename(outside.path() / "pack", folder.path() / "pack");
    const fs::path one = folder.path() / "pack" / "one.glsl";
    const fs::path two = folder.path() / "pack" / "inner" / "two.glsl";
    EXPECT_EQ(changes_until([&] { return watcher->content_hash(one) && watcher->content_hash(two); }),
              (Paths{one, two}));
    EXPECT_EQ(watcher->folder_count(), 3u);
}

TEST_F(ReloadWatcher, FolderRenamedInsideTheTreeReportsOldAndNewPaths) {
    fs::create_directory(folder.path() / "old");
    write_file(folder.path() / "old" / "a.glsl", "a");
    start();
    const fs::path before = folder.path() / "old" / "a.glsl";
    const fs::path after = folder.path() / "new" / "a.glsl";
    fs::rename(folder.path() / "old", folder.path() / "new");
    const auto moved = [&] {
        return !watcher->content_hash(before) && watcher->content_hash(after);
    };
    EXPECT_EQ(changes_until(moved), (Paths{before, after}));
    EXPECT_EQ(watcher->folder_count(), 2u);

    write_file(after, "a2");
    EXPECT_EQ(changes_until_content(after, "a2"), Paths{after});
}

TEST_F(ReloadWatcher, FolderMovedOutIsGoneAndNoLongerWatched) {
    fs::create_directory(folder.path() / "sub");
    const fs::path inside = folder.path() / "sub" / "a.glsl";
    write_file(inside, "a");
    start();
    TempFolder outside;
    fs::rename(folder.path() / "sub", outside.path() / "sub");
    EXPECT_EQ(changes_until_gone(inside), Paths{inside});
    EXPECT_EQ(watcher->folder_count(), 1u);

    write_file(outside.path() / "sub" / "a.glsl", "changed outside");
    EXPECT_TRUE(watcher->wait(quiet).empty());
}

TEST_F(ReloadWatcher, VersionControlFolderIsNotWatched) {
    fs::create_directories(folder.path() / ".git" / "objects");
    write_file(folder.path() / ".git" / "index", "index");
    write_file(folder.path() / ".git" / "objects" / "ab", "object");
    EXPECT_TRUE(watcher->wait(quiet).empty());
    EXPECT_EQ(watcher->folder_count(), 1u);
}

// --- Deletion ---------------------------------------------------------------------------------

TEST_F(ReloadWatcher, DeletedThenRestoredFileIsReportedBothTimes) {
    fs::remove(shader);
    EXPECT_EQ(changes_until_gone(shader), Paths{shader});
    EXPECT_EQ(watcher->file_count(), 0u);

    write_file(shader, "// restored\n");
    EXPECT_EQ(changes_until_content(shader, "// restored\n"), Paths{shader});
}

TEST_F(ReloadWatcher, RestoringTheSameBytesIsStillReported) {
    // The consumer saw the file go, so its return matters even with the old bytes.
    const std::string bytes = testing::read_file(shader);
    fs::remove(shader);
    EXPECT_EQ(changes_until_gone(shader), Paths{shader});
    write_file(shader, bytes);
    EXPECT_EQ(changes_until_content(shader, bytes), Paths{shader});
}

TEST_F(ReloadWatcher, RemovedRootIsReportedAndPickedUpAgain) {
    fs::remove_all(folder.path());
    EXPECT_EQ(changes_until_gone(shader), Paths{shader});
    const Diagnostics problems = watcher->take_problems();
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems.items().front().file, folder.path().string());
    EXPECT_NE(problems.items().front().message.find("removed"), std::string::npos);

    fs::create_directory(folder.path());
    write_file(shader, "// back\n");
    EXPECT_EQ(changes_until_content(shader, "// back\n"), Paths{shader});
    EXPECT_EQ(watcher->folder_count(), 1u);
}

// --- Integration and errors -------------------------------------------------------------------

TEST_F(ReloadWatcher, FdBecomesReadableForAnExternalPollLoop) {
    write_file(shader, "// polled\n");
    pollfd watched{watcher->fd(), POLLIN, 0};
    ASSERT_EQ(::poll(&watched, 1, static_cast<int>(arrival.count())), 1);
    EXPECT_TRUE(watched.revents & POLLIN);
    EXPECT_EQ(changes_until_content(shader, "// polled\n"), Paths{shader});
}

TEST_F(ReloadWatcher, PollWithNothingQueuedReturnsAtOnce) {
    EXPECT_TRUE(watcher->poll().empty());
}

TEST_F(ReloadWatcher, ReadQueuedAndTakeChangesDoNotWaitForTheSettleWindow) {
    // A window of an hour: poll() would sit in it; these two return what is queued now.
    auto created = FileWatcher::create(folder.path(), FileWatcherOptions{std::chrono::hours(1), std::chrono::hours(1)});
    ASSERT_TRUE(created.ok()) << format_diagnostic(created.error());
    FileWatcher patient = std::move(created).value();
    EXPECT_FALSE(patient.read_queued());
    EXPECT_TRUE(patient.take_changes().empty());
    write_file(shader, "// at once\n");
    pollfd watched{patient.fd(), POLLIN, 0};
    ASSERT_EQ(::poll(&watched, 1, static_cast<int>(arrival.count())), 1);
    EXPECT_TRUE(patient.read_queued());
    EXPECT_EQ(patient.take_changes(), std::vector<fs::path>{shader});
    EXPECT_EQ(patient.content_hash(shader), ContentHash::of("// at once\n"));
    EXPECT_FALSE(patient.read_queued());
    EXPECT_TRUE(patient.take_changes().empty());
}

TEST_F(ReloadWatcher, MovedWatcherKeepsWatching) {
    FileWatcher moved = std::move(*watcher);
    EXPECT_EQ(watcher->fd(), -1);
    EXPECT_TRUE(watcher->poll().empty());
    watcher.reset();
    write_file(shader, "// moved\n");
    EXPECT_EQ(as_set(moved.wait(arrival)), Paths{shader});
}

TEST(ReloadWatcherErrors, MissingRootNamesThePath) {
    TempFolder folder;
    const fs::path missing = folder.path() / "missing";
    auto created = FileWatcher::create(missing);
    ASSERT_FALSE(created.ok());
    EXPECT_EQ(created.error().file, missing.string());
    EXPECT_NE(created.error().message.find("does not exist"), std::string::npos);
}

TEST(ReloadWatcherErrors, RootThatIsAFileIsRefused) {
    TempFolder folder;
    const fs::path file = folder.path() / "file.txt";
    write_file(file, "x");
    auto created = FileWatcher::create(file);
    ASSERT_FALSE(created.ok());
    EXPECT_EQ(created.error().file, file.string());
    EXPECT_NE(created.error().message.find("not a folder"), std::string::npos);
}

TEST(ReloadWatcherErrors, RelativeRootIsReportedAbsolute) {
    TempFolder folder;
    const fs::path previous = fs::current_path();
    fs::current_path(folder.path());
    fs::create_directory("ws");
    auto created = FileWatcher::create("ws/");
    fs::current_path(previous);
    ASSERT_TRUE(created.ok()) << format_diagnostic(created.error());
    EXPECT_EQ(created->root(), folder.path() / "ws");
}

}  // namespace
}  // namespace tamarin
