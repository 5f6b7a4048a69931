#include <gmsh.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "bed_profile.hpp"
#include "bfsph/error.hpp"

namespace bfsph {

namespace {

struct Polyline {
  int tag;
  std::vector<double> x, y;
  double z_min = std::numeric_limits<double>::infinity();   // of the samples: a bed drawn in
  double z_max = -std::numeric_limits<double>::infinity();  // the x-z plane is told by these
};

// gmsh keeps global state: initialized once per import, finalized on every exit path.
struct GmshScope {
  GmshScope() {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
  }
  ~GmshScope() { gmsh::finalize(); }
};

std::string last_gmsh_error() {
  std::string error;
  try {
    gmsh::logger::getLastError(error);
  } catch (...) {
  }
  return error;
}

// A CAD curve sampled along its parametrisation, densely enough for `spacing`.
// The most samples of a model's curves together: a 1 km reach sampled every 0.25 mm. Each curve
// was clamped to 2e6 samples, silently coarser than asked, and six of them took a minute.
constexpr double max_model_samples = 4e6;

struct SampleBudget {
  double left = max_model_samples;
  const std::string& file;
  double spacing;
  void take(double n, double length) {
    left -= n;
    if (left < 0) {
      std::ostringstream os;
      os << file << ": the model's curves need more than " << max_model_samples
         << " samples at geometry.cad_sample_spacing = " << spacing << " m (one curve alone is "
         << length << " m long); raise cad_sample_spacing, or check the model's units";
      throw InputError(os.str());
    }
  }
};

Polyline sample_parametric(int tag, SampleBudget& budget) {
  const double spacing = budget.spacing;
  std::vector<double> lo, hi;
  gmsh::model::getParametrizationBounds(1, tag, lo, hi);
  auto evaluate = [&](std::size_t n) {
    std::vector<double> t(n + 1), xyz;
    for (std::size_t k = 0; k <= n; ++k)
      t[k] = lo[0] + (hi[0] - lo[0]) * static_cast<double>(k) / static_cast<double>(n);
    gmsh::model::getValue(1, tag, t, xyz);
    Polyline p{tag, {}, {}};
    for (std::size_t k = 0; k + 2 < xyz.size(); k += 3) {
      p.x.push_back(xyz[k]);
      p.y.push_back(xyz[k + 1]);
      p.z_min = std::min(p.z_min, xyz[k + 2]);
      p.z_max = std::max(p.z_max, xyz[k + 2]);
    }
    return p;
  };
  Polyline coarse = evaluate(64);
  double length = 0;
  for (std::size_t k = 1; k < coarse.x.size(); ++k)
    length += std::hypot(coarse.x[k] - coarse.x[k - 1], coarse.y[k] - coarse.y[k - 1]);
  std::string type;
  gmsh::model::getType(1, tag, type);
  // A straight line is exact with its two end points; more samples would only add noise.
  if (type == "Line") return evaluate(1);
  const double n = std::max(1.0, std::ceil(length / spacing));
  budget.take(n, length);  // before anything is allocated for them
  return evaluate(static_cast<std::size_t>(n));
}

// A discrete (meshed) curve: chain its line elements into one ordered polyline.
Polyline sample_discrete(int tag) {
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> elements, nodes;
  gmsh::model::mesh::getElements(types, elements, nodes, 1, tag);
  std::map<std::size_t, std::size_t> next, prev;
  for (std::size_t t = 0; t < types.size(); ++t) {
    if (types[t] != 1) continue;  // 2-node lines only
    for (std::size_t k = 0; k + 1 < nodes[t].size(); k += 2) {
      next[nodes[t][k]] = nodes[t][k + 1];
      prev[nodes[t][k + 1]] = nodes[t][k];
    }
  }
  Polyline p{tag, {}, {}};
  if (next.empty()) return p;
  std::size_t start = next.begin()->first;
  while (prev.count(start) && prev[start] != next.begin()->first) start = prev[start];
  std::size_t node = start;
  for (std::size_t guard = 0; guard <= next.size() + 1; ++guard) {
    std::vector<double> xyz, param;
    gmsh::model::mesh::getNode(node, xyz, param);
    p.x.push_back(xyz[0]);
    p.y.push_back(xyz[1]);
    p.z_min = std::min(p.z_min, xyz[2]);
    p.z_max = std::max(p.z_max, xyz[2]);
    if (!next.count(node) || next[node] == start) break;
    node = next[node];
  }
  return p;
}

Polyline sample_curve(int tag, SampleBudget& budget) {
  std::string type;
  gmsh::model::getType(1, tag, type);
  if (type == "Discrete curve" || type == "Discrete") return sample_discrete(tag);
  return sample_parametric(tag, budget);
}

// Orders curves left to right and joins them; each curve is oriented with x increasing.
BedProfile chain(std::vector<Polyline> curves, const std::string& file) {
  for (auto& c : curves)
    if (c.x.size() >= 2 && c.x.front() > c.x.back()) {
      std::reverse(c.x.begin(), c.x.end());
      std::reverse(c.y.begin(), c.y.end());
    }
  std::sort(curves.begin(), curves.end(),
            [](const Polyline& a, const Polyline& b) { return a.x.front() < b.x.front(); });
  // Curves that do not meet were joined by a straight line, silently: a gap is an error in the
  // model (tolerance: 1e-6 of the bed's length, for CAD round-off).
  double x_lo = curves.front().x.front(), x_hi = x_lo;
  for (const auto& c : curves) {
    x_lo = std::min(x_lo, c.x.front());
    x_hi = std::max(x_hi, c.x.back());
  }
  const double tolerance = 1e-6 * std::max(x_hi - x_lo, 1e-300);
  for (std::size_t k = 1; k < curves.size(); ++k) {
    const auto& a = curves[k - 1];
    const auto& b = curves[k];
    if (std::hypot(b.x.front() - a.x.back(), b.y.front() - a.y.back()) > tolerance) {
      std::ostringstream os;
      os << file << ": curve " << a.tag << " ends at (" << a.x.back() << ", " << a.y.back()
         << ") but the next one, curve " << b.tag << ", begins at (" << b.x.front() << ", "
         << b.y.front() << "): the bed has a gap there; join the curves in the model";
      throw InputError(os.str());
    }
  }
  BedProfile out;
  for (const auto& c : curves) {
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      if (!out.x.empty() && std::abs(c.x[k] - out.x.back()) < 1e-12 &&
          std::abs(c.y[k] - out.z.back()) < 1e-12)
        continue;  // shared end point of consecutive curves
      out.x.push_back(c.x[k]);
      out.z.push_back(c.y[k]);
      out.origin.push_back(file + ": curve " + std::to_string(c.tag));
    }
  }
  return out;
}

// For a model without a `bottom` group: the lowest curve point above each x. A sweep over x with
// the segments that span it: testing every segment at every x took hours for a model of a few
// curves sampled finely (6 curves of 2e6 samples: ~1e13 tests).
BedProfile lower_envelope(const std::vector<Polyline>& curves, const std::string& file) {
  constexpr double eps = 1e-12;
  struct Segment {
    double lo, hi, xa, ya, xb, yb;
  };
  std::vector<Segment> segments;
  std::vector<double> xs;
  for (const auto& c : curves) {
    xs.insert(xs.end(), c.x.begin(), c.x.end());
    for (std::size_t k = 0; k + 1 < c.x.size(); ++k)
      segments.push_back({std::min(c.x[k], c.x[k + 1]), std::max(c.x[k], c.x[k + 1]), c.x[k],
                          c.y[k], c.x[k + 1], c.y[k + 1]});
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(
      std::unique(xs.begin(), xs.end(), [](double a, double b) { return std::abs(a - b) < eps; }),
      xs.end());
  std::sort(segments.begin(), segments.end(),
            [](const Segment& a, const Segment& b) { return a.lo < b.lo; });
  BedProfile out;
  std::vector<Segment> active;
  std::size_t next = 0;
  for (double x : xs) {
    while (next < segments.size() && segments[next].lo - eps <= x)
      active.push_back(segments[next++]);
    std::erase_if(active, [x](const Segment& g) { return g.hi + eps < x; });
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& g : active) {
      if (std::abs(g.xb - g.xa) < eps)
        lowest = std::min({lowest, g.ya, g.yb});
      else
        lowest = std::min(lowest, g.ya + (g.yb - g.ya) * (x - g.xa) / (g.xb - g.xa));
    }
    if (std::isfinite(lowest)) {
      out.x.push_back(x);
      out.z.push_back(lowest);
      out.origin.push_back(file + ": lower envelope");
    }
  }
  return out;
}

}  // namespace

