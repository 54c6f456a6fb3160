// Replay at scale, end to end through the tamarin executable: a suite split into shards and
// merged gives the single run's report, images and exit code; a missing shard is named; a
// technique that fails every other run is a flake; expectations; goldens per device; the FLIP
// metric's heat map and thresholds; progress; tamarin devices.
#include "run_tamarin.h"

#include "app/compare_report.h"

namespace tamarin::testing {
namespace {

constexpr const char* k_scene = "[scene.mesh]\nkind = \"uv_sphere\"\n[replay]\nsize = [32, 32]\nframes = 3\n";

std::string technique(const std::string& name, int cells) {
    return "[[technique]]\nplugin = \"basic_texture\"\nname = \"" + name + "\"\n[technique.textures]\n" +
           "tex = { generate = \"checker\", size = 64, cells = " + std::to_string(cells) + " }\n";
}

// (workspace, technique, frame, status) of every frame, in report order.
std::vector<std::string> verdicts(const fs::path& report) {
    auto read = read_report_json(report);
    EXPECT_TRUE(read) << (read ? "" : read.error().message);
    std::vector<std::string> lines;
    if (read)
        for (const auto& f : read->frames)
            lines.push_back(f.workspace + "/" + f.technique + "/" + std::to_string(f.frame) + ": " + outcome_name(f.outcome));
    return lines;
}

std::string summary_line(const std::string& output) {
    const auto at = output.find("compare: ");
    return at == std::string::npos ? "" : output.substr(at, output.find('\n', at) - at);
}

class ScaleReplay : public ScratchFolder {
protected:
    void suite() {
        write("a/workspace.toml", std::string(k_scene) + technique("one", 4) + technique("two", 6));
        write("b/workspace.toml", std::string(k_scene) + technique("three", 8));
        write("suite.toml", "workspaces = [\"a\", \"b\"]\n");
    }
    RunResult replay(const std::string& extra, const std::string& environment = "") {
        return run_tamarin("replay --suite " + quoted(m_dir / "suite.toml") + " " + extra, environment);
    }
};

TEST_F(ScaleReplay, ShardsMergeIntoTheSingleRunsReportImagesAndExitCode) {
    suite();
    ASSERT_EQ(replay("--update-goldens " + quoted(m_dir / "golden") + " --out " + quoted(m_dir / "g_out")).exit_code, 0);
    EXPECT_TRUE(fs::exists(m_dir / "golden/a/two/frame_0002.png"));
    // One technique changes: its three frames mismatch.
    write("b/workspace.toml", std::string(k_scene) + technique("three", 5));
    const std::string compare = " --compare " + quoted(m_dir / "golden");
    const auto single = replay(compare + " --out " + quoted(m_dir / "single") + " --report " + quoted(m_dir / "single.json"));
    EXPECT_EQ(single.exit_code, 1) << single.output;
    EXPECT_NE(single.output.find("compare: 9 frames of 3 techniques: 6 ok, 3 mismatch"), std::string::npos) << single.output;

    std::string shard_reports;
    for (int k = 0; k < 4; ++k) {
        const std::string report = quoted(m_dir / ("shard_" + std::to_string(k) + ".json"));
        const auto shard = replay(compare + " --out " + quoted(m_dir / "shards") + " --shard " + std::to_string(k) +
                                  "/4 --report " + report + " --report " + quoted(m_dir / ("shard_" + std::to_string(k) + ".xml")));
        EXPECT_LE(shard.exit_code, 1) << shard.output;
        EXPECT_TRUE(fs::exists(m_dir / ("shard_" + std::to_string(k) + ".xml")));
        shard_reports = " " + report + shard_reports;  // last shard first: a glob's order is not the shards'
    }
    const auto merged = run_tamarin("report merge" + shard_reports + " --json " + quoted(m_dir / "all.json") +
                                    " --junit " + quoted(m_dir / "all.xml"));
    EXPECT_EQ(merged.exit_code, single.exit_code) << merged.output;
    EXPECT_EQ(summary_line(merged.output), summary_line(single.output)) << merged.output;
    EXPECT_EQ(verdicts(m_dir / "all.json"), verdicts(m_dir / "single.json"));
    EXPECT_EQ(verdicts(m_dir / "all.json").size(), 9u);
    // Every frame (and every difference image) the shards wrote is the single run's, byte for byte.
    std::size_t images = 0;
    for (const auto& entry : fs::recursive_directory_iterator(m_dir / "single")) {
        if (!entry.is_regular_file() || entry.path().filename() == "contact_sheet.png") continue;
        const fs::path twin = m_dir / "shards" / fs::relative(entry.path(), m_dir / "single");
        ASSERT_TRUE(fs::exists(twin)) << twin;
        EXPECT_EQ(read_bytes(twin), read_bytes(entry.path())) << twin;
        ++images;
    }
    EXPECT_EQ(images, 12u);  // 9 frames and 3 difference images
}

TEST_F(ScaleReplay, AShardThatNeverReportedIsNamed) {
    suite();
    std::string reports;
    for (const int k : {0, 2}) {
        const std::string report = quoted(m_dir / ("shard_" + std::to_string(k) + ".json"));
        ASSERT_EQ(replay("--out " + quoted(m_dir / "out") + " --shard " + std::to_string(k) + "/3 --report " + report).exit_code, 0);
        reports += " " + report;
    }
    const auto merged = run_tamarin("report merge" + reports + " --json " + quoted(m_dir / "all.json"));
    EXPECT_EQ(merged.exit_code, 2) << merged.output;
    EXPECT_NE(merged.output.find("shard 1 of 3 never reported"), std::string::npos) << merged.output;
    EXPECT_FALSE(fs::exists(m_dir / "all.json"));
}

TEST_F(ScaleReplay, ShardAutoReadsTheSlurmArrayAndGitLabVariables) {
    suite();
    const auto slurm = replay("--out " + quoted(m_dir / "out") + " --shard auto --report " + quoted(m_dir / "s.json"),
                              "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2");
    EXPECT_EQ(slurm.exit_code, 0) << slurm.output;
    auto report = read_report_json(m_dir / "s.json");
    ASSERT_TRUE(report);
    EXPECT_EQ(report->shard_index, 1);
    EXPECT_EQ(report->shard_count, 2);
    EXPECT_EQ(report->frames.size(), 5u);  // 9 items: shards of 4 and 5 (a tie cuts early)
    const auto gitlab = replay("--shard auto", "CI_NODE_INDEX=0 CI_NODE_TOTAL=2");
    EXPECT_EQ(gitlab.exit_code, 2);  // GitLab counts from 1
    const auto none = replay("--shard auto", "env -u SLURM_ARRAY_TASK_ID -u CI_NODE_INDEX -u TAMARIN_SHARD_INDEX");
    EXPECT_EQ(none.exit_code, 2);
    EXPECT_NE(none.output.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << none.output;
}

TEST_F(ScaleReplay, ProgressSaysWhatIsDoneAndLeftOnStderr) {
    suite();
    const auto r = replay("--out " + quoted(m_dir / "out"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("progress: 9/9 work items done, 0 left"), std::string::npos) << r.output;
    EXPECT_EQ(replay("--out " + quoted(m_dir / "out") + " --no-progress").output.find("progress:"), std::string::npos);
}

TEST_F(ScaleReplay, SuiteFileErrorsNameTheLineAndWhatWasExpected) {
    suite();
    write("suite.toml", "workspaces = [\n  \"a\",\n  3\n]\n");
    auto r = replay("--out " + quoted(m_dir / "out"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find((m_dir / "suite.toml").string() + ":3:3: error: workspaces: expected a folder name"),
              std::string::npos)
        << r.output;
    write("suite.toml", "workspaces = [\"a\", \"a/../a\"]\n");
    r = replay("--out " + quoted(m_dir / "out"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("need distinct folder names"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(m_dir / "out"));
}

class Flakes : public ScratchFolder {
protected:
    void SetUp() override {
        ScratchFolder::SetUp();
        write("ws/workspace.toml", std::string(k_scene) + "[[technique]]\nplugin = \"flaky\"\n" + technique("steady", 4));
    }
    RunResult replay(const std::string& extra) {
        return run_tamarin("replay " + quoted(m_dir / "ws") + " --frames 1 --plugin-path " TAMARIN_TEST_PLUGIN_DIR
                           " --out " + quoted(m_dir / "out") + " " + extra,
                           "TAMARIN_TEST_FLAKY_COUNTER=" + quoted(m_dir / "counter"));
    }
};

TEST_F(Flakes, ATechniqueThatFailsEveryOtherRunIsAFlake) {
    ASSERT_EQ(replay("--update-goldens " + quoted(m_dir / "golden")).exit_code, 0);  // run 0: even
    const auto r = replay("--compare " + quoted(m_dir / "golden") + " --report " + quoted(m_dir / "r.json") +
                          " --report " + quoted(m_dir / "r.xml"));  // run 1 fails, run 2 passes
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("running 1 failed frame of workspace 'ws' once more"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("1 flake, 0 expected failure, 0 unexpected pass"), std::string::npos) << r.output;
    EXPECT_EQ(verdicts(m_dir / "r.json"), (std::vector<std::string>{"/flaky/0: flake", "/steady/0: ok"}));
    EXPECT_NE(read_bytes(m_dir / "r.xml").find("flake: failed, then passed when run again"), std::string::npos);
}

TEST_F(Flakes, WithoutTheRerunTheSameFrameIsAMismatch) {
    ASSERT_EQ(replay("--update-goldens " + quoted(m_dir / "golden")).exit_code, 0);
    const auto r = replay("--no-rerun --compare " + quoted(m_dir / "golden"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
}

TEST_F(Flakes, ARealRegressionFailsTwice) {
    ASSERT_EQ(replay("--update-goldens " + quoted(m_dir / "golden")).exit_code, 0);
    write("ws/workspace.toml", std::string(k_scene) + "[[technique]]\nplugin = \"flaky\"\n" + technique("steady", 7));
    const auto r = replay("--compare " + quoted(m_dir / "golden") + " --report " + quoted(m_dir / "r.json"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_EQ(verdicts(m_dir / "r.json"), (std::vector<std::string>{"/flaky/0: flake", "/steady/0: mismatch"}));
    EXPECT_NE(read_bytes(m_dir / "r.json").find("(failed again when run once more)"), std::string::npos);
}

TEST_F(Flakes, ExpectedFailuresPassTheRunAndAnUnexpectedPassIsReported) {
    ASSERT_EQ(replay("--update-goldens " + quoted(m_dir / "golden")).exit_code, 0);
    write("ws/workspace.toml", std::string(k_scene) + technique("steady", 7) + technique("fixed", 4));
    ASSERT_EQ(run_tamarin("replay " + quoted(m_dir / "ws") + " --frames 1 --technique fixed --update-goldens " +
                          quoted(m_dir / "golden") + " --out " + quoted(m_dir / "o2")).exit_code, 0);
    write("x.toml",
          "[[expectation]]\ntechnique = \"steady\"\nstatus = \"failure\"\nreason = \"cells changed on purpose\"\n"
          "[[expectation]]\ntechnique = \"fixed\"\nframe = 0\nstatus = \"failure\"\nreason = \"was broken\"\n");
    const auto r = replay("--compare " + quoted(m_dir / "golden") + " --expectations " + quoted(m_dir / "x.toml") +
                          " --report " + quoted(m_dir / "r.json") + " --report " + quoted(m_dir / "r.xml"));
    EXPECT_EQ(r.exit_code, 1) << r.output;  // the unexpected pass: the list must be updated
    EXPECT_EQ(verdicts(m_dir / "r.json"), (std::vector<std::string>{"/steady/0: expected_failure", "/fixed/0: unexpected_pass"}));
    EXPECT_NE(r.output.find((m_dir / "x.toml").string() + ":5:1: error: technique 'fixed' frame 0 was expected to fail "
                            "(was broken) but passed"),
              std::string::npos)
        << r.output;
    EXPECT_NE(read_bytes(m_dir / "r.xml").find("<skipped message=\"expected failure: cells changed on purpose"),
              std::string::npos);
    write("x.toml", "[[expectation]]\ntechnique = \"steady\"\nstatus = \"failure\"\nreason = \"cells changed\"\n");
    EXPECT_EQ(replay("--compare " + quoted(m_dir / "golden") + " --expectations " + quoted(m_dir / "x.toml")).exit_code, 0);
}

class DeviceGoldens : public ScratchFolder {
protected:
    RunResult replay(const std::string& extra) {
        return run_tamarin("replay " + quoted(m_dir / "ws") + " --frames 1 --out " + quoted(m_dir / "out") + " " + extra);
    }
};

TEST_F(DeviceGoldens, TheDeviceFolderIsUsedBeforeTheCommonOne) {
    write("ws/workspace.toml", std::string(k_scene) + technique("t", 4));
    ASSERT_EQ(replay("--update-goldens " + quoted(m_dir / "golden") + " --goldens-per-device --report " +
                     quoted(m_dir / "u.json")).exit_code, 0);
    auto report = read_report_json(m_dir / "u.json");
    ASSERT_TRUE(report);
    const std::string key = report->device.key;
    ASSERT_FALSE(key.empty());
    EXPECT_FALSE(report->device.renderer.empty());
    EXPECT_FALSE(report->device.version.empty());
    EXPECT_TRUE(fs::exists(m_dir / "golden" / key / "t/frame_0000.png"));
    // A common golden that would mismatch: the device's own is compared instead.
    write("ws/workspace.toml", std::string(k_scene) + technique("t", 9));
    ASSERT_EQ(replay("--update-goldens " + quoted(m_dir / "golden")).exit_code, 0);
    write("ws/workspace.toml", std::string(k_scene) + technique("t", 4));
    const auto r = replay("--compare " + quoted(m_dir / "golden") + " --report " + quoted(m_dir / "r.json"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    auto compared = read_report_json(m_dir / "r.json");
    ASSERT_TRUE(compared);
    EXPECT_EQ(compared->frames.at(0).golden, m_dir / "golden" / key / "t/frame_0000.png");
    fs::remove_all(m_dir / "golden" / key);
    EXPECT_EQ(replay("--compare " + quoted(m_dir / "golden")).exit_code, 1);
}

TEST_F(DeviceGoldens, FlipWritesItsHeatMapBesideAFailingFrameAndStatesItsThresholds) {
    write("ws/workspace.toml", std::string(k_scene) + technique("t", 4));
    ASSERT_EQ(replay("--update-goldens " + quoted(m_dir / "golden")).exit_code, 0);
    // The same frame passes by the perceptual metric too.
    const auto same = replay("--compare " + quoted(m_dir / "golden") + " --metric flip --report " + quoted(m_dir / "s.json"));
    EXPECT_EQ(same.exit_code, 0) << same.output;
    write("ws/workspace.toml", std::string(k_scene) + technique("t", 11));
    const auto r = replay("--compare " + quoted(m_dir / "golden") + " --metric flip --flip-threshold 0.01 --report " +
                          quoted(m_dir / "r.json"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(fs::exists(m_dir / "out/t/frame_0000.flip.png")) << r.output;
    const std::string json = read_bytes(m_dir / "r.json");
    EXPECT_NE(json.find("\"metric\": {\"name\": \"flip\", \"flip_mean_threshold\": 0.01, \"max_abs_guard\": 0.5"),
              std::string::npos) << json;
    EXPECT_NE(json.find("\"percentiles\": {\"50\": "), std::string::npos) << json;
    EXPECT_NE(json.find("\"heatmap\": \"" + (m_dir / "out/t/frame_0000.flip.png").string()), std::string::npos);
}

TEST_F(DeviceGoldens, DeviceZeroRendersWhatTheAutomaticChoiceRenders) {
    write("ws/workspace.toml", std::string(k_scene) + technique("t", 4));
    ASSERT_EQ(replay("--update-goldens " + quoted(m_dir / "golden") + " --report " + quoted(m_dir / "a.json")).exit_code, 0);
    // Device 0 through the EGL device platform; here Mesa's software device, as the automatic choice is.
    const auto r = replay("--device 0 --compare " + quoted(m_dir / "golden") + " --report " + quoted(m_dir / "d.json"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    auto automatic = read_report_json(m_dir / "a.json");
    auto device = read_report_json(m_dir / "d.json");
    ASSERT_TRUE(automatic && device);
    EXPECT_EQ(device->device.key, automatic->device.key);
}

TEST(Devices, ListsMesasSoftwareDeviceWithItsKey) {
    const auto r = run_tamarin("devices");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("software"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("device key: "), std::string::npos) << r.output;
    const auto bad = run_tamarin("replay " + (k_source_dir / "workspaces/gallery").string() + " --device 999 --frames 1 --out /tmp/unused_tamarin_device_test");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("--device 999: EGL lists"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace tamarin::testing
