// [SECTION] Knobs: the configurations measured for one technique
// [SECTION] Timing
// [SECTION] Only what the scene needs
// [SECTION] The run
#include "bench/bench_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

#include <unistd.h>

#include "gl/gpu_timer.h"
#include "render/texture_library.h"
#include "render/workspace_renderer.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

// [SECTION] Knobs: the configurations measured for one technique

struct Config {
    std::string knob, value;
    Workspace workspace;                 // modified copy
    FramePrecision precision = FramePrecision::srgb8;
    std::optional<CameraDesc> render_camera;  // set after creation: maps made for another view
};

bool generates_environment(const TextureBinding& b) { return b.generator == "environment"; }

bool has_environment(const TechniqueDesc& t) {
    return std::any_of(t.textures.begin(), t.textures.end(), generates_environment);
}

// The uniform a technique's plugin declares to weigh the environment it adds to the surface
// (base + env · reflection, the sphere-map seeds' u_reflection), or null.
const UniformDescription* environment_weight(const TechniqueDescription* declared) {
    return declared ? declared->find_uniform("u_reflection") : nullptr;
}

CameraDesc at_elevation(const CameraDesc& camera, double degrees) {
    CameraDesc c = camera;
    const double distance = glm::length(camera.eye - camera.target);
    const double e = glm::radians(degrees);
    c.eye = camera.target + distance * glm::dvec3(0.0, std::sin(e), std::cos(e));
    c.up = glm::dvec3(0.0, 1.0, 0.0);
    return c;
}

// For the environment comparison the surface colour is black and every technique weighs the
// environment by ½ (cube and equirect: (base + env) / 2; sphere: base + env · reflection), so
// the three lookups are compared on the environment alone.
void environment_only(Workspace& w, TechniqueDesc& t, const TechniqueDescription* declared, const fs::path& black) {
    // The black image is the bench's own, in a folder of its own: a read root for this run.
    w.asset_roots.push_back(black.parent_path());
    for (auto& b : t.textures) {
        if (generates_environment(b) || b.is_cube()) continue;
        TextureBinding solid;
        solid.sampler = b.sampler;
        solid.file = black;
        solid.filter = b.filter;
        solid.wrap = b.wrap;
        solid.where = b.where;
        b = std::move(solid);
    }
    if (const UniformDescription* weight = environment_weight(declared)) {
        std::erase_if(t.uniforms, [&](const UniformSetting& u) { return u.name == weight->name; });
        t.uniforms.push_back({weight->name, {0.5}, {}, t.where});
    }
}

