#include "cavity.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "bfsph/atomic_file.hpp"
#include "bfsph/error.hpp"
#include "operators/kernels.hpp"
#include "plots.hpp"

namespace bfsph::post {

namespace fs = std::filesystem;

namespace {

// Shepard-normalised kernel sum of u or v at (x, y); NaN where no particle is within the support.
double shepard(const Snapshot& s, const std::vector<double>& volume,
               const operators::Kernel& kernel, double x, double y, bool want_u) {
  double num = 0, den = 0;
  const double reach = kernel.support_radius();
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double dx = s.x[j] - x, dy = s.y[j] - y;
    if (std::abs(dx) >= reach || std::abs(dy) >= reach) continue;
    const double w = volume[j] * kernel.value(std::hypot(dx, dy));
    num += w * (want_u ? s.u[j] : s.v[j]);
    den += w;
  }
  return den > 0 ? num / den : std::nan("");
}

// RMSE over the table's interior points (0 < s < 1), sampling the snapshot at each.
std::optional<double> rmse(const CavityTable& t, const std::function<double(double)>& sample,
                           std::size_t& points) {
  double sum = 0;
  points = 0;
  for (std::size_t k = 0; k < t.s.size(); ++k) {
    if (t.s[k] <= 1e-9 || t.s[k] >= 1 - 1e-9) continue;
    const double d = sample(t.s[k]) - t.value[k];
    if (!std::isfinite(d)) continue;
    sum += d * d;
    ++points;
  }
  if (points == 0) return std::nullopt;
  return std::sqrt(sum / static_cast<double>(points));
}

}  // namespace

double kinetic_energy(const Snapshot& s, const std::vector<double>& volume) {
  double e = 0;
  for (std::size_t j = 0; j < s.size(); ++j)
    e += 0.5 * volume[j] * (s.u[j] * s.u[j] + s.v[j] * s.v[j]);
  return e;
}

CavityResult analyse_cavity(const CaseConfig& config, const CaseData& case_data,
                            const Snapshot& last, const std::vector<double>& volume,
                            const std::vector<double>& times, const std::vector<double>& energy) {
  CavityResult r;
  const double x0 = config.geometry.x_min, L = config.geometry.x_max - config.geometry.x_min;
  const double H = config.geometry.height, U = config.physics.lid_velocity;
  const double nu = config.physics.nu;
  r.re = nu > 0 ? std::abs(U) * L / nu : std::nan("");
  r.dx = case_data.dx;
  r.resolution = L / case_data.dx;
  r.time = last.time;
  const double u_scale = U != 0 ? U : 1.0;
  const auto kind = config.particles.kernel == "quintic_spline"
                        ? operators::KernelKind::quintic_spline
                        : operators::KernelKind::wendland_c2;
  const auto kernel =
      operators::Kernel::from_spacing(case_data.dx, kind, config.particles.h_over_dx);
  const auto& bed = case_data.bottom;
  // The centrelines in the physical plane: the lid and bed are ζ = H and ζ = 0 (flat for Ghia).
  const auto u_at = [&](double s) {
    const double x = x0 + 0.5 * L;
    return shepard(last, volume, kernel, x, bed.value(x) + s * H, true) / u_scale;
  };
  const auto v_at = [&](double s) {
    const double x = x0 + s * L;
    return shepard(last, volume, kernel, x, bed.value(x) + 0.5 * H, false) / u_scale;
  };
  for (int k = 0; k <= 100; ++k) {
    const double s = k / 100.0;
    r.u.s.push_back(s);
    r.u.sim.push_back(u_at(s));
    r.v.s.push_back(s);
    r.v.sim.push_back(v_at(s));
  }
  for (const auto& ref : config.references) {
    if (!fs::exists(ref.file)) continue;
    if (ref.quantity == "cavity_u" && !r.u_ref)
      r.u_ref = read_cavity_table(ref.file, "y", "u", r.re);
    if (ref.quantity == "cavity_v" && !r.v_ref)
      r.v_ref = read_cavity_table(ref.file, "x", "v", r.re);
  }
  if (r.u_ref) r.u_rmse = rmse(*r.u_ref, u_at, r.u_points);
  if (r.v_ref) r.v_rmse = rmse(*r.v_ref, v_at, r.v_points);
  if (!energy.empty()) {
    r.kinetic_energy = energy.back();
    // The snapshot nearest a tenth of the run before the last one.
    const double back = times.back() - 0.1 * times.back();
    std::size_t k = 0;
    while (k + 1 < times.size() && times[k + 1] <= back) ++k;
    if (k + 1 < times.size() && energy.back() > 0)
      r.kinetic_energy_change = (energy.back() - energy[k]) / energy.back();
  }
  return r;
}

