// bfsph-postprocess OUT [--plot-times t1,t2,...] [--no-plots]
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <iostream>

#include "bfsph/error.hpp"
#include "bfsph/version.hpp"
#include "postprocess.hpp"

int main(int argc, char** argv) {
  CLI::App app{"bfsph-postprocess: a run's snapshots -> ParaView files, gauges, summary, plots"};
  std::string out_dir;
  bfsph::post::Options options;
  bool no_plots = false;
  app.add_option("out", out_dir, "run folder (holds case.h5, run.h5, snapshots/)")->required();
  app.add_option("--plot-times", options.plot_times,
                 "times of the particle plots, comma-separated (nearest snapshots; default: the "
                 "case's [[plot]] times, else 4 evenly spaced)")
      ->delimiter(',')
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            // "nan" was accepted (and made plots); a time is finite and not negative.
            double t = 0;
            const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), t);
            if (err == std::errc() && end == text.data() + text.size() &&
                !(std::isfinite(t) && t >= 0))
              return "not a time (finite, at least 0): " + text;
            return {};
          },
          "TIME >= 0"));
  app.add_flag("--no-plots", no_plots, "skip the gnuplot plots");
  // One line, like every other error of the command (CLI11's default adds a second).
  app.set_version_flag("--version", bfsph::version_line("bfsph-postprocess"));
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "error: " + std::string(e.what()) + " (see --help)\n";
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and exits 0. Every command-line error exits 2, whatever its kind (CLI11's
    // own codes were 104 to 106 by kind): 1 is bad input, 2 a usage error, 3 a failed run.
    return app.exit(e) == 0 ? 0 : 2;
  }
  options.out = out_dir;
  options.plots = !no_plots;
  try {
    bfsph::post::run(options, std::cout, std::cerr);
    return 0;
  } catch (const bfsph::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
