// tamarin import: a RenderMonkey or Shader Designer project becomes a workspace folder. The
// report goes to stderr as file:line warnings (editors jump to them), one summary line to stdout.
#include <cstdio>

#include "app/commands.h"
#include "import/import_project.h"

namespace tamarin {

int import_command(const ImportOptions& options) {
    import::ImportOptions import_options;
    import_options.project = options.project;
    import_options.out = options.out.empty() ? std::filesystem::path(options.project.stem()) : options.out;
    import_options.media = options.media;
    import_options.replace = options.replace;
    auto summary = import::import_project(import_options);
    if (!summary) {
        std::fprintf(stderr, "%s\n", format_diagnostic(summary.error()).c_str());
        return k_exit_error;
    }
    for (const auto& item : summary->report) std::fprintf(stderr, "%s\n", format_diagnostic(item).c_str());
    std::printf("tamarin: wrote %s: %d technique%s", import_options.out.string().c_str(), summary->techniques,
                summary->techniques == 1 ? "" : "s");
    if (summary->skipped_effects) std::printf(", %d effect%s skipped", summary->skipped_effects, summary->skipped_effects == 1 ? "" : "s");
    std::printf(", %zu warning%s (also in import-report.txt); replay it with: tamarin replay %s\n",
                summary->report.items().size(), summary->report.items().size() == 1 ? "" : "s",
                import_options.out.string().c_str());
    return k_exit_ok;
}

}  // namespace tamarin
