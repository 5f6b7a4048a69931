// e_L2 = ‖⟨Dφ⟩ − Dφ‖₂/‖Dφ‖₂ for φ = sin 2πx cos 2πy on the unit square; operator throughput.
// Benchmarks SPH(2) (Fujioka, Tsuji, Mitsume & Asai) against Morris, Fox & Zhu (1997).
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bfsph/atomic_file.hpp"
#include "operators/morris_laplacian.hpp"
#include "operators/sph2_geometry.hpp"

namespace {

using namespace bfsph::operators;

struct Particles {
  double dx = 0.0;
  std::vector<double> xi, zeta, volume;
};

// n_side² particles at cell centres of the unit square, each coordinate jittered by a seeded
// uniform ±jitter·dx.
Particles lattice(std::size_t n_side, double jitter, std::uint64_t seed = 20240601) {
  Particles p;
  p.dx = 1.0 / static_cast<double>(n_side);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter * p.dx, jitter * p.dx);
  const std::size_t n = n_side * n_side;
  p.xi.reserve(n);
  p.zeta.reserve(n);
  for (std::size_t b = 0; b < n_side; ++b)
    for (std::size_t a = 0; a < n_side; ++a) {
      const double jx = jitter > 0.0 ? u(rng) : 0.0, jz = jitter > 0.0 ? u(rng) : 0.0;
      p.xi.push_back((static_cast<double>(a) + 0.5) * p.dx + jx);
      p.zeta.push_back((static_cast<double>(b) + 0.5) * p.dx + jz);
    }
  p.volume.assign(n, p.dx * p.dx);
  return p;
}

bool interior(double x, double y) {
  return x >= 0.25 && x <= 0.75 && y >= 0.25 && y <= 0.75;
}

struct ConvergenceRow {
  std::string scheme;
  double jitter, dx, lap_l2, grad_l2;
  std::optional<double> mixed_l2;
};

// SPH(2) (corrected gradient, SPH(2) Laplacian and mixed derivative) and the Morris baseline
// (standard SPH gradient, Morris Laplacian) on one particle set.
std::pair<ConvergenceRow, ConvergenceRow> convergence(std::size_t n_side, double jitter) {
  const Particles p = lattice(n_side, jitter);
  const double k = 2.0 * std::numbers::pi;
  NeighbourList nl(Kernel::from_spacing(p.dx));
  nl.build(p.xi, p.zeta);
  Sph2Geometry sph2;
  sph2.update(nl, p.volume);
  CorrectedGradient plain_gradient;
  plain_gradient.compute(nl, p.volume, {.correct = false});
  MorrisLaplacian morris;
  morris.compute(nl, p.volume);

  const std::size_t n = p.xi.size();
  std::vector<double> phi(n), gx(n), gz(n), xx(n), zz(n), xz(n), mgx(n), mgz(n), mlap(n);
  for (std::size_t i = 0; i < n; ++i) phi[i] = std::sin(k * p.xi[i]) * std::cos(k * p.zeta[i]);
  sph2.gradient().apply(phi, gx, gz);
  sph2.second_derivatives().apply(phi, xx, zz, xz);
  plain_gradient.apply(phi, mgx, mgz);
  morris.apply(phi, mlap);

  double e_lap = 0, e_grad = 0, e_mixed = 0, m_lap = 0, m_grad = 0;
  double n_lap = 0, n_grad = 0, n_mixed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = p.xi[i], y = p.zeta[i];
    if (!interior(x, y)) continue;
    const double lap = -2.0 * k * k * std::sin(k * x) * std::cos(k * y);
    const double ex = k * std::cos(k * x) * std::cos(k * y);
    const double ey = -k * std::sin(k * x) * std::sin(k * y);
    const double mixed = -k * k * std::cos(k * x) * std::sin(k * y);
    e_lap += std::pow(xx[i] + zz[i] - lap, 2);
    m_lap += std::pow(mlap[i] - lap, 2);
    n_lap += lap * lap;
    e_grad += std::pow(gx[i] - ex, 2) + std::pow(gz[i] - ey, 2);
    m_grad += std::pow(mgx[i] - ex, 2) + std::pow(mgz[i] - ey, 2);
    n_grad += ex * ex + ey * ey;
    e_mixed += std::pow(xz[i] - mixed, 2);
    n_mixed += mixed * mixed;
  }
  return {ConvergenceRow{"sph2", jitter, p.dx, std::sqrt(e_lap / n_lap), std::sqrt(e_grad / n_grad),
                         std::sqrt(e_mixed / n_mixed)},
          ConvergenceRow{"morris", jitter, p.dx, std::sqrt(m_lap / n_lap),
                         std::sqrt(m_grad / n_grad), std::nullopt}};
}