BedProfile read_cad_bed(const std::filesystem::path& file, const std::string& group,
                        double sample_spacing) {
  const std::string name = file.string();
  if (!(sample_spacing > 0)) throw InputError(name + ": CAD sample spacing must be positive");
  auto ext = file.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".geo") check_geo_script(file);
  GmshScope gmsh_scope;
  // gmsh reports errors by throwing values that are not always std::exception.
  try {
    gmsh::open(name);
  } catch (...) {
    auto detail = last_gmsh_error();
    throw InputError(name + ": gmsh cannot read the model" + (detail.empty() ? "" : ": " + detail));
  }
  std::vector<Polyline> curves;
  bool grouped = false;
  std::vector<std::string> other_groups;
  SampleBudget budget{max_model_samples, name, sample_spacing};
  try {
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, 1);
    for (const auto& [dim, tag] : groups) {
      std::string physical;
      gmsh::model::getPhysicalName(dim, tag, physical);
      if (physical != group) {
        other_groups.push_back(physical);
        continue;
      }
      std::vector<int> tags;
      gmsh::model::getEntitiesForPhysicalGroup(dim, tag, tags);
      for (int t : tags) curves.push_back(sample_curve(t, budget));
      grouped = true;
    }
    if (!grouped && other_groups.empty()) {
      gmsh::vectorpair entities;
      gmsh::model::getEntities(entities, 1);
      for (const auto& [dim, tag] : entities) curves.push_back(sample_curve(tag, budget));
    }
  } catch (const InputError&) {
    throw;
  } catch (...) {
    throw InputError(name + ": cannot sample the model's curves: " + last_gmsh_error());
  }
  // The lower envelope of every curve stands in for a model without physical curves; one whose
  // curves are grouped under other names was misread that way without a word.
  if (!grouped && !other_groups.empty()) {
    std::string names;
    for (const auto& n : other_groups) names += (names.empty() ? "\"" : ", \"") + n + "\"";
    throw InputError(name + ": the model's physical curves are " + names + ", none is \"" + group +
                     "\" (geometry.bottom_group); name the bed's curves \"" + group +
                     "\" or set geometry.bottom_group");
  }
  curves.erase(std::remove_if(curves.begin(), curves.end(),
                              [](const Polyline& c) { return c.x.size() < 2; }),
               curves.end());
  if (curves.empty())
    throw InputError(name + ": the model has no curves" +
                     (grouped ? " in the physical group \"" + group + "\"" : std::string()));
  // bfsph reads the bed as y over x. A model drawn in the x-z plane (z up, y = 0) read as a flat
  // bed, silently.
  double y_min = curves.front().y.front(), y_max = y_min, x_min = curves.front().x.front(),
         x_max = x_min, z_min = curves.front().z_min, z_max = curves.front().z_max;
  for (const auto& c : curves) {
    const auto [ylo, yhi] = std::minmax_element(c.y.begin(), c.y.end());
    const auto [xlo, xhi] = std::minmax_element(c.x.begin(), c.x.end());
    y_min = std::min(y_min, *ylo);
    y_max = std::max(y_max, *yhi);
    x_min = std::min(x_min, *xlo);
    x_max = std::max(x_max, *xhi);
    z_min = std::min(z_min, c.z_min);
    z_max = std::max(z_max, c.z_max);
  }
  const double span = std::max(x_max - x_min, 1e-300);
  if (y_max - y_min <= 1e-12 * span && z_max - z_min > 1e-9 * span) {
    std::ostringstream os;
    os << name << ": the model lies in the x-z plane (y = " << y_min << " everywhere, z from "
       << z_min << " to " << z_max << " m); bfsph reads the bed as y over x, so draw it with y up";
    throw InputError(os.str());
  }
  BedProfile profile = grouped ? chain(std::move(curves), name) : lower_envelope(curves, name);
  if (profile.x.size() < 2)
    throw InputError(name + ": the bed from the model has fewer than two points");
  return profile;
}

}  // namespace bfsph
