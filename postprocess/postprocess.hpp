// Stage 3: a run folder's snapshots -> ParaView files, gauge depths, comparison with measurements,
// summary.json and plots (docs/file-formats.md). Works on whatever snapshots exist, so a run
// still being written, or one stopped early, can be looked at.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

namespace bfsph::post {

struct Options {
  std::filesystem::path out;       // the run folder OUT
  std::vector<double> plot_times;  // particle plots at the nearest snapshots; empty: the case's
                                   // [[plot]] times, and without those 4 evenly spaced
  bool plots = true;
};

// Throws InputError naming the file, before anything is written, for a missing OUT or a missing,
// corrupt or foreign OUT/case.h5 or reference file; RunError when an output cannot be written.
// `log` gets the progress and results report, `warnings` what was skipped and why.
void run(const Options& options, std::ostream& log, std::ostream& warnings);

}  // namespace bfsph::post