// max of |⟨φ_ab⟩ − φ_ab| / max|φ_ab| for seeded random quadratics, over the interior particles
// (first) and over every particle whose M_i did not fall back (second: boundary particles have
// κ₁(M_i) up to ~10³, which amplifies round-off by as much).
std::pair<double, double> quadratic_exactness(std::size_t n_side, double jitter) {
  const Particles p = lattice(n_side, jitter, 777 + n_side);
  NeighbourList nl(Kernel::from_spacing(p.dx));
  nl.build(p.xi, p.zeta);
  Sph2Geometry sph2;
  sph2.update(nl, p.volume);
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t n = p.xi.size();
  std::vector<double> phi(n), xx(n), zz(n), xz(n);
  double worst = 0.0, worst_all = 0.0;
  for (int trial = 0; trial < 4; ++trial) {
    // Second-order coefficients of magnitude 0.5–1, so the relative error is not measured
    // against an accidentally tiny curvature.
    const auto curvature = [&] {
      const double v = u(rng);
      return std::copysign(0.5 + 0.5 * std::abs(v), v);
    };
    const double a = u(rng), b = u(rng), c = u(rng), d = curvature(), e = curvature(),
                 f = curvature();
    for (std::size_t i = 0; i < n; ++i) {
      const double x = p.xi[i], z = p.zeta[i];
      phi[i] = a + b * x + c * z + d * x * x + e * x * z + f * z * z;
    }
    sph2.second_derivatives().apply(phi, xx, zz, xz);
    const double scale = std::max({std::abs(2 * d), std::abs(2 * f), std::abs(e)});
    for (std::size_t i = 0; i < n; ++i) {
      if (sph2.second_derivatives().fallback()[i]) continue;
      const double err =
          std::max({std::abs(xx[i] - 2 * d), std::abs(zz[i] - 2 * f), std::abs(xz[i] - e)}) / scale;
      worst_all = std::max(worst_all, err);
      if (interior(p.xi[i], p.zeta[i])) worst = std::max(worst, err);
    }
  }
  return {worst, worst_all};
}

struct ThroughputRow {
  std::size_t n;
  std::string stage;
  double particles_per_s;
};

