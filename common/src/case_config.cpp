#include "bfsph/case_config.hpp"

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

namespace bfsph {

std::string format_real(double value) {
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string out(buffer, end);
  if (out.find_first_of(".einn") == std::string::npos) out += ".0";
  return out;
}

std::string quote_toml(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      // Every other control character as \uXXXX: raw, it is not valid TOML in a basic string.
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04X", u);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string where(const ReadContext& ctx, const toml::value& value) {
  auto loc = value.location();
  if (loc.file_name().rfind("--set", 0) == 0) return loc.file_name() + ": ";
  if (loc.line() > 0 && loc.file_name() != "unknown file")
    return ctx.file + ":" + std::to_string(loc.line()) + ": ";
  return ctx.file + ": ";
}

namespace {

const ParameterTable<CaseInfo>& case_table() {
  static const auto t =
      ParameterTable<CaseInfo>("case", "what the case is")
          .text("name", &CaseInfo::name, "unnamed", "short name of the case")
          .text("description", &CaseInfo::description, "", "one line saying what the case tests");
  return t;
}

const ParameterTable<GeometryConfig>& geometry_table() {
  static const auto t =
      ParameterTable<GeometryConfig>("geometry", "bottom geometry and domain")
          .path("bottom", &GeometryConfig::bottom, true,
                "bed: CSV/whitespace profile (.csv .txt .dat .xy) of x, z in metres, or a gmsh "
                "model (.geo .step .stp .brep .iges .igs .msh)")
          .text("bottom_group", &GeometryConfig::bottom_group, "bottom",
                "physical group of a CAD model holding the bed curves (absent: lower envelope)")
          .real("x_min", &GeometryConfig::x_min, std::nullopt, -1e6, 1e6,
                "left side wall position [m]")
          .real("x_max", &GeometryConfig::x_max, std::nullopt, -1e6, 1e6,
                "right side wall position [m]")
          .real("height", &GeometryConfig::height, 0.0, 0.0, 1e4,
                "domain height above the bed, zeta of the top [m]; 0 = twice the deepest water")
          .real("smoothing_length", &GeometryConfig::smoothing_length, 0.0, 0.0, 1e4,
                "support radius of the kernel that smooths kinks in the bed [m]; 0 = none")
          .real("max_slope", &GeometryConfig::max_slope, 1.0, 0.0, 10.0,
                "largest |dh/dx| accepted after smoothing")
          .real("cad_sample_spacing", &GeometryConfig::cad_sample_spacing, 0.0, 0.0, 1e3,
                "spacing of samples along CAD curves [m]; 0 = dx/8")
          .boolean("lid", &GeometryConfig::lid, false,
                   "close the domain with wall + dummy layers above zeta = height (a lid that "
                   "follows the bed); needs height > 0 and free_surface.detection = \"none\"");
  return t;
}

const ParameterTable<ParticlesConfig>& particles_table() {
  static const auto t =
      ParameterTable<ParticlesConfig>("particles", "particle lattice and kernel")
          .real("dx", &ParticlesConfig::dx, std::nullopt, 1e-6, 100.0,
                "lattice spacing in the computational plane [m]; must divide x_max - x_min")
          .real("h_over_dx", &ParticlesConfig::h_over_dx, 1.5, 1.0, 3.0,
                "smoothing length over dx (support 2h for Wendland C2, 3h for the quintic)")
          .choice("kernel", &ParticlesConfig::kernel, "wendland_c2",
                  {"wendland_c2", "quintic_spline"}, "SPH kernel")
          .integer("wall_layers", &ParticlesConfig::wall_layers, 0, 0, 20,
                   "wall + dummy layers below the bed and beyond side walls; 0 = fill the support")
          .boolean("fit_surface", &ParticlesConfig::fit_surface, true,
                   "space each column's water evenly so its top cell ends on the surface (volumes "
                   "dx * L/round(L/dx)); false: the plain lattice, V = dx^2, surface staircased")
          .integer("reorder_interval", &ParticlesConfig::reorder_interval, 0, 0, 1000000,
                   "steps between reorderings of the fluid particles in memory by cell, so that "
                   "neighbours stay close in memory as the flow mixes them; 0 = never")
          .integer("max_count", &ParticlesConfig::max_count, 50000000, 1, 2000000000,
                   "the preprocessor refuses a case whose estimated particle count (water area "
                   "/ dx^2 plus the bed's wall layers) exceeds this, before seeding");
  return t;
}

const ParameterTable<PhysicsConfig>& physics_table() {
  static const auto t =
      ParameterTable<PhysicsConfig>("physics", "fluid properties and wall conditions")
          .real("rho", &PhysicsConfig::rho, 1000.0, 1.0, 1e5, "density [kg/m^3]")
          .real("nu", &PhysicsConfig::nu, 1e-6, 0.0, 10.0, "kinematic viscosity [m^2/s]")
          .real("g", &PhysicsConfig::g, 9.81, 0.0, 100.0, "gravity, pointing to -y [m/s^2]")
          .choice("wall", &PhysicsConfig::wall, "free_slip", {"free_slip", "no_slip"},
                  "velocity condition on bed and side walls")
          .choice("friction", &PhysicsConfig::friction, "none", {"none", "manning", "nikuradse"},
                  "bed shear stress model (rough-wall log law)")
          .real("manning_n", &PhysicsConfig::manning_n, 0.0, 0.0, 0.2,
                "Manning's n [s m^-1/3], with friction = \"manning\"")
          .real("roughness_ks", &PhysicsConfig::roughness_ks, 0.0, 0.0, 1.0,
                "Nikuradse roughness k_s [m], with friction = \"nikuradse\"")
          .real("lid_velocity", &PhysicsConfig::lid_velocity, 0.0, -1e3, 1e3,
                "tangential (+x) velocity of the lid walls [m/s], with geometry.lid = true");
  return t;
}

const ParameterTable<TimeConfig>& time_table() {
  static const auto t =
      ParameterTable<TimeConfig>("time", "time integration and output")
          .real("end", &TimeConfig::end, 1.0, 0.0, 1e6, "end time [s]")
          .real("output_interval", &TimeConfig::output_interval, 0.1, 1e-6, 1e6,
                "simulated time between snapshots [s]")
          .real("cfl", &TimeConfig::cfl, 0.2, 1e-3, 1.0,
                "Courant number on the computational-plane velocity")
          .real("viscous_number", &TimeConfig::viscous_number, 0.1, 1e-3, 1.0,
                "viscous limit: dt <= viscous_number dx^2 / nu")
          .real("acceleration_number", &TimeConfig::acceleration_number, 0.25, 1e-3, 1.0,
                "acceleration limit: dt <= acceleration_number sqrt(dx / |a|)")
          .real("dt_max", &TimeConfig::dt_max, 1e-2, 1e-9, 10.0, "largest time step [s]")
          .real("dt_min", &TimeConfig::dt_min, 1e-7, 1e-12, 1.0,
                "time step floor; a run needing less stops with an error [s]")
          .real("dt_initial", &TimeConfig::dt_initial, 1e-4, 1e-12, 10.0, "first time step [s]")
          .real("checkpoint_interval", &TimeConfig::checkpoint_interval, 60.0, 0.0, 1e6,
                "wall-clock seconds between checkpoints");
  return t;
}

const ParameterTable<PpeConfig>& ppe_table() {
  static const auto t =
      ParameterTable<PpeConfig>("ppe", "pressure Poisson equation")
          .real("alpha", &PpeConfig::alpha, 0.01, 0.0, 1.0,
                "density-relaxation coefficient of the stabilized source term")
          .choice(
              "solver", &PpeConfig::solver, "bicgstab_amg",
              {"bicgstab_ilu0", "bicgstab_amg", "bicgstab_ilut", "bicgstab_diagonal", "umfpack"},
              "sparse linear solver: BiCGSTAB preconditioned by ILU(0), a BoomerAMG V-cycle "
              "(hypre), ILUT or the diagonal; or UMFPACK's direct LU")
          .choice("laplacian", &PpeConfig::laplacian, "sph2", {"sph2", "morris"},
                  "PPE Laplacian: transformed SPH(2), or the Morris baseline "
                  "(no h'' terms; inconsistent on disordered particles)")
          .real("tolerance", &PpeConfig::tolerance, 1e-8, 1e-14, 1e-2,
                "relative residual tolerance of iterative solvers")
          .integer("max_iterations", &PpeConfig::max_iterations, 1000, 1, 100000,
                   "iteration limit; not converging stops the run")
          .choice("relaxation", &PpeConfig::relaxation, "compression",
                  {"compression", "interior", "both"},
                  "where alpha acts: on compression only; also on expansion away from the free "
                  "surface (no surface particle in the support); or on both everywhere")
          .choice("divergence", &PpeConfig::divergence, "corrected", {"corrected", "adjoint"},
                  "divergence of u* in the PPE source: the corrected one, or the negative "
                  "adjoint of the corrector's gradient (the projection can then only remove "
                  "kinetic energy, but it also brakes uniform motion where the support is cut: "
                  "an experiment, see docs/decisions.md)")
          .boolean("clip_negative_pressure", &PpeConfig::clip_negative_pressure, true,
                   "set fluid p < 0 to 0 after each solve (MPS practice, Koshizuka & Oka 1996): "
                   "no tension pulls splashes apart; ignored in a closed domain")
          .boolean("limit_extrema", &PpeConfig::limit_extrema, true,
                   "corrector: a particle whose q exceeds (or undercuts) all its fluid "
                   "neighbours' takes its pressure gradient about the nearest of their bounds, so "
                   "its own pressure spike cannot push it into them")
          .real("ilut_drop_tolerance", &PpeConfig::ilut_drop_tolerance, 1e-4, 0.0, 1.0,
                "bicgstab_ilut: entries below this times the row norm are "
                "dropped from the incomplete factors")
          .integer("ilut_fill_factor", &PpeConfig::ilut_fill_factor, 8, 1, 100,
                   "bicgstab_ilut: factor rows keep at most this many times "
                   "the matrix row's entries")
          .integer("amg_reuse_steps", &PpeConfig::amg_reuse_steps, 4, 1, 100,
                   "bicgstab_amg: steps one multigrid hierarchy preconditions before it is "
                   "rebuilt (sooner when a solve needs twice the iterations of the first one "
                   "with it); checkpoints hold the state before the last build, so a restart "
                   "redoes up to this many steps minus one");
  return t;
}

const ParameterTable<FreeSurfaceConfig>& free_surface_table() {
  static const auto t =
      ParameterTable<FreeSurfaceConfig>("free_surface", "free-surface detection")
          .choice("detection", &FreeSurfaceConfig::detection, "divergence",
                  {"divergence", "number_density", "none"},
                  "criterion: position divergence or number density; none = no free surface "
                  "(a closed domain, geometry.lid = true: pressure fixed up to a constant)")
          .real("threshold", &FreeSurfaceConfig::threshold, 1.75, 0.0, 2.0,
                "candidates: divergence of position below this (2 inside), or for number_density "
                "C/C0 below half of it; confirmed by an empty scan region along the normal "
                "(Marrone et al. 2010)")
          .real("certain_threshold", &FreeSurfaceConfig::certain_threshold, 1.45, 0.0, 2.0,
                "below this divergence of position a particle is on the surface unconfirmed")
          // ∇·r counts neighbours, so a layer crushed onto the bed (12 particles in a row, walls
          // below, nothing above: ∇·r = 2.1) looked interior and got a non-elliptic SPH(2) row
          // (CADAM bore, dx = 0.04, q = -7.7e7 Pa). One-sidedness does not depend on crowding.
          .real("gradient_threshold", &FreeSurfaceConfig::gradient_threshold, 0.3, 0.0, 10.0,
                "candidates also: |grad C| h above this (0.63 at a flat surface, 0.12 one row "
                "below it, 0 inside), confirmed by the scan region; 0 switches it off")
          .real("open_sector", &FreeSurfaceConfig::open_sector, 90.0, 0.0, 360.0,
                "degrees: a candidate whose support has an empty sector this wide is on the "
                "surface even if the scan region along its normal is occupied (45 on a lattice "
                "inside, 180 at a flat surface); 0 switches it off")
          .choice("pressure", &FreeSurfaceConfig::pressure, "hydrostatic",
                  {"hydrostatic", "momentum"},
                  "Dirichlet pressure at a surface particle, half its cell (d) below the "
                  "surface: hydrostatic rho g d (less as the surface tilts), or momentum: rho d "
                  "(g n_y + a.n), the normal pressure gradient of the particle's momentum "
                  "balance with its last step's acceleration a (zero in free fall)")
          .choice("level", &FreeSurfaceConfig::level, "predicted", {"predicted", "current"},
                  "where the surface is when the Dirichlet value is taken: at the height the "
                  "particle reaches by the end of the step (y + dt v*, the pressure is of "
                  "step n+1), or at its height at the start (a lag that lets grid-scale surface "
                  "waves grow)");
  return t;
}

const ParameterTable<ShiftingConfig>& shifting_table() {
  static const auto t =
      ParameterTable<ShiftingConfig>("shifting", "particle shifting (Lind et al. 2012)")
          .boolean("enabled", &ShiftingConfig::enabled, true, "shift particles each step")
          // 0.2 was too weak to undo the strain of a collapsing column: the lattice stretched into
          // vertical columns with gaps (dam break, L/dx = 40, t = 0.15 s). Lind et al. use 1–6.
          .real("coefficient", &ShiftingConfig::coefficient, 2.0, 0.0, 10.0,
                "shifting coefficient A in dr = -A h U dt grad C (U the largest speed)")
          .real("max_fraction", &ShiftingConfig::max_fraction, 0.1, 0.0, 1.0,
                "cap on one step's shift, as a fraction of dx")
          // The Taylor update carries the velocity field to the shifted position; it is not
          // energy-conserving (the CADAM budget puts most of the scheme's energy gain there), so
          // it can be switched off to measure what it does.
          .boolean("velocity_correction", &ShiftingConfig::velocity_correction, true,
                   "correct the velocity to the shifted position, u += dr . grad u");
  return t;
}

const ParameterTable<CollisionConfig>& collision_table() {
  static const auto t =
      ParameterTable<CollisionConfig>("collision",
                                      "inelastic collision of close fluid pairs (Koshizuka et al. "
                                      "1998)")
          // Koshizuka et al.'s 0.5 and 0.2. On: the CADAM bore at dx = 0.04 and the seed case
          // at dx = 0.01 and 0.005 run their full time, where without it each stopped on a pair
          // kick; the dam break fronts and still water are unchanged (case READMEs).
          .real("distance", &CollisionConfig::distance, 0.5, 0.0, 1.0,
                "fluid pairs closer than this fraction of dx that approach each other collide; "
                "0 = off")
          .real("restitution", &CollisionConfig::restitution, 0.2, 0.0, 1.0,
                "share of a colliding pair's approach speed it keeps, reversed (0 = inelastic)");
  return t;
}

const ParameterTable<GuardConfig>& guard_table() {
  // E = Σ ρV(|u|²/2 + g(y − y_bed,min)) of the fluid. With no inflow and a fixed bed it can only
  // fall; a rise is the scheme's error (measured: +3 % to +10 % in a dam break at L/dx = 60 to
  // 20, then stable), so the default stop leaves coarse validation runs alone and ends runaways.
  static const auto t =
      ParameterTable<GuardConfig>("guard", "conservation limits: beyond them the run stops")
          .real("energy_gain", &GuardConfig::energy_gain, 0.2, 0.0, 1e6,
                "stop when kinetic + potential energy exceeds its initial value by this "
                "fraction (not checked with a moving lid or zero initial energy)")
          .real("energy_warning", &GuardConfig::energy_warning, 0.01, 0.0, 1e6,
                "note in solve.log and on stderr, once, an energy rise above this fraction")
          .real("density_drift", &GuardConfig::density_drift, 0.1, 0.0, 1e6,
                "stop when the mean C/C0 - 1 of interior fluid particles (no surface particle "
                "in the support) departs from 0 by more than this")
          .real("density_warning", &GuardConfig::density_warning, 0.01, 0.0, 1e6,
                "note, once, a mean interior density drift above this")
          .real("speed_factor", &GuardConfig::speed_factor, 10.0, 0.0, 1e6,
                "stop when a fluid particle moves faster than this times the free-fall speed "
                "sqrt(2 g dy), dy from the lowest bed point to the highest initial water (wall "
                "jets reach 2-3 times it; 0 = off; not checked with g = 0 or a moving lid)");
  return t;
}

const ParameterTable<FluidRegionConfig>& fluid_table() {
  static const auto t =
      ParameterTable<FluidRegionConfig>("fluid", "an initial water region (repeatable)")
          .choice("type", &FluidRegionConfig::type, "level", {"level", "polygon"},
                  "still-water level over [x0, x1], or a polygon")
          .optional_real("level", &FluidRegionConfig::level, -1e6, 1e6,
                         "type = level: still-water elevation y [m]")
          .optional_real("x0", &FluidRegionConfig::x0, -1e6, 1e6, "type = level: left end [m]")
          .optional_real("x1", &FluidRegionConfig::x1, -1e6, 1e6, "type = level: right end [m]")
          .points("points", &FluidRegionConfig::points,
                  "type = polygon: vertices [x, y] in metres (clipped by the bed)");
  return t;
}

const ParameterTable<GaugeConfig>& gauge_table() {
  static const auto t =
      ParameterTable<GaugeConfig>("gauge", "a water-depth gauge (repeatable)")
          .name_text("name", &GaugeConfig::name,
                     "gauge name, used in column and file names ([A-Za-z0-9_.-]+)")
          .real("x", &GaugeConfig::x, std::nullopt, -1e6, 1e6, "gauge position [m]");
  return t;
}

const ParameterTable<ProbeConfig>& probe_table() {
  static const auto t =
      ParameterTable<ProbeConfig>(
          "probe", "a point probe: velocity and pressure of the water there (repeatable)")
          .name_text("name", &ProbeConfig::name,
                     "probe name, used in column names of probes.csv ([A-Za-z0-9_.-]+)")
          .real("x", &ProbeConfig::x, std::nullopt, -1e6, 1e6, "probe position x [m]")
          .real("y", &ProbeConfig::y, std::nullopt, -1e6, 1e6,
                "probe position y [m] (physical plane; NaN in probes.csv while it is dry)");
  return t;
}

const ParameterTable<PlotConfig>& plot_table() {
  static const auto t =
      ParameterTable<PlotConfig>("plot", "a particle plot of bfsph-postprocess (repeatable)")
          .real("time", &PlotConfig::time, std::nullopt, 0.0, 1e9,
                "simulated time [s]: the particles of the snapshot nearest it, in the physical and "
                "the computational plane; without any [[plot]], 4 evenly spaced snapshots");
  return t;
}

const ParameterTable<ReferenceConfig>& reference_table() {
  static const auto t =
      ParameterTable<ReferenceConfig>("reference", "measured data to compare with (repeatable)")
          .choice("quantity", &ReferenceConfig::quantity, "gauge_depth",
                  {"gauge_depth", "front_position", "cavity_u", "cavity_v"},
                  "gauge_depth: columns t_s, depth_m; front_position: columns T, Z; cavity_u: "
                  "y, u_Re<Re> (u/U on x = mid); cavity_v: x, v_Re<Re> (v/U on y = mid)")
          .text("gauge", &ReferenceConfig::gauge, "", "gauge name, for gauge_depth")
          .path("file", &ReferenceConfig::file, true, "CSV file with a header line")
          .text("label", &ReferenceConfig::label, "measured", "legend label");
  return t;
}

template <class S>
void read_section(const toml::value& root, const ParameterTable<S>& table, S& out,
                  ReadContext ctx) {
  ctx.key_prefix = table.name() + ".";
  const toml::value* v = nullptr;
  if (root.as_table().count(table.name())) v = &root.as_table().at(table.name());
  table.read(v, out, ctx);
}

template <class S>
std::vector<S> read_array(const toml::value& root, const ParameterTable<S>& table,
                          const ReadContext& ctx) {
  std::vector<S> out;
  if (!root.as_table().count(table.name())) return out;
  const auto& v = root.as_table().at(table.name());
  if (!v.is_array())
    throw InputError(where(ctx, v) + table.name() + " must be an array of tables: [[" +
                     table.name() + "]]");
  int k = 0;
  for (const auto& item : v.as_array()) {
    ReadContext c = ctx;
    c.key_prefix = table.name() + "[" + std::to_string(k++) + "].";
    S s{};
    table.read(&item, s, c);
    out.push_back(std::move(s));
  }
  return out;
}

// The most snapshots a run may write; each is a file, and every output time caps the step.
constexpr int max_snapshots = 20000;

void validate(CaseConfig& c, const std::string& file) {
  auto fail = [&](const std::string& msg) { throw InputError(file + ": " + msg); };
  const auto& g = c.geometry;
  if (!(g.x_max > g.x_min))
    fail("geometry.x_max (" + format_real(g.x_max) + ") must exceed geometry.x_min (" +
         format_real(g.x_min) + ")");
  const double dx = c.particles.dx;
  const double cells = (g.x_max - g.x_min) / dx;
  if (cells < 1)
    fail("particles.dx = " + format_real(dx) + " leaves no particle between the walls");
  if (std::abs(cells - std::round(cells)) > 1e-6 * std::max(1.0, cells)) {
    double n = std::max(1.0, std::round(cells));
    fail("particles.dx = " + format_real(dx) +
         " does not divide x_max - x_min = " + format_real(g.x_max - g.x_min) +
         "; nearest spacing that does: " + format_real((g.x_max - g.x_min) / n));
  }
  if (c.time.dt_min > c.time.dt_max) fail("time.dt_min must not exceed time.dt_max");
  if (!(c.time.dt_min <= c.time.dt_initial && c.time.dt_initial <= c.time.dt_max))
    fail("time.dt_initial = " + format_real(c.time.dt_initial) + " must lie in [time.dt_min, " +
         "time.dt_max] = [" + format_real(c.time.dt_min) + ", " + format_real(c.time.dt_max) + "]");
  // 1e-6 s over 0.05 s was 50 000 snapshots (1.2 GB) and a time step capped at 1e-6 s.
  const double snapshots = c.time.end / c.time.output_interval;
  if (snapshots > max_snapshots)
    fail("time.end / time.output_interval = " + std::to_string(std::llround(snapshots)) +
         " snapshots, more than " + std::to_string(max_snapshots) + "; raise time.output_interval");
  if (c.physics.friction == "manning" && !(c.physics.manning_n > 0))
    fail("physics.friction = \"manning\" needs physics.manning_n > 0");
  if (c.physics.friction == "nikuradse" && !(c.physics.roughness_ks > 0))
    fail("physics.friction = \"nikuradse\" needs physics.roughness_ks > 0");
  // A closed box has no free surface, and a free surface needs an open top: the combinations that
  // mean something are lid + "none" and no lid + a detection criterion.
  const bool no_surface = c.free_surface.detection == "none";
  if (g.lid && !no_surface)
    fail("geometry.lid = true closes the domain: set free_surface.detection = \"none\"");
  if (!g.lid && no_surface)
    fail("free_surface.detection = \"none\" needs a closed domain (geometry.lid = true)");
  if (g.lid && !(g.height > 0))
    fail("geometry.lid = true needs geometry.height > 0 (the lid's zeta)");
  if (!g.lid && c.physics.lid_velocity != 0) fail("physics.lid_velocity needs geometry.lid = true");
  if (c.fluid.empty()) fail("no [[fluid]] region: the case has no water");
  for (std::size_t k = 0; k < c.fluid.size(); ++k) {
    auto& f = c.fluid[k];
    const std::string key = "fluid[" + std::to_string(k) + "]";
    f.where = file + ": " + key;
    if (f.type == "level") {
      if (!f.level || !f.x0 || !f.x1) fail(key + " of type \"level\" needs level, x0 and x1");
      if (!f.points.empty()) fail(key + ".points is only for type = \"polygon\"");
      if (!(*f.x1 > *f.x0)) fail(key + ".x1 must exceed " + key + ".x0");
    } else {
      if (f.level || f.x0 || f.x1) fail(key + " of type \"polygon\" takes points only");
      if (f.points.size() < 3) fail(key + ".points needs at least 3 vertices");
    }
  }
  std::set<std::string> names;
  for (std::size_t k = 0; k < c.gauges.size(); ++k) {
    const auto& gauge = c.gauges[k];
    const std::string key = "gauge[" + std::to_string(k) + "]";
    if (gauge.name.empty()) fail(key + ".name is empty");
    if (!names.insert(gauge.name).second) fail(key + ".name \"" + gauge.name + "\" is repeated");
    if (gauge.x < g.x_min || gauge.x > g.x_max)
      fail(key + ".x = " + format_real(gauge.x) + " lies outside [x_min, x_max]");
  }
  std::set<std::string> probe_names;
  for (std::size_t k = 0; k < c.probes.size(); ++k) {
    const auto& probe = c.probes[k];
    const std::string key = "probe[" + std::to_string(k) + "]";
    if (probe.name.empty()) fail(key + ".name is empty");
    if (!probe_names.insert(probe.name).second)
      fail(key + ".name \"" + probe.name + "\" is repeated");
    if (probe.x < g.x_min || probe.x > g.x_max)
      fail(key + ".x = " + format_real(probe.x) + " lies outside [x_min, x_max]");
  }
  for (std::size_t k = 0; k < c.references.size(); ++k) {
    const auto& r = c.references[k];
    if (r.quantity == "gauge_depth" && !names.count(r.gauge))
      fail("reference[" + std::to_string(k) + "].gauge = \"" + r.gauge +
           "\" names no declared [[gauge]]");
  }
}

CaseConfig parse_root(const toml::value& root, const std::string& name,
                      const std::filesystem::path& base_dir, bool check_paths) {
  ReadContext ctx{name, base_dir, "", check_paths};
  static const std::set<std::string> sections = {
      "case",  "geometry",     "particles", "physics",   "time",
      "ppe",   "free_surface", "shifting",  "collision", "guard",
      "fluid", "gauge",        "probe",     "reference", "plot"};
  for (const auto& [key, value] : root.as_table()) {
    if (!sections.count(key)) {
      std::string list;
      for (const auto& s : sections) list += (list.empty() ? "" : ", ") + s;
      throw InputError(where(ctx, value) + "unknown section or key \"" + key +
                       "\" (known: " + list + ")");
    }
  }
  CaseConfig c;
  read_section(root, case_table(), c.info, ctx);
  read_section(root, geometry_table(), c.geometry, ctx);
  read_section(root, particles_table(), c.particles, ctx);
  read_section(root, physics_table(), c.physics, ctx);
  read_section(root, time_table(), c.time, ctx);
  read_section(root, ppe_table(), c.ppe, ctx);
  read_section(root, free_surface_table(), c.free_surface, ctx);
  read_section(root, shifting_table(), c.shifting, ctx);
  read_section(root, collision_table(), c.collision, ctx);
  read_section(root, guard_table(), c.guard, ctx);
  c.fluid = read_array(root, fluid_table(), ctx);
  c.gauges = read_array(root, gauge_table(), ctx);
  c.probes = read_array(root, probe_table(), ctx);
  c.references = read_array(root, reference_table(), ctx);
  c.plots = read_array(root, plot_table(), ctx);
  validate(c, name);
  return c;
}

}  // namespace

double CaseConfig::support_radius() const {
  const double factor = particles.kernel == "quintic_spline" ? 3.0 : 2.0;
  return factor * particles.h_over_dx * particles.dx;
}

namespace {

// toml11 parses nested arrays and inline tables recursively: 10^4 levels overflowed the stack
// (SIGSEGV). A case needs a few (a polygon's points are two deep), so deeper text is refused
// before it is parsed. Brackets inside strings and comments, and table headers, do not count.
constexpr int max_toml_nesting = 64;

// `document`: a whole file, whose lines may begin with a [table] header; else one value.
void require_shallow_toml(const std::string& text, const std::string& name, bool document) {
  int depth = 0, line = 1;
  bool line_start = document;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (c == '\n') {
      ++line;
      line_start = document;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    const bool at_line_start = line_start;
    line_start = false;
    if (c == '#') {
      while (k + 1 < text.size() && text[k + 1] != '\n') ++k;
    } else if (c == '"' || c == '\'') {
      const bool multi = text.compare(k, 3, std::string(3, c)) == 0;
      const std::string close = multi ? std::string(3, c) : std::string(1, c);
      for (k += close.size(); k < text.size(); ++k) {
        if (text[k] == '\n') ++line;
        if (c == '"' && text[k] == '\\') {
          if (k + 1 < text.size() && text[k + 1] == '\n') ++line;
          ++k;  // an escaped character
        } else if (text.compare(k, close.size(), close) == 0) {
          k += close.size() - 1;
          break;
        } else if (!multi && text[k] == '\n') {
          break;  // unterminated: the parser names it
        }
      }
    } else if (c == '[' && depth == 0 && at_line_start) {
      while (k + 1 < text.size() && text[k + 1] != '\n' && text[k + 1] != '#') ++k;  // [header]
    } else if (c == '[' || c == '{') {
      if (++depth > max_toml_nesting)
        throw InputError(name + ":" + std::to_string(line) + ": arrays or inline tables nested " +
                         "deeper than " + std::to_string(max_toml_nesting) + " levels");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

// "section.key=value" (value in TOML syntax) replaces or adds that key before validation.
void apply_override(toml::value& root, const std::string& assignment) {
  const std::string source = "--set " + assignment;
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw InputError(source + ": expected section.key=value");
  // Blanks around the key were taken as part of it ("unknown key particles.dx "), and a value
  // of several lines kept its first and dropped the rest without a word.
  const auto trim = [](std::string t) {
    const auto first = t.find_first_not_of(" \t");
    const auto last = t.find_last_not_of(" \t");
    return first == std::string::npos ? std::string() : t.substr(first, last - first + 1);
  };
  if (assignment.find_first_of("\r\n") != std::string::npos)
    throw InputError(source.substr(0, source.find_first_of("\r\n")) +
                     "...: the value spans several lines; give one key per --set");
  const std::string section = trim(assignment.substr(0, dot));
  const std::string key = trim(assignment.substr(dot + 1, eq - dot - 1));
  require_shallow_toml(assignment.substr(eq + 1), "--set " + assignment.substr(0, eq), false);
  std::istringstream in("value = " + assignment.substr(eq + 1));
  toml::value parsed;
  try {
    parsed = toml::parse(in, source);
  } catch (const toml::exception& e) {
    // A bare word is the usual slip: the shell took the quotes of ppe.solver="umfpack".
    const std::string value = trim(assignment.substr(eq + 1));
    const bool word = !value.empty() && value.find_first_of("\"'[]{}=, ") == std::string::npos;
    throw InputError(source + ": the value is not valid TOML" +
                     (word ? "; a string needs quotes that the shell keeps: --set '" + section +
                                 "." + key + "=\"" + value + "\"'"
                           : std::string()));
  }
  auto& table = root.as_table();
  if (!table.count(section)) table[section] = toml::table{};
  if (!table[section].is_table())
    throw InputError(source + ": [" + section + "] is not a single table");
  table[section].as_table()[key] = parsed.as_table().at("value");
}

}  // namespace

CaseConfig parse_case_text(const std::string& text, const std::string& name,
                           const std::filesystem::path& base_dir, bool check_paths,
                           const std::vector<std::string>& overrides) {
  require_shallow_toml(text, name, true);
  std::istringstream in(text);
  toml::value root;
  try {
    root = toml::parse(in, name);
  } catch (const toml::exception& e) {
    // toml11's message spans several lines (a source excerpt with a caret): one line here, the
    // file and line first, as every other message.
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    if (what.rfind("[error] ", 0) == 0) what.erase(0, 8);
    const auto line = e.location().line();
    throw InputError(name + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                     ": TOML syntax error: " + what);
  }
  for (const auto& o : overrides) apply_override(root, o);
  return parse_root(root, name, base_dir, check_paths);
}

CaseConfig read_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  // Checked before opening: a FIFO without a writer blocked the open for ever.
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw InputError(file.string() + ": no such case file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(file.string() + ": is not a regular file (a folder, FIFO or device)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read the case file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  auto dir = std::filesystem::absolute(file).parent_path();
  CaseConfig c = parse_case_text(buffer.str(), file.string(), dir, true, overrides);
  c.source = std::filesystem::absolute(file);
  return c;
}

std::string resolved_toml(const CaseConfig& c) {
  std::ostringstream os;
  os << "# Resolved case: every key with its value in force (defaults filled in).\n";
  os << "# Source: " << c.source.string() << "\n";
  auto section = [&](const auto& table, const auto& value) {
    os << "\n[" << table.name() << "]\n";
    table.write(value, os);
  };
  auto array = [&](const auto& table, const auto& values) {
    for (const auto& v : values) {
      os << "\n[[" << table.name() << "]]\n";
      table.write(v, os);
    }
  };
  section(case_table(), c.info);
  section(geometry_table(), c.geometry);
  section(particles_table(), c.particles);
  section(physics_table(), c.physics);
  section(time_table(), c.time);
  section(ppe_table(), c.ppe);
  section(free_surface_table(), c.free_surface);
  section(shifting_table(), c.shifting);
  section(collision_table(), c.collision);
  section(guard_table(), c.guard);
  array(fluid_table(), c.fluid);
  array(gauge_table(), c.gauges);
  array(probe_table(), c.probes);
  array(reference_table(), c.references);
  array(plot_table(), c.plots);
  return os.str();
}

void describe_parameters(std::ostream& os) {
  case_table().describe(os, "[case]");
  geometry_table().describe(os, "[geometry]");
  particles_table().describe(os, "[particles]");
  physics_table().describe(os, "[physics]");
  time_table().describe(os, "[time]");
  ppe_table().describe(os, "[ppe]");
  free_surface_table().describe(os, "[free_surface]");
  shifting_table().describe(os, "[shifting]");
  collision_table().describe(os, "[collision]");
  guard_table().describe(os, "[guard]");
  fluid_table().describe(os, "[[fluid]]");
  gauge_table().describe(os, "[[gauge]]");
  probe_table().describe(os, "[[probe]]");
  reference_table().describe(os, "[[reference]]");
  plot_table().describe(os, "[[plot]]");
}

}  // namespace bfsph
