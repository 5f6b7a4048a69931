// The case: everything a `case.toml` can say, parsed once into a const struct before any solver
// object exists. Physics code sees these structs, never TOML.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "bfsph/parameters.hpp"

namespace bfsph {

struct CaseInfo {
  std::string name;
  std::string description;
};

struct GeometryConfig {
  std::filesystem::path bottom;   // CSV profile or gmsh-readable CAD model / mesh
  std::string bottom_group;       // physical group of a CAD model holding the bed curves
  double x_min = 0, x_max = 0;    // side walls
  double height = 0;              // domain height above the bed (ζ of the top); 0 = automatic
  double smoothing_length = 0;    // support radius of the bed smoothing kernel; 0 = interpolate
  double max_slope = 1;           // refuse beds steeper than this |h'|
  double cad_sample_spacing = 0;  // CAD curve sampling; 0 = dx/8
  bool lid = false;               // wall + dummy layers above ζ = height: a closed domain
};

struct ParticlesConfig {
  double dx = 0;
  double h_over_dx = 1.5;
  std::string kernel;
  int wall_layers = 0;  // 0 = enough layers to fill the kernel support
  bool fit_surface = true;
  int reorder_interval = 0;  // steps between reorderings of the fluid in memory; 0 = never
  int max_count = 50000000;  // the preprocessor refuses a case estimated to need more particles
};

struct PhysicsConfig {
  double rho = 1000, nu = 1e-6, g = 9.81;
  std::string wall;      // free_slip | no_slip
  std::string friction;  // none | manning | nikuradse
  double manning_n = 0, roughness_ks = 0;
  double lid_velocity = 0;  // tangential velocity of the lid walls (+x)
};

struct TimeConfig {
  double end = 1, output_interval = 0.1;
  double cfl = 0.2, viscous_number = 0.1, acceleration_number = 0.25;
  double dt_max = 1e-2, dt_min = 1e-7, dt_initial = 1e-4;
  double checkpoint_interval = 60;  // wall-clock seconds between checkpoints
};

struct PpeConfig {
  double alpha = 0.01;
  std::string solver;
  std::string laplacian;  // sph2 | morris
  double tolerance = 1e-8;
  int max_iterations = 1000;
  std::string relaxation;  // compression | interior | both
  std::string divergence;  // corrected | adjoint
  bool clip_negative_pressure = true;
  bool limit_extrema = true;
  double ilut_drop_tolerance = 1e-4;
  int ilut_fill_factor = 8;
  int amg_reuse_steps = 4;
};

struct FreeSurfaceConfig {
  std::string detection;  // divergence | number_density | none
  double threshold = 1.75;
  double certain_threshold = 1.45;
  double gradient_threshold = 0.3;
  double open_sector = 90;  // degrees
  std::string pressure;     // hydrostatic | momentum
  std::string level;        // predicted | current
};

struct ShiftingConfig {
  bool enabled = true;
  double coefficient = 2.0;
  double max_fraction = 0.1;  // cap on one step's shift, as a fraction of dx
  bool velocity_correction = true;
};

// Inelastic collision of fluid pairs that come closer than a fraction of dx (MPS's model).
struct CollisionConfig {
  double distance = 0.5;     // fraction of dx; 0 = off
  double restitution = 0.2;  // share of the approach speed kept, reversed
};

// Conservation limits a run is held to (issue #7): beyond them it stops with the cause named,
// instead of going on to produce a flow the scheme has invented.
struct GuardConfig {
  double energy_gain = 0.2;       // stop: (E - E0)/E0 above this
  double energy_warning = 0.01;   // note once: (E - E0)/E0 above this
  double density_drift = 0.1;     // stop: |mean interior C/C0 - 1| above this
  double density_warning = 0.01;  // note once
  double speed_factor = 10;       // stop: a fluid speed above this times sqrt(2 g dy)
};

// One initial water region: a polygon, or a still-water level over an x-interval.
struct FluidRegionConfig {
  std::string type;  // level | polygon
  std::optional<double> level, x0, x1;
  std::vector<Point2> points;
  std::string where;  // "case.toml:[[fluid]] #k" for messages
};

struct GaugeConfig {
  std::string name;
  double x = 0;
};

// A point of the flow where the postprocessor reads velocity and pressure (SPH interpolation of
// the fluid particles), in the physical plane.
struct ProbeConfig {
  std::string name;
  double x = 0, y = 0;
};

// A particle picture the postprocessor draws (both planes, coloured by pressure).
struct PlotConfig {
  double time = 0;
};

struct ReferenceConfig {
  std::string quantity;  // gauge_depth | front_position | cavity_u | cavity_v
  std::string gauge;     // for gauge_depth
  std::filesystem::path file;
  std::string label;
};

struct CaseConfig {
  std::filesystem::path source;  // the case.toml read
  CaseInfo info;
  GeometryConfig geometry;
  ParticlesConfig particles;
  PhysicsConfig physics;
  TimeConfig time;
  PpeConfig ppe;
  FreeSurfaceConfig free_surface;
  ShiftingConfig shifting;
  CollisionConfig collision;
  GuardConfig guard;
  std::vector<FluidRegionConfig> fluid;
  std::vector<GaugeConfig> gauges;
  std::vector<ProbeConfig> probes;
  std::vector<ReferenceConfig> references;
  std::vector<PlotConfig> plots;

  double support_radius() const;  // of the kernel, in metres
};

// Reads and validates a case file. Throws InputError naming file:line and key. Each override is
// "section.key=value" (TOML value syntax), applied before validation, e.g. "particles.dx=0.01".
CaseConfig read_case(const std::filesystem::path& file,
                     const std::vector<std::string>& overrides = {});
// Parses case text (e.g. the resolved case stored in case.h5), checking paths if asked.
CaseConfig parse_case_text(const std::string& text, const std::string& name,
                           const std::filesystem::path& base_dir, bool check_paths,
                           const std::vector<std::string>& overrides = {});
// The case with every default filled in, as TOML that read_case accepts.
std::string resolved_toml(const CaseConfig& config);
// Every declared key with type, default, range and doc.
void describe_parameters(std::ostream& os);

}  // namespace bfsph