template <class F>
double best_seconds(int repetitions, F&& f) {
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repetitions; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

std::vector<ThroughputRow> throughput(std::size_t n_target) {
  const auto n_side = static_cast<std::size_t>(std::llround(std::sqrt(double(n_target))));
  const Particles p = lattice(n_side, 0.2);
  const std::size_t n = p.xi.size();
  const int reps = n_target <= 10000 ? 20 : (n_target <= 100000 ? 6 : 3);
  NeighbourList nl(Kernel::from_spacing(p.dx));
  CorrectedGradient gradient;
  Sph2SecondDerivatives sph2;
  std::vector<double> phi(n), a(n), b(n), c(n);
  for (std::size_t i = 0; i < n; ++i) phi[i] = std::sin(6.0 * p.xi[i]) * std::cos(5.0 * p.zeta[i]);
  // Warm-up: the first pass allocates; a solver step reuses the buffers, so time the reuse.
  nl.build(p.xi, p.zeta);
  gradient.compute(nl, p.volume);
  sph2.compute(gradient);
  const double t_nl = best_seconds(reps, [&] { nl.build(p.xi, p.zeta); });
  const double t_grad = best_seconds(reps, [&] {
    gradient.compute(nl, p.volume);
    gradient.apply(phi, a, b);
  });
  const double t_sph2 = best_seconds(reps, [&] {
    sph2.compute(gradient);
    sph2.apply(phi, a, b, c);
  });
  const double nd = static_cast<double>(n);
  return {{n, "neighbour_list", nd / t_nl}, {n, "gradient", nd / t_grad}, {n, "sph2", nd / t_sph2}};
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line
                                        : line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}

std::string fmt(double v, const char* f = "%.3e") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// JSON has no NaN or infinity: a non-finite result is null.
nlohmann::ordered_json json_number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Convergence and throughput of the SPH(2) operators (sin 2πx cos 2πy, unit square)"};
  std::string json_path;
  bool quick = false;
  app.add_option("--json", json_path, "also write the results as JSON to this file");
  app.add_flag("--quick", quick, "resolutions up to dx = 1/40 and throughput up to 1e5 particles");
  CLI11_PARSE(app, argc, argv);

  const std::vector<std::size_t> sides =
      quick ? std::vector<std::size_t>{10, 20, 40} : std::vector<std::size_t>{10, 20, 40, 80};
  const std::vector<double> jitters{0.0, 0.2};
  std::vector<ConvergenceRow> rows;
  for (const std::string scheme : {"sph2", "morris"})
    for (double jitter : jitters)
      for (std::size_t side : sides) {
        const auto [s, m] = convergence(side, jitter);
        rows.push_back(scheme == "sph2" ? s : m);
      }

  double exact = 0.0, exact_all = 0.0;
  for (std::size_t side : sides)
    for (double jitter : {0.2, 0.25}) {
      const auto [interior_max, all_max] = quadratic_exactness(side, jitter);
      exact = std::max(exact, interior_max);
      exact_all = std::max(exact_all, all_max);
    }

  const std::vector<std::size_t> sizes = quick ? std::vector<std::size_t>{10000, 100000}
                                               : std::vector<std::size_t>{10000, 100000, 1000000};
  std::vector<ThroughputRow> tp;
  for (std::size_t n : sizes)
    for (const auto& row : throughput(n)) tp.push_back(row);

  const int threads = omp_get_max_threads();
  std::ostringstream out;
  out << "Relative L2 errors over interior particles (0.25 <= x, y <= 0.75), Wendland C2, h = 1.5 "
         "dx; "
         "order = log2(e(2dx)/e(dx)).\n\n";
  out << "| scheme | jitter | dx | Laplacian L2 | order | gradient L2 | order | mixed L2 | order "
         "|\n";
  out << "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& row = rows[r];
    const bool has_prev =
        r > 0 && rows[r - 1].scheme == row.scheme && rows[r - 1].jitter == row.jitter;
    const auto order = [&](double now, double before) {
      return has_prev ? fmt(std::log2(before / now), "%.2f") : std::string("");
    };
    out << "| " << (row.scheme == "sph2" ? "SPH(2)" : "Morris") << " | "
        << (row.jitter == 0.0 ? "0" : "±" + fmt(100 * row.jitter, "%.0f") + " %") << " | 1/"
        << std::llround(1.0 / row.dx) << " | " << fmt(row.lap_l2) << " | "
        << order(row.lap_l2, has_prev ? rows[r - 1].lap_l2 : 0) << " | " << fmt(row.grad_l2)
        << " | " << order(row.grad_l2, has_prev ? rows[r - 1].grad_l2 : 0) << " | "
        << (row.mixed_l2 ? fmt(*row.mixed_l2) : "-") << " | "
        << (row.mixed_l2 && has_prev ? order(*row.mixed_l2, *rows[r - 1].mixed_l2) : "") << " |\n";
  }
  // Verdicts, so the table says in words what the columns show.
  out << "\n";
  for (const std::string scheme : {"sph2", "morris"})
    for (double jitter : jitters) {
      std::vector<double> e;
      for (const auto& row : rows)
        if (row.scheme == scheme && row.jitter == jitter) e.push_back(row.lap_l2);
      const double last_order = std::log2(e[e.size() - 2] / e.back());
      const bool converges = std::is_sorted(e.rbegin(), e.rend()) && last_order > 0.5;
      out << "- " << (scheme == "sph2" ? "SPH(2)" : "Morris") << " Laplacian, jitter "
          << (jitter == 0.0 ? "0" : "±" + fmt(100 * jitter, "%.0f") + " %") << ": "
          << (converges ? "converges" : "DOES NOT CONVERGE") << " (error " << fmt(e.front(), "%.2e")
          << " -> " << fmt(e.back(), "%.2e") << ", last observed order " << fmt(last_order, "%.2f")
          << ")\n";
    }
  out << "\nQuadratic exactness (SPH(2) φ_ξξ, φ_ζζ, φ_ξζ of random quadratics, ±20 % and ±25 % "
         "jitter, every dx): max relative error "
      << fmt(exact, "%.1e") << " over interior particles, " << fmt(exact_all, "%.1e")
      << " over all particles incl. free edges and corners\n\n";
  out << "Throughput (best of several repetitions, ±20 % lattice, " << threads
      << " OpenMP threads; "
      << "gradient = L_i + weights + apply, sph2 = M_i + weights + apply):\n\n";
  out << "| particles | stage | particles/s | ns/particle |\n|---|---|---|---|\n";
  for (const auto& row : tp)
    out << "| " << row.n << " | " << row.stage << " | " << fmt(row.particles_per_s) << " | "
        << fmt(1e9 / row.particles_per_s, "%.0f") << " |\n";
  if (tp.size() >= 6) {
    out << "\nPer-particle cost change from " << tp.front().n << " to " << tp[tp.size() - 3].n
        << " particles:";
    for (std::size_t s = 0; s < 3; ++s)
      out << " " << tp[s].stage << " "
          << fmt(100.0 * (tp[s].particles_per_s / tp[tp.size() - 3 + s].particles_per_s - 1.0),
                 "%+.0f")
          << " %" << (s < 2 ? "," : "\n");
  }
  std::cout << out.str();

  if (!json_path.empty()) {
    // Keys in the order they are set, so the file diffs cleanly against an earlier run's.
    using Json = nlohmann::ordered_json;
    Json convergence = Json::array();
    for (const auto& row : rows)
      convergence.push_back({{"scheme", row.scheme},
                             {"jitter", json_number(row.jitter)},
                             {"dx", json_number(row.dx)},
                             {"lap_l2", json_number(row.lap_l2)},
                             {"grad_l2", json_number(row.grad_l2)},
                             {"mixed_l2", row.mixed_l2 ? json_number(*row.mixed_l2) : Json()}});
    Json throughput_rows = Json::array();
    for (const auto& row : tp)
      throughput_rows.push_back({{"n", row.n},
                                 {"stage", row.stage},
                                 {"particles_per_s", json_number(row.particles_per_s)}});
    Json js;
    js["convergence"] = std::move(convergence);
    js["quadratic_exactness_max_rel"] = json_number(exact);
    js["throughput"] = std::move(throughput_rows);
    js["threads"] = threads;
    js["machine"] = {{"cpu", cpu_model()},
                     {"hardware_threads", std::thread::hardware_concurrency()},
                     {"compiler", std::string("g++ ") + __VERSION__},
                     {"quick", quick}};
    // Whole or not at all (a temporary renamed into place), like every other output.
    try {
      bfsph::write_text_atomically(json_path,
                                   js.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";  // names the file
      return 1;
    }
  }
  return 0;
}