void write_cavity_energy_csv(const fs::path& file, const std::vector<double>& times,
                             const std::vector<double>& energy) {
  std::ostringstream csv;
  csv << "t_s,kinetic_energy_m4_per_s2\n";
  csv.precision(9);
  for (std::size_t k = 0; k < times.size() && k < energy.size(); ++k)
    csv << times[k] << ',' << energy[k] << '\n';
  write_text_atomically(file, csv.str());
}

void plot_cavity(const fs::path& dir, const CavityResult& r) {
  const std::string name = "cavity_centrelines";
  const auto table = [](const std::vector<double>& a, const std::vector<double>& b,
                        const std::string& header) {
    std::ostringstream out;
    out.precision(7);
    out << "# " << header << "\n";
    for (std::size_t k = 0; k < a.size(); ++k) out << a[k] << ' ' << b[k] << '\n';
    return out.str();
  };
  write_text_atomically(dir / (name + "_u.dat"), table(r.u.s, r.u.sim, "y/L u/U (bfsph)"));
  write_text_atomically(dir / (name + "_v.dat"), table(r.v.s, r.v.sim, "x/L v/U (bfsph)"));
  if (r.u_ref)
    write_text_atomically(dir / (name + "_u_ghia.dat"),
                          table(r.u_ref->s, r.u_ref->value, "y/L u/U (Ghia et al. 1982)"));
  if (r.v_ref)
    write_text_atomically(dir / (name + "_v_ghia.dat"),
                          table(r.v_ref->s, r.v_ref->value, "x/L v/U (Ghia et al. 1982)"));
  std::ostringstream gp;
  gp << script_head(name, "Lid-driven cavity centreline velocities against Ghia et al. 1982", 1400,
                    650)
     << "set multiplot layout 1,2 title \"lid-driven cavity, Re = " << std::lround(r.re)
     << ", L/dx = " << std::lround(r.resolution) << ", t = " << r.time << " s\"\n"
     << "set grid\nset key bottom right\n"
     << "set title \"u on the vertical centreline x = L/2\"\n"
     << "set xlabel \"u/U\"\nset ylabel \"y/L\"\nset yrange [0:1]\n"
     << "plot \"" << name << "_u.dat\" using 2:1 with lines lw 2 lc rgb \"#1f4e9c\" title "
     << "\"bfsph\""
     << (r.u_ref ? ", \\\n     \"" + name +
                       "_u_ghia.dat\" using 2:1 with points "
                       "pt 7 ps 1 lc rgb \"#c0392b\" title \"Ghia et al. 1982\""
                 : std::string())
     << "\nset title \"v on the horizontal centreline y = H/2\"\n"
     << "set xlabel \"x/L\"\nset ylabel \"v/U\"\nset xrange [0:1]\nset yrange [*:*]\n"
     << "set key top right\n"
     << "plot \"" << name << "_v.dat\" using 1:2 with lines lw 2 lc rgb \"#1f4e9c\" title "
     << "\"bfsph\""
     << (r.v_ref ? ", \\\n     \"" + name +
                       "_v_ghia.dat\" using 1:2 with points "
                       "pt 7 ps 1 lc rgb \"#c0392b\" title \"Ghia et al. 1982\""
                 : std::string())
     << "\nunset multiplot\n";
  write_text_atomically(dir / (name + ".gp"), gp.str());
  render(dir, name);
}

}  // namespace bfsph::post
