#include "vtk_output.hpp"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyLine.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <sstream>

#include "bfsph/atomic_file.hpp"
#include "bfsph/vtk_particles.hpp"
#include "bfsph/vtk_xml.hpp"

namespace bfsph::post {

namespace fs = std::filesystem;

fs::path vtu_path_for(const fs::path& out_dir, const fs::path& snapshot) {
  // snap_000012.h5 -> particles_000012.vtu: the number names the output, not the list position.
  const auto stem = snapshot.stem().string();
  const auto number = stem.substr(stem.find('_') + 1);
  return out_dir / "vtk" / ("particles_" + number + ".vtu");
}

bool is_up_to_date(const fs::path& target, const fs::path& source) {
  std::error_code ec;
  const auto t = fs::last_write_time(target, ec);
  if (ec) return false;
  const auto s = fs::last_write_time(source, ec);
  return !ec && t >= s;
}

void write_snapshot_vtu(const fs::path& vtu, const Snapshot& s, std::span<const double> volume) {
  const std::vector<std::int32_t> kind(s.size(), 0);
  VtkParticleFields fields{s.x, s.y, s.xi, s.zeta, s.u, s.v, s.p, kind, s.free_surface, s.id};
  fields.volume = volume;
  write_atomically(vtu, [&](const fs::path& tmp) { write_particles_vtu(tmp, fields); });
}

void write_bottom_vtp(const fs::path& vtp, std::span<const double> x, std::span<const double> h) {
  const auto n = static_cast<vtkIdType>(x.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkPolyLine> line;
  line->GetPointIds()->SetNumberOfIds(n);
  for (vtkIdType i = 0; i < n; ++i) {
    points->SetPoint(i, x[static_cast<std::size_t>(i)], h[static_cast<std::size_t>(i)], 0.0);
    line->GetPointIds()->SetId(i, i);
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(line);
  vtkNew<vtkPolyData> bed;
  bed->SetPoints(points);
  bed->SetLines(lines);
  write_atomically(
      vtp, [&](const fs::path& tmp) { write_vtk_xml<vtkXMLPolyDataWriter>(tmp, bed, "the bed"); });
}

void write_pvd(const fs::path& pvd, const std::vector<PvdEntry>& entries, const std::string& bed) {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
  for (const auto& e : entries) {
    char time[32];
    std::snprintf(time, sizeof time, "%.9g", e.time);
    xml << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\"" << e.file
        << "\"/>\n";
    if (!bed.empty())
      xml << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"1\" file=\"" << bed
          << "\"/>\n";
  }
  xml << "  </Collection>\n</VTKFile>\n";
  write_text_atomically(pvd, xml.str());
}

}  // namespace bfsph::post