// `declared`: the technique's plugin's description (null without one).
std::vector<Config> configurations(const Workspace& base, const TechniqueDesc& technique,
                                   const TechniqueDescription* declared, bool quick, const fs::path& black) {
    std::vector<Config> out;
    const auto add = [&](std::string knob, std::string value, const std::function<void(Workspace&, TechniqueDesc&)>& edit,
                         FramePrecision precision = FramePrecision::srgb8) {
        Config c{std::move(knob), std::move(value), base, precision, std::nullopt};
        c.workspace.techniques.clear();
        TechniqueDesc t = technique;
        edit(c.workspace, t);
        c.workspace.techniques.push_back(std::move(t));
        out.push_back(std::move(c));
    };
    add("baseline", "workspace", [](Workspace&, TechniqueDesc&) {});
    if (has_environment(technique)) {
        for (int size : quick ? std::vector{64, 256} : std::vector{32, 128, 512, 2048})
            add("env_resolution", std::to_string(size), [size](Workspace&, TechniqueDesc& t) {
                for (auto& b : t.textures)
                    if (generates_environment(b)) {
                        b.generator_size = size;
                        b.face_size = size;
                    }
            });
        for (int degrees : quick ? std::vector{0, 60} : std::vector{0, 30, 60, 85}) {
            add("view_elevation", std::to_string(degrees), [degrees, declared, &black](Workspace& w, TechniqueDesc& t) {
                w.scene.camera = at_elevation(w.scene.camera, degrees);
                environment_only(w, t, declared, black);
            });
            // The seed's point: a sphere map is made for one view. Made for the workspace's
            // camera, then seen from another.
            if (degrees != 0) {
                add("view_elevation_fixed_map", std::to_string(degrees),
                    [declared, &black](Workspace& w, TechniqueDesc& t) { environment_only(w, t, declared, black); });
                out.back().render_camera = at_elevation(base.scene.camera, degrees);
            }
        }
    }
    // The cube has four vertices per face whatever the tessellation: nothing to measure there.
    if (base.scene.mesh.kind != MeshKind::cube) {
        for (int segments : quick ? std::vector{16, 64} : std::vector{8, 16, 64, 256})
            add("tessellation", std::to_string(segments) + "x" + std::to_string(segments / 2),
                [segments](Workspace& w, TechniqueDesc&) {
                    w.scene.mesh.segments = segments;
                    w.scene.mesh.rings = segments / 2;
                });
    }
    std::vector<std::pair<const char*, TextureFilter>> filters = {{"nearest", TextureFilter::nearest},
                                                                  {"bilinear", TextureFilter::bilinear},
                                                                  {"trilinear", TextureFilter::trilinear}};
    if (anisotropic_filtering_available()) filters.emplace_back("anisotropic_16x", TextureFilter::anisotropic);
    for (auto [name, filter] : filters)
        add("texture_filter", name, [filter = filter](Workspace&, TechniqueDesc& t) {
            for (auto& b : t.textures)
                if (!generates_environment(b) && !b.is_cube()) b.filter = filter;
        });
    add("target_precision", "rgba8_srgb", [](Workspace&, TechniqueDesc&) {});
    if (!quick) add("target_precision", "rgba16f", [](Workspace&, TechniqueDesc&) {}, FramePrecision::float16);
    add("target_precision", "rgba32f", [](Workspace&, TechniqueDesc&) {}, FramePrecision::float32);
    return out;
}

// [SECTION] Timing

// Frames are timed in consecutive blocks; a block's time is its mean frame time. Load from other
// processes only ever adds time, so the fastest block is the estimate of what the configuration
// costs, and the median and slowest blocks show how noisy the measurement was.
constexpr int k_blocks = 5;

struct Timing {
    double best = 0, median = 0, worst = 0;  // over the blocks' mean frame times
    bool gpu = false;
};

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    const double index = p * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(index));
    const auto hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (index - static_cast<double>(lo));
}

// A CPU rasteriser's GL_TIME_ELAPSED is not its frame time (gl/gpu_timer.h): its frames are
// timed by the wall clock around glFinish, which is what the CPU really spends.
Timing time_frames(TechniqueRenderer& technique, const FrameTarget& target, int frames, int warm_up_ms) {
    gl::Query query = gl::Query::create();
    std::vector<double> gpu, wall;
    // Untimed frames first, at least 3 and warm_up_ms: drivers compile state-dependent variants
    // on first use, and llvmpipe's worker threads and the CPU clock take a while to settle (the
    // first configuration of a technique measured up to 1.7x its later twins without this).
    const auto warm_start = std::chrono::steady_clock::now();
    for (int f = 0; f < 3 || std::chrono::steady_clock::now() - warm_start < std::chrono::milliseconds(warm_up_ms); ++f) {
        (void)technique.render({0, 0.0, 0.0}, target);
        glFinish();
    }
    const int per_block = std::max(1, frames / k_blocks);
    for (int f = 0; f < per_block * k_blocks; ++f) {
        const auto start = std::chrono::steady_clock::now();
        glBeginQuery(GL_TIME_ELAPSED, query.name());
        (void)technique.render({static_cast<std::uint32_t>(f), 0.0, 0.0}, target);
        glEndQuery(GL_TIME_ELAPSED);
        glFinish();
        wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        GLuint64 ns = 0;
        glGetQueryObjectui64v(query.name(), GL_QUERY_RESULT, &ns);
        gpu.push_back(static_cast<double>(ns) * 1e-6);
    }
    Timing t;
    // A driver without a working timer reports zeros; fall back to the wall clock then.
    t.gpu = gl::timer_measures_rasterisation() && percentile(gpu, 0.5) > 0.0;
    const auto& v = t.gpu ? gpu : wall;
    std::vector<double> blocks;
    for (int b = 0; b < k_blocks; ++b) {
        double sum = 0.0;
        for (int f = 0; f < per_block; ++f) sum += v[static_cast<std::size_t>(b * per_block + f)];
        blocks.push_back(sum / per_block);
    }
    t.best = *std::min_element(blocks.begin(), blocks.end());
    t.median = percentile(blocks, 0.5);
    t.worst = *std::max_element(blocks.begin(), blocks.end());
    return t;
}

