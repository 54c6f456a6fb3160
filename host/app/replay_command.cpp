// tamarin replay: render every frame of every technique offscreen, write the images
// atomically, and optionally compare them with golden images.
#include <cmath>
#include <cstdio>

#include "app/commands.h"
#include "image/contact_sheet.h"

namespace tamarin {

namespace fs = std::filesystem;

namespace {

std::string frame_file_name(int frame, ImageFormat format) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.%s", frame, format == ImageFormat::exr ? "exr" : "png");
    return name;
}

// Returns true when the frame is within tolerance; false for a mismatch; nullopt on an error.
std::optional<bool> compare_frame(const Image& actual, const fs::path& golden_file,
                                  const fs::path& written, double tolerance) {
    auto golden = load_image(golden_file);
    if (!golden) {
        print_diagnostic(golden.error());
        return std::nullopt;
    }
    // Render targets are RGB; a golden saved with alpha is compared on its colour channels.
    Image expected = *golden;
    auto result = compare_images(actual, expected, tolerance);
    if (!result) {
        Diagnostic d = result.error();
        d.file = golden_file.string();
        print_diagnostic(d);
        return std::nullopt;
    }
    const bool ok = result->failing_pixels == 0;
    std::printf("%s: max %.4f rmse %.5f psnr %s dB, %llu of %llu pixels over %.4f: %s\n",
                written.string().c_str(), result->max_error, result->rmse,
                std::isinf(result->psnr) ? "inf" : std::to_string(result->psnr).c_str(),
                static_cast<unsigned long long>(result->failing_pixels),
                static_cast<unsigned long long>(result->pixel_count), tolerance,
                ok ? "ok" : "MISMATCH");
    if (!ok) {
        auto diff = difference_image(actual, expected);
        if (diff) {
            fs::path diff_file = written;
            diff_file.replace_extension(".diff.png");
            if (auto saved = save_image(*diff, diff_file); saved)
                std::printf("%s: difference image (largest error at %d,%d)\n",
                            diff_file.string().c_str(), result->max_error_x, result->max_error_y);
            else
                print_diagnostic(saved.error());
        }
    }
    return ok;
}

}  // namespace

int replay_command(const ReplayOptions& options) {
    auto session = open_session(options.session);
    if (!session) return k_exit_error;
    WorkspaceRenderer& renderer = *session->renderer;
    const Workspace& workspace = renderer.workspace();
    const fs::path out = options.out.empty() ? fs::path("out") / workspace.name : options.out;
    const int frames = options.frames.value_or(workspace.replay.frames);
    const double step = workspace.replay.time_step;

    bool all_match = true;
    std::vector<LabeledImage> first_frames;
    for (std::size_t t = 0; t < renderer.technique_count(); ++t) {
        TechniqueRenderer& technique = renderer.technique(t);
        // Nothing the programs read changes with time: every frame equals frame 0.
        const bool static_scene = !technique.is_time_dependent();
        std::optional<Image> image;
        for (int f = 0; f < frames; ++f) {
            if (!image || !static_scene) {
                FrameInfo info{static_cast<std::uint32_t>(f), f * step, f == 0 ? 0.0 : step};
                auto rendered = renderer.render_image(t, info);
                if (!rendered) {
                    print_diagnostic(rendered.error());
                    return k_exit_error;
                }
                image = std::move(*rendered);
                if (f == 0) first_frames.push_back({technique.name(), *image});
            }
            const fs::path file = out / technique.name() / frame_file_name(f, workspace.replay.format);
            if (auto saved = save_image(*image, file, {.exr_half = workspace.replay.exr_half}); !saved) {
                print_diagnostic(saved.error());
                return k_exit_error;
            }
            if (!options.compare) {
                std::printf("%s\n", file.string().c_str());
                continue;
            }
            const fs::path golden = *options.compare / technique.name() / file.filename();
            auto match = compare_frame(*image, golden, file, options.tolerance);
            if (!match) return k_exit_error;
            all_match = all_match && *match;
        }
    }
    // Side by side, every technique of the workspace on its first frame.
    if (first_frames.size() > 1) {
        auto sheet = make_contact_sheet(first_frames);
        if (!sheet) {
            print_diagnostic(sheet.error());
            return k_exit_error;
        }
        const fs::path file = out / "contact_sheet.png";
        if (auto saved = save_image(*sheet, file); !saved) {
            print_diagnostic(saved.error());
            return k_exit_error;
        }
        std::printf("%s\n", file.string().c_str());
    }
    return all_match ? k_exit_ok : k_exit_mismatch;
}

}  // namespace tamarin
