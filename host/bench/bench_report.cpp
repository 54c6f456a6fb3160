#include "bench/bench_report.h"

#include "core/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace tamarin {

namespace fs = std::filesystem;

namespace {

std::string number(double v, const char* format = "%.4g") {
    if (std::isinf(v)) return "inf";
    if (std::isnan(v)) return "nan";
    char text[64];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

// "2.02 ms", "540 uploads", "90480 bytes": counts whole, times to 4 digits.
std::string quantity(double v, const std::string& unit) {
    const bool whole = std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15;
    return number(v, whole ? "%.0f" : "%.4g") + " " + unit;
}

// For a gnuplot string in double quotes: no quote or backslash of its own.
std::string plain(std::string text) {
    std::erase_if(text, [](char c) { return c == '"' || c == '\\'; });
    return text;
}

// For a gnuplot string in single quotes: no quote of its own.
std::string quote_free(std::string text) {
    std::erase_if(text, [](char c) { return c == '\'' || c == '"' || c == '\\'; });
    return text;
}

// Which clock timed the frames, for the report's header.
std::string clock_used(const BenchReport& report) {
    const auto gpu = std::count_if(report.points.begin(), report.points.end(), [](const BenchPoint& p) { return p.gpu_timer; });
    if (gpu == static_cast<std::ptrdiff_t>(report.points.size()))
        return "timed by GL_TIME_ELAPSED queries";
    if (gpu == 0)
        return "timed by the wall clock around glFinish (a CPU rasteriser, or a driver without a working timer "
               "query: its GL_TIME_ELAPSED does not cover the rasterisation)";
    return "timed by GL_TIME_ELAPSED where the driver answered, else the wall clock around glFinish (csv: clock)";
}


}  // namespace

std::vector<std::size_t> pareto_front(const std::vector<BenchPoint>& points) {
    std::vector<std::size_t> front;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!points[i].scored) continue;
        bool dominated = false;
        for (std::size_t j = 0; j < points.size() && !dominated; ++j) {
            if (i == j || !points[j].scored || points[j].family != points[i].family) continue;
            const auto& a = points[j];
            const auto& b = points[i];
            dominated = a.best_ms <= b.best_ms && a.error.interior.rmse <= b.error.interior.rmse &&
                        (a.best_ms < b.best_ms || a.error.interior.rmse < b.error.interior.rmse);
        }
        if (!dominated) front.push_back(i);
    }
    std::sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) {
        if (points[a].family != points[b].family) return points[a].family < points[b].family;
        return points[a].best_ms < points[b].best_ms;
    });
    return front;
}

