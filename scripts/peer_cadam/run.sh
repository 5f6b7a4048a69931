#!/usr/bin/env bash
# The peer code (PySPH EDAC, frictionless, inviscid) on the CADAM sill case, and its gauges scored
# with the same definitions and measured points as a bfsph run (gauges.py).
#   scripts/peer_cadam/run.sh OUT [DX] [TEND] [BED] [THREADS]
# BED is `staircase` (lattice points below the profile, as PySPH's own examples build walls) or
# `smooth` (solid layers that follow the profile, as bfsph's bed does). Writes OUT/gauges.csv and
# prints the scores. Opt-in: installs nothing, and exits 0 with a message without python3-pysph.
set -euo pipefail
out=${1:?usage: run.sh OUT [DX] [TEND] [BED] [THREADS]}
dx=${2:-0.04}
tend=${3:-12}
bed=${4:-smooth}
threads=${5:-$(nproc)}
here=$(cd "$(dirname "$0")" && pwd)
if ! /usr/bin/python3 -c 'import pysph' 2>/dev/null; then
  echo "peer_cadam: python3-pysph is not installed (apt-get install python3-pysph); nothing run"
  exit 0
fi
case $bed in staircase|smooth) ;; *) echo "peer_cadam: BED must be staircase or smooth, not '$bed'" >&2; exit 2 ;; esac
if [ -e "$out" ] && [ -n "$(ls -A "$out")" ]; then
  echo "peer_cadam: $out exists and is not empty; give a new folder" >&2
  exit 2
fi
mkdir -p "$out"
OMP_NUM_THREADS=$threads /usr/bin/python3 "$here/cadam_bump.py" --scheme edac --dx "$dx" \
  --edac-dt-fac 0.25 --tf "$tend" --bed "$bed" --openmp -d "$out" > "$out/peer.log" 2>&1
grep -h "Run took" "$out/peer.log" || true
/usr/bin/python3 "$here/gauges.py" pysph "$out" "$dx" --out "$out/gauges.csv"
