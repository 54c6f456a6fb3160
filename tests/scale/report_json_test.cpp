// A report read back is the report written: what `report merge` relies on.
#include <gtest/gtest.h>

#include <cmath>

#include "app/compare_report.h"
#include "core/atomic_file.h"
#include "temp_folder.h"

namespace tamarin {
namespace {

TEST(ReportJson, ReadsBackWhatItWrites) {
    CompareReport report;
    report.workspace = "suite \"one\"";
    report.tolerance = 1.5 / 255;
    report.device = {"mesa-llvmpipe", "Mesa", "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6"};
    report.shard_index = 2;
    report.shard_count = 5;
    report.suite_items = 40;
    report.suite_fingerprint = "0123456789abcdef";
    report.exit_code = 1;
    report.metric = {true, 0.05, 0.5, 67.02};
    FrameComparison a;
    a.workspace = "gallery";
    a.item = 7;
    a.device = "mesa-llvmpipe";
    a.technique = "cube_map";
    a.frame = 3;
    a.outcome = FrameOutcome::mismatch;
    a.image = "out/gallery/cube_map/frame_0003.png";
    a.max_error = 0.25;
    a.psnr = std::numeric_limits<double>::infinity();
    a.pixel_count = 4096;
    a.failing_pixels = 12;
    a.has_flip = true;
    a.flip_mean = 0.0125;
    a.flip_percentiles = {{50, 0.001}, {99, 0.5}};
    a.heatmap = "out/gallery/cube_map/frame_0003.flip.png";
    a.message = "line\nbreak";
    FrameComparison b = a;
    b.item = 8;
    b.outcome = FrameOutcome::flake;
    b.has_flip = false;
    b.expectation = "known (x.toml:3)";
    report.frames = {a, b};

    testing::TempFolder dir;
    const auto file = dir.path() / "r.json";
    ASSERT_TRUE(write_report(report, file));
    auto read = read_report_json(file);
    ASSERT_TRUE(read) << read.error().message;
    EXPECT_EQ(report_json(*read), report_json(report));
    EXPECT_EQ(read->summary(), report.summary());
    EXPECT_EQ(read->shard_count, 5);
    EXPECT_EQ(read->frames[1].outcome, FrameOutcome::flake);
}

TEST(ReportJson, ExitCodeOfTheVerdicts) {
    CompareReport report;
    report.frames.resize(2);
    EXPECT_EQ(report.verdict_exit_code(), 0);
    report.frames[0].outcome = FrameOutcome::flake;
    report.frames[1].outcome = FrameOutcome::expected_failure;
    EXPECT_EQ(report.verdict_exit_code(), 0);
    report.frames[1].outcome = FrameOutcome::unexpected_pass;
    EXPECT_EQ(report.verdict_exit_code(), 1);
    report.frames[0].outcome = FrameOutcome::error;
    EXPECT_EQ(report.verdict_exit_code(), 2);
}

TEST(ReportJson, NotAReportIsAnErrorNamingTheFile) {
    testing::TempFolder dir;
    const auto file = dir.write("x.json", "{\"frames\": [{\"technique\": 1}]}");
    auto read = read_report_json(file);
    ASSERT_FALSE(read);
    EXPECT_EQ(read.error().file, file.string());
    EXPECT_FALSE(read_report_json(dir.write("y.json", "not json")));
}

}  // namespace
}  // namespace tamarin