Expected<std::vector<fs::path>> write_bench_report(const BenchReport& report, const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return Diagnostic::error(dir.string(), 0, 0, "cannot create the bench folder: " + ec.message());
    std::vector<fs::path> written;
    const std::vector<std::size_t> front = pareto_front(report.points);
    const std::set<std::size_t> on_front(front.begin(), front.end());

    std::ostringstream csv;
    csv << "workspace,technique,family,knob,value,best_ms,block_median_ms,block_worst_ms,timer,scored,"
           "interior_max,interior_rmse,interior_psnr,silhouette_max,silhouette_rmse,nan_or_inf,pareto\n";
    for (std::size_t i = 0; i < report.points.size(); ++i) {
        const BenchPoint& p = report.points[i];
        csv << p.workspace << ',' << p.technique << ',' << p.family << ',' << p.knob << ',' << p.value << ','
            << number(p.best_ms, "%.5f") << ',' << number(p.block_median_ms, "%.5f") << ',' << number(p.block_worst_ms, "%.5f")
            << ',' << (p.gpu_timer ? "gpu" : "wall") << ',' << (p.scored ? 1 : 0) << ',';
        // A technique without reference shading has no error: empty fields, never a 0 that
        // reads as perfect.
        if (p.scored)
            csv << number(p.error.interior.max_abs, "%.6f") << ',' << number(p.error.interior.rmse, "%.6f") << ','
                << number(p.error.interior.psnr, "%.3f") << ',' << number(p.error.silhouette.max_abs, "%.6f") << ','
                << number(p.error.silhouette.rmse, "%.6f") << ',' << p.error.all.nan_or_inf << ',';
        else
            csv << ",,,,,,";
        csv << (on_front.count(i) ? 1 : 0) << '\n';
    }
    if (auto s = write_file_atomically(dir / "bench.csv", csv.str()); !s) return s.error();
    written.push_back(dir / "bench.csv");

    std::ostringstream md;
    md << "# tamarin bench\n\nDevice: " << report.device
       << ". Time per frame: the fastest of 5 blocks of frames (the median and slowest block in brackets; configurations of one technique that draw the same pixels are timed once), " << clock_used(report)
       << ". Error: linear colour against the double-precision reference; "
          "interior pixels apart from silhouette pixels, whose coverage differs for reasons that "
          "are not shading error. ★ = on its family's Pareto front of time against interior RMSE (a "
          "family: the techniques that solve the same problem, as each plugin declares).\n\n";
    md << "| workspace | technique | knob | value | time ms | interior max | interior RMSE | PSNR dB | "
          "silhouette RMSE | NaN/Inf |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < report.points.size(); ++i) {
        const BenchPoint& p = report.points[i];
        md << "| " << p.workspace << " | " << p.technique << (on_front.count(i) ? " ★" : "") << " | " << p.knob
           << " | " << p.value << " | " << number(p.best_ms, "%.3f") << " [" << number(p.block_median_ms, "%.3f") << "–"
           << number(p.block_worst_ms, "%.3f") << "] | ";
        if (p.scored)
            md << number(p.error.interior.max_abs, "%.4f") << " | " << number(p.error.interior.rmse, "%.5f") << " | "
               << number(p.error.interior.psnr, "%.1f") << " | " << number(p.error.silhouette.rmse, "%.4f") << " | "
               << p.error.all.nan_or_inf << " |\n";
        else
            md << "not scored | – | – | – | – |\n";
    }
    // Environment lookups side by side, by camera elevation, on the environment alone (black
    // surface, environment weighted ½): the seed says cube mapping is always right and sphere
    // mapping worse at some view angles.
    std::map<std::string, std::map<std::string, double>> by_view;
    std::set<std::string> views;
    for (const auto& p : report.points)
        if (p.scored && (p.knob == "view_elevation" || p.knob == "view_elevation_fixed_map")) {
            const std::string column = p.value + (p.knob == "view_elevation" ? "°" : "° (map for 0°)");
            by_view[p.technique][column] = p.error.interior.rmse;
            views.insert(column);
        }
    if (!by_view.empty()) {
        md << "\n## Environment lookups by camera elevation (interior RMSE, environment alone)\n\n"
              "Black surface, environment weighted ½ in every technique; \"map for 0°\": the sphere map made "
              "for the workspace's camera, then seen from the higher one.\n\n| technique |";
        for (const auto& v : views) md << ' ' << v << " |";
        md << "\n|---|";
        for (std::size_t i = 0; i < views.size(); ++i) md << "---|";
        md << '\n';
        for (const auto& [technique, row] : by_view) {
            md << "| " << technique << " |";
            for (const auto& v : views) md << ' ' << (row.count(v) ? number(row.at(v), "%.5f") : "–") << " |";
            md << '\n';
        }
    }
    if (!report.needs.empty()) {
        md << "\n## Only what the scene needs\n\n| what | with | without | ratio |\n|---|---|---|---|\n";
        for (const auto& n : report.needs)
            md << "| " << n.what << " | " << quantity(n.with_value, n.unit) << " (" << n.with_detail << ") | "
               << quantity(n.without_value, n.unit) << " (" << n.without_detail << ") | "
               << number(n.with_value > 0 ? n.without_value / n.with_value : 0.0, "%.1f") << "× |\n";
    }
    if (auto s = write_file_atomically(dir / "bench.md", md.str()); !s) return s.error();
    written.push_back(dir / "bench.md");

    // The plot: one data block per technique, then the front.
    std::ostringstream data;
    std::vector<std::string> techniques;
    for (const auto& p : report.points)
        if (p.scored && std::find(techniques.begin(), techniques.end(), p.technique) == techniques.end())
            techniques.push_back(p.technique);
    for (const auto& t : techniques) {
        data << "# " << t << '\n';
        for (const auto& p : report.points)
            if (p.scored && p.technique == t)
                data << number(std::max(p.best_ms, 1e-4), "%.6f") << ' '
                     << number(std::max(p.error.interior.rmse, 1e-6), "%.8f") << '\n';
        data << "\n\n";
    }
    std::vector<std::string> families;  // one front line each, in the front's order
    for (std::size_t i : front)
        if (families.empty() || families.back() != report.points[i].family) families.push_back(report.points[i].family);
    for (const auto& family : families) {
        data << "# pareto " << family << '\n';
        for (std::size_t i : front)
            if (report.points[i].family == family)
                data << number(std::max(report.points[i].best_ms, 1e-4), "%.6f") << ' '
                     << number(std::max(report.points[i].error.interior.rmse, 1e-6), "%.8f") << '\n';
        data << "\n\n";
    }
    if (auto s = write_file_atomically(dir / "bench.dat", data.str()); !s) return s.error();
    std::ostringstream script;
    script << "set terminal pngcairo size 1100,750 font 'DejaVu Sans,11'\n"
           << "set output '" << (dir / ".bench.png.tmp").string() << "'\n"
           // Double quotes: gnuplot expands \n only there. The device string keeps no quote of its own.
           << "set title \"Tamarin bench: error against time per frame\\n" << plain(report.device) << "\" noenhanced\n"
           << "set xlabel 'time per frame (ms, log)'\nset ylabel 'interior RMSE, linear (log)'\n"
           << "set logscale xy\nset grid\nset key outside right top noenhanced\n";
    if (techniques.empty()) {
        // Nothing has reference shading: gnuplot cannot range an empty set, so the axes are
        // fixed and the plot says why it is empty instead of failing. (A constant above the
        // y range draws nothing; NaN or 1/0 would be an error of their own.)
        script << "set xrange [0.01:100]\nset yrange [1e-6:1]\n"
                  "set label 1 'no technique is scored: none has reference shading (see bench.md)' "
                  "at graph 0.5, 0.5 center noenhanced\nplot 1e9 notitle\n";
    } else {
        script << "plot ";
        for (std::size_t i = 0; i < techniques.size(); ++i)
            script << "'" << (dir / "bench.dat").string() << "' index " << i << " with points pt " << (i % 13) + 1
                   << " ps 1.4 title '" << techniques[i] << "', ";
        for (std::size_t f = 0; f < families.size(); ++f)
            script << "'" << (dir / "bench.dat").string() << "' index " << techniques.size() + f
                   << " with linespoints lw 2 dt " << (f % 5) + 1 << " lc rgb 'black' pt 7 ps 0.6 title 'Pareto front: "
                   << quote_free(families[f]) << "'" << (f + 1 < families.size() ? ", " : "\n");
        if (families.empty()) script << "1e9 notitle\n";
    }
    if (auto s = write_file_atomically(dir / "bench.gnuplot", script.str()); !s) return s.error();
    written.push_back(dir / "bench.gnuplot");
    const std::string command = "gnuplot '" + (dir / "bench.gnuplot").string() + "' 2>&1";
    if (std::system(("command -v gnuplot >/dev/null 2>&1")) != 0)
        return Diagnostic::error((dir / "bench.png").string(), 0, 0,
                                 "gnuplot not found: install Debian's gnuplot-nox for the plot (CSV and "
                                 "Markdown were written)");
    if (std::system(command.c_str()) != 0)
        return Diagnostic::error((dir / "bench.gnuplot").string(), 0, 0, "gnuplot failed on the plot script");
    fs::rename(dir / ".bench.png.tmp", dir / "bench.png", ec);
    if (ec) return Diagnostic::error((dir / "bench.png").string(), 0, 0, "cannot write the plot: " + ec.message());
    written.push_back(dir / "bench.png");
    return written;
}

}  // namespace tamarin
