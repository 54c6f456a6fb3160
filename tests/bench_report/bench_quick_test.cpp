// tamarin bench --quick on the gallery: every seed technique is timed and scored against the
// reference for every knob, the report files are written, and the accuracy figures say what
// the thesis says (a sphere map made for one view is wrong from another; a cube map is not).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <sys/wait.h>

#include "temp_folder.h"

namespace {

namespace fs = std::filesystem;

struct Row {
    std::map<std::string, std::string> fields;
    double number(const std::string& key) const { return std::stod(fields.at(key)); }
};

std::vector<Row> read_csv(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::vector<std::string> header;
    std::vector<Row> rows;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream s(line);
        for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
        if (header.empty()) {
            header = cells;
            continue;
        }
        Row row;
        for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row.fields[header[i]] = cells[i];
        rows.push_back(row);
    }
    return rows;
}

class BenchQuick : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        s_folder.emplace("tamarin_bench_");
        s_dir = s_folder->path() / "report";  // bench --out creates it; the log lies beside it
        const std::string command = std::string(TAMARIN_EXECUTABLE) + " bench --quick --size 64x64 --frames 2 --out '" +
                                    s_dir.string() + "' > '" + (s_dir.string() + ".log") + "' 2>&1";
        const int status = std::system(command.c_str());
        s_exit = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        s_rows = read_csv(s_dir / "bench.csv");
    }
    static void TearDownTestSuite() { s_folder.reset(); }
    static double rmse(const std::string& technique, const std::string& knob, const std::string& value) {
        for (const auto& r : s_rows)
            if (r.fields.at("technique") == technique && r.fields.at("knob") == knob && r.fields.at("value") == value)
                return r.number("interior_rmse");
        ADD_FAILURE() << "no row " << technique << " " << knob << "=" << value;
        return 0.0;
    }
    static std::optional<tamarin::testing::TempFolder> s_folder;
    static fs::path s_dir;
    static int s_exit;
    static std::vector<Row> s_rows;
};

std::optional<tamarin::testing::TempFolder> BenchQuick::s_folder;
fs::path BenchQuick::s_dir;
int BenchQuick::s_exit = -1;
std::vector<Row> BenchQuick::s_rows;

TEST_F(BenchQuick, WritesTheWholeReport) {
    ASSERT_EQ(s_exit, 0) << std::ifstream(s_dir.string() + ".log").rdbuf();
    for (const char* file : {"bench.csv", "bench.md", "bench.png"})
        EXPECT_GT(fs::file_size(s_dir / file), 100u) << file;
    std::ifstream md(s_dir / "bench.md");
    const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("## Environment lookups by camera elevation"), std::string::npos);
    EXPECT_NE(text.find("## Only what the scene needs"), std::string::npos);
    EXPECT_NE(text.find("★"), std::string::npos);  // a Pareto front is marked
}

TEST_F(BenchQuick, EverySeedTechniqueIsTimedAndScoredForEveryKnob) {
    std::map<std::string, std::set<std::string>> knobs;
    for (const auto& r : s_rows) {
        knobs[r.fields.at("technique")].insert(r.fields.at("knob"));
        EXPECT_GT(r.number("best_ms"), 0.0) << r.fields.at("technique");
        if (r.fields.at("scored") == "1") {  // an unscored row has no error fields at all
            EXPECT_EQ(r.fields.at("nan_or_inf"), "0") << r.fields.at("technique") << " " << r.fields.at("knob");
        }
    }
    for (const char* t : {"basic_texture", "multitexture", "sphere_map", "sphere_map_fragment", "sphere_map_phong",
                          "cube_map", "cube_map_phong", "equirect_map"}) {
        for (const char* k : {"baseline", "tessellation", "texture_filter", "target_precision"})
            EXPECT_TRUE(knobs[t].count(k)) << t << " lacks " << k;
        for (const auto& r : s_rows)
            if (r.fields.at("technique") == t) {
                EXPECT_EQ(r.fields.at("scored"), "1") << t;
            }
    }
    for (const char* t : {"sphere_map", "cube_map", "equirect_map"}) {
        EXPECT_TRUE(knobs[t].count("env_resolution")) << t;
        EXPECT_TRUE(knobs[t].count("view_elevation")) << t;
    }
}

