// The bench report: a CSV of every point, a Markdown table with the sphere / cube /
// equirectangular comparison and the cost of unneeded work, and a PNG plot of error against
// time with each family's Pareto front marked (gnuplot, from Debian's gnuplot-nox).
#pragma once

#include <filesystem>
#include <vector>

#include "bench/bench_runner.h"

namespace tamarin {

// Indices of the scored points that no other scored point of the same family beats on both
// time and interior RMSE, by family, then by time. A front across families would set a cheap
// technique for one problem (plain texturing) against the costly ones for another
// (environment mapping) and say nothing about either.
std::vector<std::size_t> pareto_front(const std::vector<BenchPoint>& points);

// Writes bench.csv, bench.md, and bench.png (through gnuplot) into `dir`; returns the paths
// written. Without gnuplot the CSV and Markdown are still written and the error says so.
Expected<std::vector<std::filesystem::path>> write_bench_report(const BenchReport& report,
                                                                const std::filesystem::path& dir);

}  // namespace tamarin
