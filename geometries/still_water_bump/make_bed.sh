#!/usr/bin/env bash
# Writes bed.csv: a Gaussian bump h = A exp(-(x - xc)^2 / (2 s^2)) on a flat bed, sampled every
# 5 mm. A = 0.1 m, xc = 1 m, s = 0.141 m gives max |h'| = A/s e^-1/2 = 0.43.
set -euo pipefail
cd "$(dirname "$0")"
awk 'BEGIN {
  A = 0.1; xc = 1.0; s = 0.141;
  print "# Gaussian bump, written by make_bed.sh: A = 0.1, xc = 1.0, s = 0.141 (metres)";
  print "x,z";
  for (k = 0; k <= 400; ++k) { x = k * 0.005; printf "%.4f,%.12f\n", x, A * exp(-(x - xc)^2 / (2 * s * s)); }
}' > bed.csv