// FNV-1a over the frame's size, type and pixels: configurations with equal hashes drew the same.
std::string pixel_hash(const Image& image) {
    std::uint64_t h = 1469598103934665603ull;
    const auto mix = [&](std::uint64_t byte) { h = (h ^ byte) * 1099511628211ull; };
    for (int v : {image.width, image.height, image.channels, static_cast<int>(image.type)})
        for (int b = 0; b < 4; ++b) mix((static_cast<unsigned>(v) >> (8 * b)) & 0xFF);
    for (std::uint8_t byte : image.pixels) mix(byte);
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
    return text;
}

// [SECTION] Only what the scene needs

std::vector<NeedsPoint> measure_needs(WorkspaceRenderer& renderer, WorkspaceRenderer& fresh, int frames) {
    std::vector<NeedsPoint> out;
    TechniqueRenderer& technique = renderer.technique(0);
    const auto ms_since = [](auto start) {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    };
    // A replay of a static scene renders frame 0 once and writes it for every frame.
    auto start = std::chrono::steady_clock::now();
    auto once = renderer.render_image(0, {0, 0.0, 0.0});
    for (int f = 1; f < frames; ++f) {
        if (technique.is_time_dependent()) (void)renderer.render_image(0, {static_cast<std::uint32_t>(f), 0.0, 0.0});
    }
    const double with_ms = ms_since(start);
    start = std::chrono::steady_clock::now();
    for (int f = 0; f < frames; ++f) (void)renderer.render_image(0, {static_cast<std::uint32_t>(f), 0.0, 0.0});
    const double without_ms = ms_since(start);
    out.push_back({"replay of " + std::to_string(frames) + " frames of a static technique", with_ms, without_ms, "ms",
                   technique.is_time_dependent() ? "time-dependent: every frame rendered" : "1 render + readback",
                   std::to_string(frames) + " renders + readbacks"});

    // Uniform uploads from a fresh start: only values that changed since the last upload are sent.
    TechniqueRenderer& first_use = fresh.technique(0);
    for (int f = 0; f < frames; ++f) (void)first_use.render({static_cast<std::uint32_t>(f), 0.0, 0.0}, fresh.target());
    glFinish();
    const std::size_t uploads = first_use.uniform_uploads();
    const std::size_t slots = first_use.uniform_slot_count();
    out.push_back({"uniform uploads over " + std::to_string(frames) + " frames", static_cast<double>(uploads),
                   static_cast<double>(slots * static_cast<std::size_t>(frames)), "uploads",
                   "all on frame 0",
                   std::to_string(slots) + " active uniforms × " + std::to_string(frames) + " frames"});
    // Vertex data: each attribute stream is uploaded when a program first reads it.
    const GpuMesh& mesh = renderer.mesh();
    out.push_back({"mesh bytes on the GPU", static_cast<double>(mesh.uploaded_bytes()),
                   static_cast<double>(mesh.all_attribute_bytes()), "bytes", mesh.uploaded_attributes() + " + indices",
                   "every attribute + indices"});
    return out;
}

// [SECTION] The run

std::string reference_key(const Workspace& w, const std::string& technique, bool clamp) {
    const CameraDesc& c = w.scene.camera;
    char key[256];
    std::snprintf(key, sizeof key, "%s|%d|%.9g,%.9g,%.9g", technique.c_str(), clamp ? 1 : 0, c.eye.x, c.eye.y, c.eye.z);
    return key;
}

}  // namespace

