#include "plots.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "bfsph/atomic_file.hpp"
#include "bfsph/error.hpp"

namespace bfsph::post {

namespace fs = std::filesystem;

namespace {

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A title for gnuplot's double-quoted strings.
std::string gp_text(std::string s) {
  std::replace(s.begin(), s.end(), '"', '\'');
  return '"' + s + '"';
}

std::string series_data(const Series& s, const std::string& header) {
  std::ostringstream out;
  out.precision(9);
  out << "# " << header << "\n";
  for (std::size_t k = 0; k < s.size(); ++k) out << s.t[k] << ' ' << s.value[k] << '\n';
  return out.str();
}

// A PNG ends with its IEND chunk (length 0, type, CRC).
bool ends_like_a_png(const fs::path& file) {
  static constexpr std::array<char, 8> iend{'I', 'E', 'N', 'D', '\xAE', '\x42', '\x60', '\x82'};
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() < static_cast<std::streamoff>(iend.size())) return false;
  in.seekg(-static_cast<std::streamoff>(iend.size()), std::ios::end);
  std::array<char, 8> tail{};
  return in.read(tail.data(), tail.size()) && tail == iend;
}

}  // namespace

// The script's preamble: `outfile` may be set on the command line (we render to a temporary name).
std::string script_head(const std::string& name, const std::string& what, int width, int height) {
  std::ostringstream gp;
  gp << "# " << what << "\n"
     << "# Written by bfsph-postprocess; edit and rerun `gnuplot " << name << ".gp` here.\n"
     << "if (!exists(\"outfile\")) outfile = \"" << name << ".png\"\n"
     << "set terminal pngcairo size " << width << "," << height << " enhanced font \",11\"\n"
     << "set output outfile\n";
  return gp.str();
}

void render(const fs::path& dir, const std::string& name) {
  const auto png = dir / (name + ".png");
  write_atomically(png, [&](const fs::path& tmp) {
    const std::string cmd = "cd " + shell_quoted(dir.string()) + " && gnuplot -e " +
                            shell_quoted("outfile='" + tmp.filename().string() + "'") + " " +
                            shell_quoted(name + ".gp") + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) throw RunError("cannot start gnuplot");
    std::string output;
    std::array<char, 512> buf{};
    while (fgets(buf.data(), buf.size(), pipe)) output += buf.data();
    const int status = pclose(pipe);
    if (status != 0 || !fs::exists(tmp))
      throw RunError((dir / (name + ".gp")).string() + ": gnuplot failed: " + output);
    // gnuplot exits 0, silent, when the disk takes only part of the picture or none of it.
    if (!ends_like_a_png(tmp))
      throw WriteError(png.string() + ": the picture is incomplete (disk full?)");
  });
}

namespace {

// A simulated curve: NAME<suffix>.dat; the first of a plot is drawn solid, the others dashed.
struct Curve {
  std::string label, suffix;
  const Series& series;
};

void plot_series(const fs::path& dir, const std::string& name, const std::string& what,
                 const std::string& axes, const std::vector<Curve>& simulated,
                 const std::vector<LabelledSeries>& measured, const std::string& columns) {
  std::ostringstream gp;
  gp << script_head(name, what, 1000, 600) << axes << "set grid\nset key left top\nplot ";
  for (std::size_t k = 0; k < simulated.size(); ++k) {
    const auto& c = simulated[k];
    const auto file = name + c.suffix + ".dat";
    write_text_atomically(dir / file, series_data(c.series, columns + " (" + c.label + ")"));
    gp << (k ? ", \\\n     " : "") << '"' << file << "\" using 1:2 with lines lw 2 "
       << (k ? "dt 2 " : "") << "lc rgb \"" << (k ? "#7a9cd6" : "#1f4e9c") << "\" title "
       << gp_text(c.label) << " noenhanced";
  }
  for (std::size_t k = 0; k < measured.size(); ++k) {
    const auto ref = name + "_ref" + std::to_string(k);
    write_text_atomically(
        dir / (ref + ".dat"),
        series_data(measured[k].series, columns + " (" + measured[k].label + ")"));
    // Colours set, not gnuplot's next in turn: its third is the blue of the simulated curves.
    static constexpr const char* colours[] = {"#009e73", "#e69f00", "#d55e00"};
    gp << ", \\\n     \"" << ref << ".dat\" using 1:2 with points pt " << 7 + 2 * (k % 3)
       << " ps 0.8 lc rgb \"" << colours[k % 3] << "\" title " << gp_text(measured[k].label)
       << " noenhanced";
  }
  gp << "\n";
  write_text_atomically(dir / (name + ".gp"), gp.str());
  render(dir, name);
}

}  // namespace

bool gnuplot_available() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

void plot_gauge(const fs::path& dir, const std::string& gauge, double x, const Series& vol,
                const Series& top, const std::vector<LabelledSeries>& measured) {
  std::ostringstream axes;
  // noenhanced: in gnuplot's enhanced text a gauge named G3_bar is titled G3 with "bar" below.
  axes << "set title " << gp_text("gauge " + gauge + " (x = " + std::to_string(x) + " m)")
       << " noenhanced\n"
       << "set xlabel \"t [s]\"\nset ylabel \"depth above the bed [m]\"\n";
  plot_series(dir, "gauge_" + gauge, "Water depth at gauge " + gauge, axes.str(),
              {{"bfsph (vol)", "", vol}, {"bfsph (top)", "_top", top}}, measured, "t_s depth_m");
}

