#include "water_regions.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "bfsph/error.hpp"

namespace bfsph {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

// The part of the domain above the bed: bed samples left to right, then the top corners (CCW).
Polygon above_bed(const CubicSpline& bed, double x_min, double x_max, double y_top, double ds) {
  Polygon poly;
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil((x_max - x_min) / ds)));
  for (std::size_t k = 0; k <= n; ++k) {
    const double x = x_min + (x_max - x_min) * static_cast<double>(k) / static_cast<double>(n);
    poly.push_back(Point(x, bed.value(x)));
  }
  poly.push_back(Point(x_max, y_top));
  poly.push_back(Point(x_min, y_top));
  return poly;
}

Polygon region_polygon(const FluidRegionConfig& f, double y_floor) {
  Polygon poly;
  if (f.type == "level") {
    poly.push_back(Point(*f.x0, y_floor));
    poly.push_back(Point(*f.x1, y_floor));
    poly.push_back(Point(*f.x1, *f.level));
    poly.push_back(Point(*f.x0, *f.level));
    return poly;
  }
  for (const auto& p : f.points) poly.push_back(Point(p[0], p[1]));
  if (!poly.is_simple())
    throw InputError(f.where + ".points: the polygon intersects itself or repeats a vertex");
  if (poly.orientation() == CGAL::CLOCKWISE) poly.reverse_orientation();
  return poly;
}

// The shoelace sum in doubles over the vertices' approximations. Polygon_2::area() would sum in
// Epeck's lazy-exact numbers instead: a DAG as deep as the polygon has vertices, whose destructor
// recurses to that depth and overflows the stack for a polygon of a few 10^5 vertices (a long
// reach or a small smoothing length samples the bed that finely). The loop needs constant stack
// at any size, and the area is only reported and compared with 0, so doubles suffice.
double ring_area(const Polygon& poly) {
  if (poly.size() < 3) return 0;
  double twice = 0;
  double ax = CGAL::to_double(poly.vertices_begin()->x());
  double ay = CGAL::to_double(poly.vertices_begin()->y());
  const double x0 = ax, y0 = ay;
  for (auto v = std::next(poly.vertices_begin()); v != poly.vertices_end(); ++v) {
    const double bx = CGAL::to_double(v->x()), by = CGAL::to_double(v->y());
    twice += ax * by - bx * ay;
    ax = bx;
    ay = by;
  }
  twice += ax * y0 - x0 * ay;
  return 0.5 * twice;
}

double area_of(const PolygonSet& set) {
  std::vector<PolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  double area = 0;
  for (const auto& part : parts) {
    area += std::abs(ring_area(part.outer_boundary()));
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) area -= std::abs(ring_area(*h));
  }
  return area;
}

std::vector<Point2> to_ring(const Polygon& poly) {
  std::vector<Point2> ring;
  for (auto v = poly.vertices_begin(); v != poly.vertices_end(); ++v)
    ring.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
  return ring;
}

}  // namespace

WaterRegions build_water_regions(const CaseConfig& config, const CubicSpline& bed,
                                 double bed_sample_spacing) {
  const auto& g = config.geometry;
  double bed_low = bed.value(g.x_min), bed_high = bed_low;
  for (double x = g.x_min; x <= g.x_max; x += bed_sample_spacing) {
    bed_low = std::min(bed_low, bed.value(x));
    bed_high = std::max(bed_high, bed.value(x));
  }
  double y_top = bed_high;
  for (const auto& f : config.fluid) {
    if (f.level) y_top = std::max(y_top, *f.level);
    for (const auto& p : f.points) y_top = std::max(y_top, p[1]);
  }
  y_top += 1.0;
  const double y_floor = bed_low - 1.0;
  const Polygon domain = above_bed(bed, g.x_min, g.x_max, y_top, bed_sample_spacing);

  WaterRegions out;
  PolygonSet joined;
  for (const auto& f : config.fluid) {
    PolygonSet clipped(region_polygon(f, y_floor));
    clipped.intersection(domain);
    const double area = area_of(clipped);
    if (!(area > 0))
      throw InputError(f.where +
                       ": the water region is empty after clipping (it lies below the "
                       "bed, outside [x_min, x_max], or under its own level)");
    out.region_area.push_back(area);
    joined.join(clipped);
  }
  out.area = area_of(joined);
  std::vector<PolygonWithHoles> parts;
  joined.polygons_with_holes(std::back_inserter(parts));
  for (const auto& part : parts) {
    out.rings.push_back(to_ring(part.outer_boundary()));
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) out.rings.push_back(to_ring(*h));
  }
  out.top = bed_low;
  for (const auto& ring : out.rings)
    for (const auto& p : ring) out.top = std::max(out.top, p[1]);
  return out;
}

std::vector<std::vector<double>> column_crossings(const WaterRegions& water,
                                                  const std::vector<double>& columns) {
  std::vector<std::vector<double>> crossings(columns.size());
  for (const auto& ring : water.rings) {
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const auto& a = ring[k];
      const auto& b = ring[(k + 1) % ring.size()];
      const double lo = std::min(a[0], b[0]), hi = std::max(a[0], b[0]);
      if (hi == lo) continue;  // vertical edges never cross a vertical line transversally
      // Half-open rule [lo, hi) so a vertex shared by two edges is counted once.
      auto first = std::lower_bound(columns.begin(), columns.end(), lo);
      auto last = std::lower_bound(columns.begin(), columns.end(), hi);
      for (auto it = first; it != last; ++it) {
        const double t = (*it - a[0]) / (b[0] - a[0]);
        crossings[static_cast<std::size_t>(it - columns.begin())].push_back(a[1] +
                                                                            t * (b[1] - a[1]));
      }
    }
  }
  for (auto& c : crossings) std::sort(c.begin(), c.end());
  return crossings;
}

}  // namespace bfsph