TEST_F(BenchQuick, ConfigurationsThatDrawTheSamePixelsAreTimedOnce) {
    // Trilinear is the plugins' default filter, so texture_filter=trilinear draws the baseline's
    // pixels: one timing for both, or noise alone would rank twins differently on the front.
    // Anisotropic filtering draws other pixels and is timed on its own.
    const auto time_of = [&](const std::string& technique, const std::string& knob, const std::string& value) {
        for (const auto& r : s_rows)
            if (r.fields.at("technique") == technique && r.fields.at("knob") == knob && r.fields.at("value") == value)
                return r.fields.at("best_ms") + " " + r.fields.at("block_worst_ms");
        return std::string("missing");
    };
    for (const char* t : {"basic_texture", "multitexture", "cube_map"}) {
        const std::string baseline = time_of(t, "baseline", "workspace");
        ASSERT_NE(baseline, "missing") << t;
        EXPECT_EQ(time_of(t, "texture_filter", "trilinear"), baseline) << t;
        EXPECT_NE(time_of(t, "texture_filter", "anisotropic_16x"), baseline) << t;
    }
}

// dynamic_cube_map declares no reference shading: it is timed, and its error is nowhere a 0
// that would read as perfect.
TEST_F(BenchQuick, ATechniqueWithoutReferenceIsTimedButNotScored) {
    int rows = 0;
    for (const auto& r : s_rows) {
        if (r.fields.at("technique") != "dynamic_cube_map") continue;
        ++rows;
        EXPECT_GT(r.number("best_ms"), 0.0);
        EXPECT_EQ(r.fields.at("scored"), "0");
        for (const char* field : {"interior_max", "interior_rmse", "interior_psnr", "silhouette_max",
                                  "silhouette_rmse", "nan_or_inf"})
            EXPECT_EQ(r.fields.at(field), "") << field;
        EXPECT_EQ(r.fields.at("pareto"), "0");
    }
    EXPECT_GT(rows, 0);
    std::ifstream md(s_dir / "bench.md");
    const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
    const std::size_t row = text.find("| gallery | dynamic_cube_map |");
    ASSERT_NE(row, std::string::npos);
    EXPECT_NE(text.substr(row, text.find('\n', row) - row).find("| not scored |"), std::string::npos);
}