void plot_front(const fs::path& dir, const Series& simulated,
                const std::vector<LabelledSeries>& measured) {
  const std::string axes =
      "set title \"surge front\"\nset xlabel \"T = t (2g/L)^{1/2}\"\nset ylabel \"Z = front / "
      "L\"\n";
  plot_series(dir, "front", "Surge front position, dimensionless", axes, {{"bfsph", "", simulated}},
              measured, "T Z");
}

void plot_particles(const fs::path& dir, const std::string& name, const Snapshot& s,
                    std::span<const double> bed_x, std::span<const double> bed_h) {
  std::ostringstream bed;
  bed.precision(9);
  bed << "# x_m h_m (the bed, physical plane)\n";
  for (std::size_t k = 0; k < bed_x.size(); ++k) bed << bed_x[k] << ' ' << bed_h[k] << '\n';
  write_text_atomically(dir / "bed.dat", bed.str());
  std::ostringstream dat;
  dat.precision(7);
  dat << "# t = " << s.time << " s; columns: x_m y_m xi_m zeta_m p_Pa\n";
  double p_min = 0, p_max = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    dat << s.x[i] << ' ' << s.y[i] << ' ' << s.xi[i] << ' ' << s.zeta[i] << ' ' << s.p[i] << '\n';
    p_min = std::min(p_min, s.p[i]);
    p_max = std::max(p_max, s.p[i]);
  }
  write_text_atomically(dir / (name + ".dat"), dat.str());
  if (p_max <= p_min) p_max = p_min + 1;  // gnuplot refuses an empty colour range

  // Equal axes unless the domain is so flat that the water would be a hairline.
  double x_lo = bed_x.empty() ? 0 : bed_x.front(), x_hi = bed_x.empty() ? 1 : bed_x.back();
  double y_hi = 0;
  for (std::size_t i = 0; i < s.size(); ++i) y_hi = std::max(y_hi, s.y[i]);
  const double y_lo = bed_h.empty() ? 0 : *std::min_element(bed_h.begin(), bed_h.end());
  const bool equal_axes = (y_hi - y_lo) > 0.15 * (x_hi - x_lo);

  std::ostringstream gp;
  gp.precision(9);
  gp << script_head(name, "Particles coloured by pressure at t = " + std::to_string(s.time) + " s",
                    1600, 600)
     << "set multiplot layout 1,2 title \"t = " << s.time << " s\"\n"
     << "set palette rgb 33,13,10\nset cbrange [" << p_min << ":" << p_max << "]\n"
     << "set cblabel \"p [Pa]\"\nset key off\nset xrange [" << x_lo << ":" << x_hi << "]\n"
     << (equal_axes ? "set size ratio -1\n" : "")
     << "set title \"physical plane (x, y)\"\nset xlabel \"x [m]\"\nset ylabel \"y [m]\"\n"
     << "plot \"bed.dat\" using 1:2 with lines lw 2 lc rgb \"#6b4423\", \\\n"
     << "     \"" << name << ".dat\" using 1:2:5 with points pt 7 ps 0.3 lc palette\n"
     << "set title \"computational plane (xi, zeta)\"\nset xlabel \"xi [m]\"\n"
     << "set ylabel \"zeta [m]\"\n"
     << "plot 0 with lines lw 2 lc rgb \"#6b4423\", \\\n"
     << "     \"" << name << ".dat\" using 3:4:5 with points pt 7 ps 0.3 lc palette\n"
     << "unset multiplot\n";
  write_text_atomically(dir / (name + ".gp"), gp.str());
  render(dir, name);
}

void plot_surface(const fs::path& dir, std::span<const double> times, std::span<const double> x,
                  std::span<const std::vector<double>> depth) {
  std::ostringstream dat;
  dat.precision(7);
  dat << "# x_m t_s depth_m, one block per snapshot\n";
  double d_max = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    for (std::size_t j = 0; j < x.size(); ++j) {
      dat << x[j] << ' ' << times[k] << ' ' << depth[k][j] << '\n';
      d_max = std::max(d_max, depth[k][j]);
    }
    dat << '\n';
  }
  write_text_atomically(dir / "surface.dat", dat.str());
  std::ostringstream gp;
  gp << script_head("surface", "Water depth over x and t (bfsph-postprocess surface.csv)", 1000,
                    700)
     << "set view map\nset pm3d map corners2color c1\nset palette rgb 33,13,10\n"
     << "set cbrange [0:" << (d_max > 0 ? d_max : 1) << "]\nset cblabel \"depth [m]\"\n"
     << "set xlabel \"x [m]\"\nset ylabel \"t [s]\"\nset title \"water depth\"\nset key off\n"
     << "set xrange [" << (x.empty() ? 0 : x.front()) << ":" << (x.empty() ? 1 : x.back())
     << "]\nset yrange [" << (times.empty() ? 0 : times.front()) << ":"
     << (times.size() > 1 ? times.back() : 1) << "]\n"
     << "splot \"surface.dat\" using 1:2:3 with pm3d\n";
  write_text_atomically(dir / "surface.gp", gp.str());
  render(dir, "surface");
}

}  // namespace bfsph::post