Expected<BenchReport> run_bench(const BenchOptions& options, const std::string& device) {
    BenchReport report;
    report.device = device;
    const int width = options.width > 0 ? options.width : (options.quick ? 128 : 256);
    const int height = options.height > 0 ? options.height : width;
    const int frames = options.frames > 0 ? options.frames : (options.quick ? 5 : 30);
    std::vector<fs::path> path = options.plugin_dirs;
    for (auto& dir : PluginRegistry::default_search_path()) path.push_back(dir);
    PluginRegistry plugins(path, nullptr);
    const ShaderLibrary library = ShaderLibrary::default_library();

    // A 1×1 black image for the environment-only configurations.
    // In a folder of its own, which the configurations add to their read roots (textures are
    // read only inside the workspace and its asset folders).
    std::error_code made_ec;
    const fs::path black_dir = fs::weakly_canonical(fs::temp_directory_path(), made_ec) /
                               ("tamarin_bench_" + std::to_string(::getpid()));
    fs::create_directories(black_dir, made_ec);
    const fs::path black = black_dir / "black.png";
    struct Cleanup {
        fs::path folder;
        ~Cleanup() { std::error_code ec; fs::remove_all(folder, ec); }
    } cleanup{black_dir};
    if (auto s = save_image(make_image(1, 1, 3, PixelType::u8, ColorEncoding::srgb), black); !s) return s.error();

    // Every configuration first, so that progress can say how far along the run is.
    struct Planned {
        std::size_t workspace, technique;
        Config config;
    };
    std::vector<Workspace> workspaces;
    std::vector<Planned> planned;
    for (const auto& folder : options.workspaces) {
        auto workspace = load_workspace(folder);
        if (!workspace) return workspace.error();
        // The reference renderer intersects the built-in meshes' analytic surfaces.
        if (workspace->scene.mesh.file)
            return Diagnostic::error(workspace->scene.mesh.where.file, workspace->scene.mesh.where.line,
                                     workspace->scene.mesh.where.column,
                                     "bench measures against the analytic surfaces of the built-in meshes; "
                                     "this workspace draws a model file");
        workspaces.push_back(std::move(*workspace));
        const Workspace& w = workspaces.back();
        for (std::size_t t = 0; t < w.techniques.size(); ++t) {
            // What the plugin declares decides the environment-only knobs; a plugin that does
            // not load fails later, when its configurations are planned, with its message.
            std::optional<TechniqueDescription> declared;
            if (!w.techniques[t].plugin.empty())
                if (auto plugin = plugins.load(w.techniques[t].plugin))
                    if (auto description = (*plugin)->describe()) declared = std::move(*description);
            for (auto& config : configurations(w, w.techniques[t], declared ? &*declared : nullptr, options.quick, black))
                planned.push_back({workspaces.size() - 1, t, std::move(config)});
        }
    }

    std::size_t done = 0;
    for (std::size_t wi = 0; wi < workspaces.size(); ++wi) {
        const Workspace* workspace = &workspaces[wi];
        std::map<std::string, ReferenceFrame> references;
        std::set<std::string> failed_references;
        std::set<std::string> crashed_techniques;
        // Configurations of one technique whose frames are the same pixels do the same work (a
        // knob the technique ignores, an extension the driver lacks): timed once, so noise cannot
        // rank twins differently on the Pareto front.
        std::map<std::string, std::size_t> timed_images;  // technique + pixel hash -> point
        for (const Planned& entry : planned) {
            if (entry.workspace != wi) continue;
            const TechniqueDesc& technique = workspace->techniques[entry.technique];
            const Config& config = entry.config;
            ++done;
            std::fprintf(stderr, "[%zu/%zu] %s %s=%s …", done, planned.size(), technique.name.c_str(),
                         config.knob.c_str(), config.value.c_str());
            // A plugin that crashed earlier in this run is never entered again: the technique's
            // remaining configurations are skipped and the bench goes on.
            if (crashed_techniques.count(technique.name)) {
                std::fprintf(stderr, " skipped (its plugin crashed earlier in this run)\n");
                continue;
            }
            {
                auto plan = plan_workspace(config.workspace, plugins, library, "");
                if (!plan) return plan.error();
                Diagnostics diagnostics;
                auto renderer = WorkspaceRenderer::create(*plan, width, height, config.precision, diagnostics);
                if (!renderer) {
                    for (const auto& d : diagnostics)
                        if (d.severity == Severity::error) return d;
                    return Diagnostic::error("bench: technique '" + technique.name + "' failed to build");
                }
                Workspace seen = config.workspace;
                if (config.render_camera) {
                    renderer->set_camera(*config.render_camera);
                    seen.scene.camera = *config.render_camera;
                }
                BenchPoint point;
                point.workspace = workspace->name;
                point.technique = technique.name;
                const std::string& family = plan->techniques[0].description.family;
                point.family = family.empty() ? technique.name : family;
                point.knob = config.knob;
                point.value = config.value;
                auto image = renderer->render_image(0, {0, 0.0, 0.0});
                if (!image) return image.error();
                const std::string twin_key = technique.name + "|" + pixel_hash(*image);
                std::string twin_note;
                if (const auto twin = timed_images.find(twin_key); twin != timed_images.end()) {
                    const BenchPoint& timed = report.points[twin->second];
                    point.best_ms = timed.best_ms;
                    point.block_median_ms = timed.block_median_ms;
                    point.block_worst_ms = timed.block_worst_ms;
                    point.gpu_timer = timed.gpu_timer;
                    twin_note = " (the same pixels as " + timed.knob + "=" + timed.value + ": timed once)";
                } else {
                    // The run's first configuration also warms the process up (thread pool, clock).
                    const Timing timing = time_frames(renderer->technique(0), renderer->target(), frames,
                                                      report.points.empty() ? 300 : 20);
                    point.best_ms = timing.best;
                    point.block_median_ms = timing.median;
                    point.block_worst_ms = timing.worst;
                    point.gpu_timer = timing.gpu;
                    timed_images.emplace(twin_key, report.points.size());
                }
                const TechniquePlan& technique_plan = plan->techniques[0];
                const bool clamp = config.precision == FramePrecision::srgb8;
                const std::string key = reference_key(seen, technique.name, clamp);
                if (technique_plan.plugin && technique_plan.plugin->shade_reference() && !references.count(key) &&
                    !failed_references.count(key)) {
                    auto reference = render_reference(technique_plan, seen, width, height, 0.0, clamp);
                    if (reference) {
                        references.emplace(key, std::move(*reference));
                    } else {
                        // Reference shading that fails, or crashes behind the plugin guard: the
                        // technique is timed but not scored, and the bench goes on.
                        std::fprintf(stderr, "%s\n", format_diagnostic(reference.error()).c_str());
                        failed_references.insert(key);
                        if (technique_plan.plugin->faulted()) crashed_techniques.insert(technique.name);
                    }
                }
                if (references.count(key)) {
                    const ReferenceFrame& ref = references.at(key);
                    const glm::dvec4 clear = seen.scene.clear_color;
                    point.error = compare_with_reference(*image, ref.color, ref.coverage, glm::dvec3(clear));
                    point.scored = true;
                }
                char error[64] = "not scored (no reference shading)";
                if (point.scored) std::snprintf(error, sizeof error, "interior rmse %.5f", point.error.interior.rmse);
                std::fprintf(stderr, " %.3f ms (blocks up to %.3f), %s%s\n", point.best_ms, point.block_worst_ms, error,
                             twin_note.c_str());
                report.points.push_back(std::move(point));
            }
        }
        // The cost of what a scene does not need, on the workspace's first static technique.
        if (report.needs.empty()) {
            for (const auto& technique : workspace->techniques) {
                if (crashed_techniques.count(technique.name)) continue;
                Workspace single = *workspace;
                single.techniques = {technique};
                auto plan = plan_workspace(single, plugins, library, "");
                if (!plan) return plan.error();
                Diagnostics diagnostics;
                auto renderer = WorkspaceRenderer::create(*plan, width, height, FramePrecision::srgb8, diagnostics);
                if (!renderer || renderer->technique(0).is_time_dependent()) continue;
                auto fresh = WorkspaceRenderer::create(*plan, width, height, FramePrecision::srgb8, diagnostics);
                if (!fresh) continue;
                report.needs = measure_needs(*renderer, *fresh, frames * 6);
                for (auto& n : report.needs) n.what += " (" + technique.name + ")";
                break;
            }
        }
    }
    return report;
}

}  // namespace tamarin
