// ParaView files of a run, all in physical space: one .vtu per snapshot under OUT/vtk/, the
// collection OUT/particles.pvd that lists them with their times, and the bed OUT/vtk/bottom.vtp.
// Every file is written under a temporary name and renamed.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bfsph/run_folder.hpp"

namespace bfsph::post {

// OUT/vtk/particles_NNNNNN.vtu for OUT/snapshots/snap_NNNNNN.h5.
std::filesystem::path vtu_path_for(const std::filesystem::path& out_dir,
                                   const std::filesystem::path& snapshot);

// True when `target` exists and is not older than `source` (make's rule: nothing to redo).
bool is_up_to_date(const std::filesystem::path& target, const std::filesystem::path& source);

// Point arrays velocity, pressure, kind (0: all fluid), free_surface, xi, zeta, id and, when
// `volume` is not empty (indexed like the snapshot), volume.
void write_snapshot_vtu(const std::filesystem::path& vtu, const Snapshot& snapshot,
                        std::span<const double> volume);

// The bed y = h(x) as a polyline through the dense samples of case.h5 /bottom.
void write_bottom_vtp(const std::filesystem::path& vtp, std::span<const double> x,
                      std::span<const double> h);

struct PvdEntry {
  double time;
  std::string file;  // relative to the .pvd
};
// The particles at each time as part 0 and `bed` (relative to the .pvd; empty: none) as part 1 at
// every time, so that ParaView opens the flow and the bed together.
void write_pvd(const std::filesystem::path& pvd, const std::vector<PvdEntry>& entries,
               const std::string& bed = "");

}  // namespace bfsph::post
