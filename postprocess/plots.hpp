// PNG plots under OUT/plots, rendered headless by gnuplot (pngcairo). Each plot keeps its data
// (.dat) and script (.gp) next to the picture, so a user can restyle it and rerun
// `gnuplot NAME.gp` in that folder.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "bfsph/run_folder.hpp"
#include "reference_data.hpp"

namespace bfsph::post {

// True when a `gnuplot` executable is on PATH.
bool gnuplot_available();

struct LabelledSeries {
  std::string label;
  Series series;
};

// Building blocks for plots defined elsewhere (cavity.cpp): the .gp preamble (pngcairo, `outfile`
// overridable) and rendering dir/NAME.gp to dir/NAME.png atomically (RunError on failure).
std::string script_head(const std::string& name, const std::string& what, int width, int height);
void render(const std::filesystem::path& dir, const std::string& name);

// Each writes NAME.dat (+ NAME_refK.dat), NAME.gp and renders NAME.png (under a temporary name,
// then renamed); throws RunError with gnuplot's message when rendering fails.

// Depth against time at one gauge: the vol depth solid, the top depth dashed (NAME_top.dat), with
// the measurements when declared.  NAME = gauge_<gauge>.
void plot_gauge(const std::filesystem::path& dir, const std::string& gauge, double x,
                const Series& vol, const Series& top, const std::vector<LabelledSeries>& measured);

// Surge front Z = front/L against T = t sqrt(2g/L), with the measurements.  NAME = front.
void plot_front(const std::filesystem::path& dir, const Series& simulated,
                const std::vector<LabelledSeries>& measured);

// Particles coloured by pressure, physical plane (with the bed line) and computational plane side
// by side.  NAME = `name`; the bed line goes to bed.dat (shared by these plots).
void plot_particles(const std::filesystem::path& dir, const std::string& name,
                    const Snapshot& snapshot, std::span<const double> bed_x,
                    std::span<const double> bed_h);

// The water depth over x and t (surface.csv's depth as a map: x across, t up), so that a bore, its
// reflections and the wet-dry fronts read as lines.  NAME = surface.
void plot_surface(const std::filesystem::path& dir, std::span<const double> times,
                  std::span<const double> x, std::span<const std::vector<double>> depth);

}  // namespace bfsph::post