// A workspace whose only technique is unscored still gets its whole report, and a plot that
// says why it has no points (gnuplot alone fails on an empty set).
TEST(BenchUnscored, AWorkspaceWithNothingScoredStillWritesTheWholeReport) {
    const tamarin::testing::TempFolder folder("tamarin_bench_unscored_");
    const fs::path workspace = folder.path() / "unscored";
    fs::create_directories(workspace);
    std::ofstream(workspace / "workspace.toml") << "[[technique]]\nplugin = \"dynamic_cube_map\"\n";
    const fs::path out = folder.path() / "report";
    const std::string command = std::string(TAMARIN_EXECUTABLE) + " bench '" + workspace.string() +
                                "' --quick --size 32x32 --frames 1 --out '" + out.string() + "' > '" +
                                (out.string() + ".log") + "' 2>&1";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << std::ifstream(out.string() + ".log").rdbuf();
    for (const char* file : {"bench.csv", "bench.md", "bench.png"})
        EXPECT_GT(fs::file_size(out / file), 100u) << file;
    const auto rows = read_csv(out / "bench.csv");
    ASSERT_FALSE(rows.empty());
    for (const auto& r : rows) EXPECT_EQ(r.fields.at("interior_rmse"), "");
    std::ifstream log(out.string() + ".log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("not scored"), std::string::npos);
    EXPECT_EQ(text.find("interior rmse 0.0"), std::string::npos);
}

// A plugin whose reference shading crashes is timed and shown as not scored, with the crash
// named; the bench and the workspace's other technique go on.
TEST(BenchCrashingReference, IsTimedButNotScoredAndTheBenchGoesOn) {
    const tamarin::testing::TempFolder folder("tamarin_bench_crash_");
    const fs::path workspace = folder.path() / "crash";
    fs::create_directories(workspace);
    std::ofstream(workspace / "workspace.toml") << "[[technique]]\nplugin = \"misbehaving\"\n"
                                                   "[[technique]]\nplugin = \"basic_texture\"\n";
    const fs::path out = folder.path() / "report";
    const std::string command = "TAMARIN_TEST_MISBEHAVE=reference TAMARIN_SHADER_PATH='" TAMARIN_TEST_SHADER_DIR
                                "' timeout 300 " + std::string(TAMARIN_EXECUTABLE) + " bench '" + workspace.string() +
                                "' --quick --size 32x32 --frames 1 --plugin-path '" TAMARIN_TEST_PLUGIN_DIR
                                "' --out '" + out.string() + "' > '" + (out.string() + ".log") + "' 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream log(out.string() + ".log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text;
    EXPECT_NE(text.find("plugin 'misbehaving' crashed (SIGSEGV, an invalid memory access) in shade_reference()"),
              std::string::npos)
        << text;
    bool misbehaving = false, basic = false;
    for (const auto& r : read_csv(out / "bench.csv")) {
        if (r.fields.at("technique") == "misbehaving") {
            misbehaving = true;
            EXPECT_EQ(r.fields.at("scored"), "0");
        }
        if (r.fields.at("technique") == "basic_texture" && r.fields.at("scored") == "1") basic = true;
    }
    EXPECT_TRUE(misbehaving) << text;
    EXPECT_TRUE(basic) << text;
}

TEST_F(BenchQuick, ACpuRasteriserIsTimedByTheWallClock) {
    // llvmpipe's GL_TIME_ELAPSED covers recording the commands, not rasterising them (0.002 ms
    // for a frame that takes 0.5 ms): its timings must come from the wall clock, and the
    // report must say so.
    std::ifstream md(s_dir / "bench.md");
    const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
    if (text.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "not llvmpipe";
    ASSERT_FALSE(s_rows.empty());
    for (const auto& r : s_rows) EXPECT_EQ(r.fields.at("timer"), "wall") << r.fields.at("technique");
    EXPECT_NE(text.find("timed by the wall clock"), std::string::npos);
}

TEST_F(BenchQuick, SphereMapMadeForOneViewIsWrongFromAnotherAndCubeMapIsNot) {
    // The seed: cube mapping is right from every view; sphere mapping depends on the view the
    // map was made for. Seen from 60° above with a map made for 0°, the sphere map's error
    // must be several times that of a map made for the view; the cube map, one texture for all
    // views, is exactly as good either way.
    const double sphere_fixed = rmse("sphere_map", "view_elevation_fixed_map", "60");
    const double sphere_made = rmse("sphere_map", "view_elevation", "60");
    const double cube_fixed = rmse("cube_map", "view_elevation_fixed_map", "60");
    const double cube_made = rmse("cube_map", "view_elevation", "60");
    std::printf("interior RMSE at 60°: sphere map made for 0° %.4f, made for 60° %.4f; cube map %.4f / %.4f\n",
                sphere_fixed, sphere_made, cube_fixed, cube_made);
    EXPECT_GT(sphere_fixed, 3.0 * sphere_made);
    EXPECT_DOUBLE_EQ(cube_fixed, cube_made);
}

TEST_F(BenchQuick, BetterFilteringIsMoreAccurate) {
    // Against the footprint-filtered reference: nearest > bilinear > trilinear in error.
    const double nearest = rmse("basic_texture", "texture_filter", "nearest");
    const double bilinear = rmse("basic_texture", "texture_filter", "bilinear");
    const double trilinear = rmse("basic_texture", "texture_filter", "trilinear");
    EXPECT_GT(nearest, bilinear);
    EXPECT_GT(bilinear, trilinear);
}

}  // namespace
