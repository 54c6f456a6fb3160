// What a CI job gates on: replay --compare with --report (JSON and JUnit XML, one test case per
// technique and frame), --update-goldens, a missing golden named as such, a broken technique
// reported while the others are still compared; and the command line's own help for typos.
#include "run_tamarin.h"

namespace tamarin::testing {
namespace {

constexpr const char* k_scene = "[scene.mesh]\nkind = \"uv_sphere\"\n[replay]\nsize = [32, 32]\nframes = 2\n";

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

class ReplayReport : public ScratchFolder {
protected:
    // Technique "good" renders a checker; "broken" (when asked for) has a fragment shader that
    // does not compile.
    void workspace(bool with_broken, const std::string& good_extra = "") {
        write("ws/broken.frag", "#version 450 core\nout vec4 c;\nvoid main() {\n    c = nope;\n}\n");
        std::string manifest = std::string(k_scene) + "[[technique]]\nplugin = \"basic_texture\"\nname = \"good\"\n" +
                               good_extra;
        if (with_broken)
            manifest += "[[technique]]\nplugin = \"basic_texture\"\nname = \"broken\"\nfragment = \"broken.frag\"\n";
        write("ws/workspace.toml", manifest);
    }
    RunResult replay(const std::string& extra) {
        return run_tamarin("replay " + quoted(m_dir / "ws") + " --out " + quoted(m_dir / "out") + " " + extra);
    }
    std::string file(const std::string& name) { return read_bytes(m_dir / name); }
};

TEST_F(ReplayReport, UpdateGoldensWritesTheGoldensAndACompareThenPasses) {
    workspace(false);
    const auto updated = replay("--update-goldens " + quoted(m_dir / "golden"));
    ASSERT_EQ(updated.exit_code, 0) << updated.output;
    EXPECT_TRUE(fs::exists(m_dir / "golden/good/frame_0000.png"));
    EXPECT_TRUE(fs::exists(m_dir / "golden/good/frame_0001.png"));

    const auto compared = replay("--compare " + quoted(m_dir / "golden") + " --report " + quoted(m_dir / "r.json") +
                                 " --report " + quoted(m_dir / "r.xml"));
    EXPECT_EQ(compared.exit_code, 0) << compared.output;
    EXPECT_NE(compared.output.find("compare: 2 frames of 1 technique: 2 ok, 0 mismatch, 0 missing golden, 0 error"),
              std::string::npos)
        << compared.output;
    const std::string xml = file("r.xml");
    EXPECT_EQ(count(xml, "<testcase "), 2u) << xml;
    EXPECT_NE(xml.find("<testsuites name=\"tamarin replay\" tests=\"2\" failures=\"0\" errors=\"0\""),
              std::string::npos)
        << xml;
    EXPECT_NE(xml.find("classname=\"ws.good\" name=\"frame_0001\""), std::string::npos) << xml;
    const std::string json = file("r.json");
    EXPECT_EQ(count(json, "\"status\": \"ok\""), 2u) << json;
    // Identical images: PSNR is infinite, which JSON can only say as null.
    EXPECT_NE(json.find("\"psnr\": null"), std::string::npos) << json;
}

TEST_F(ReplayReport, MismatchIsAJUnitFailureWithItsMetricsAndDiffImage) {
    workspace(false);
    ASSERT_EQ(replay("--update-goldens " + quoted(m_dir / "golden")).exit_code, 0);
    workspace(false, "[technique.textures]\ntex = { generate = \"checker\", size = 64, cells = 3 }\n");
    const auto r = replay("--compare " + quoted(m_dir / "golden") + " --report " + quoted(m_dir / "r.xml") +
                          " --report " + quoted(m_dir / "r.json"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    const std::string xml = file("r.xml");
    EXPECT_EQ(count(xml, "<failure type=\"mismatch\""), 2u) << xml;
    EXPECT_NE(xml.find("diff: " + (m_dir / "out/good/frame_0000.diff.png").string()), std::string::npos) << xml;
    const std::string json = file("r.json");
    EXPECT_NE(json.find("\"diff\": \"" + (m_dir / "out/good/frame_0000.diff.png").string() + "\""),
              std::string::npos)
        << json;
    EXPECT_NE(json.find("\"max_error\": "), std::string::npos) << json;
    EXPECT_TRUE(fs::exists(m_dir / "out/good/frame_0000.diff.png"));
}

TEST_F(ReplayReport, MissingGoldenIsNamedAsSuch) {
    workspace(false);
    fs::create_directories(m_dir / "golden");
    const auto r = replay("--compare " + quoted(m_dir / "golden") + " --report " + quoted(m_dir / "r.xml"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("no golden image for technique 'good' frame 0: run with --update-goldens"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(count(file("r.xml"), "<failure type=\"missing_golden\""), 2u);
}

TEST_F(ReplayReport, ABrokenTechniqueIsAnErrorCaseAndTheOthersAreStillCompared) {
    workspace(false);
    ASSERT_EQ(replay("--update-goldens " + quoted(m_dir / "golden")).exit_code, 0);
    workspace(true);
    const auto r = replay("--compare " + quoted(m_dir / "golden") + " --report " + quoted(m_dir / "r.xml") +
                          " --report " + quoted(m_dir / "r.json"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("broken.frag:4:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("2 ok, 0 mismatch, 0 missing golden, 2 error"), std::string::npos) << r.output;
    const std::string xml = file("r.xml");
    EXPECT_EQ(count(xml, "<testcase "), 4u) << xml;
    EXPECT_EQ(count(xml, "<error type=\"error\" message=\"technique 'broken' did not build: "), 2u) << xml;
    EXPECT_NE(xml.find("failures=\"0\" errors=\"2\""), std::string::npos) << xml;
    EXPECT_EQ(count(file("r.json"), "\"status\": \"error\""), 2u);
}

TEST_F(ReplayReport, StdoutAndStderrLinesComeOutInTheOrderWritten) {
    workspace(true);
    const auto r = replay("");  // stdout and stderr go into one pipe
    ASSERT_EQ(r.exit_code, 2) << r.output;
    const auto frame_line = r.output.find((m_dir / "out/good/frame_0001.png").string());
    const auto summary_line = r.output.find("techniques did not build or write every frame: broken");
    ASSERT_NE(frame_line, std::string::npos) << r.output;
    ASSERT_NE(summary_line, std::string::npos) << r.output;
    EXPECT_LT(frame_line, summary_line) << r.output;
}

TEST_F(ReplayReport, ReportNameMustSayItsFormat) {
    workspace(false);
    const auto r = replay("--report " + quoted(m_dir / "r.txt"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("expected a .json (JSON) or .xml (JUnit XML) file name"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(m_dir / "out"));
}

TEST_F(ReplayReport, NanToleranceIsRefused) {
    workspace(false);
    EXPECT_EQ(replay("--compare " + quoted(m_dir) + " --tolerance nan").exit_code, 2);
}

struct Typo {
    const char* arguments;
    const char* expected;
};

class CommandLineTypos : public ::testing::TestWithParam<Typo> {};

TEST_P(CommandLineTypos, GetTheNearestKnownWord) {
    const auto r = run_tamarin(GetParam().arguments);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(GetParam().expected), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, CommandLineTypos,
    ::testing::Values(Typo{"replya ws", "unknown command 'replya'; did you mean 'replay'?"},
                      Typo{"replay ws --frame 3", "unknown option '--frame' for replay; did you mean '--frames'?"},
                      Typo{"--helpp", "unknown option '--helpp'; did you mean '--help'?"},
                      Typo{"watch ws --setle 5", "did you mean '--settle'?"},
                      Typo{"help nosuch", "no command named 'nosuch'"}));

TEST(CommandLine, VersionAndHelpAreCommandsAndFlags) {
    for (const char* arguments : {"--version", "version"}) {
        const auto r = run_tamarin(arguments);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        EXPECT_EQ(r.output.rfind("tamarin 0.", 0), 0u) << r.output;
    }
    for (const char* arguments : {"help", "--help"}) {
        const auto r = run_tamarin(arguments);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find("replay"), std::string::npos) << r.output;
    }
    const auto replay_help = run_tamarin("help replay");
    EXPECT_EQ(replay_help.exit_code, 0);
    EXPECT_NE(replay_help.output.find("--update-goldens"), std::string::npos) << replay_help.output;
}

}  // namespace
}  // namespace tamarin::testing
