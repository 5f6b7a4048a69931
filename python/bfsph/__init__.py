"""Read a bfsph run folder into NumPy arrays (h5py and NumPy only).

    import bfsph
    run = bfsph.Run("runs/dam_break_flat-0.0073")
    run.case["particles"]["dx"]            # the resolved case, as a dict (tomllib)
    bed_x, bed_h = run.bed.x, run.bed.h     # the smoothed bed y = h(x)
    s = run.snapshot(-1)                    # the last snapshot: s.time, s.x, s.y, s.u, s.v, s.p, ...
    run.log.time, run.log.dt                # every step of the run (run.h5 /log)
    run.monitors                            # run.h5 /monitors: {group: {series: array}}
    run.gauges["G1_depth_m"]                # OUT/gauges.csv of bfsph-postprocess, by column
    run.surface["level_m"]                  # OUT/surface.csv: the surface along x at every time

File layouts: docs/file-formats.md. Every attribute is returned decoded (str, int, float).
"""
import glob
import os
import tomllib
from types import SimpleNamespace

import h5py
import numpy as np

__all__ = ["Run", "Snapshot", "snapshot_files"]


def _decoded(value):
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.generic):
        return value.item()
    return value


def _attributes(obj):
    return {k: _decoded(v) for k, v in obj.attrs.items()}


def _group(group):
    """An HDF5 group as a namespace of its datasets (NumPy arrays) and subgroups."""
    fields = {}
    for name, obj in group.items():
        if isinstance(obj, h5py.Group):
            fields[name] = _group(obj)
        elif obj.dtype.kind == "S":
            fields[name] = _decoded(obj[()])
        else:
            fields[name] = obj[()]
    return SimpleNamespace(**fields)


def snapshot_files(out, every=1):
    """OUT/snapshots/snap_*.h5 in time order, every `every`-th one and always the last; [] when
    there are none (each caller says what that means for it)."""
    files = sorted(glob.glob(os.path.join(out, "snapshots", "snap_*.h5")))
    picked = files[::every]
    if files and (len(files) - 1) % every:
        picked.append(files[-1])
    return picked


class Snapshot(SimpleNamespace):
    """The fluid particles at one output time: time, step, index, and the arrays id, x, y, xi,
    zeta, u, v, p, free_surface (float32 as written, ids int64)."""

    @classmethod
    def read(cls, path):
        with h5py.File(path, "r") as f:
            attrs = _attributes(f)
            if attrs.get("format") != "bfsph-snapshot":
                raise ValueError(f"{path}: not a bfsph snapshot (format {attrs.get('format')!r})")
            arrays = {name: f[name][()] for name in f if isinstance(f[name], h5py.Dataset)}
        return cls(path=path, time=attrs["time"], step=attrs["step"], index=attrs["index"],
                   run_identity=attrs.get("run_identity", ""), **arrays)

    def __len__(self):
        return len(self.id)


class Run:
    """A run folder: case.h5 (what the preprocessor wrote), run.h5 (what the solver recorded),
    the snapshots, and the postprocessor's gauges.csv when it has run. Files are read when first
    asked for."""

    def __init__(self, folder):
        self.folder = os.fspath(folder)
        if not os.path.isfile(os.path.join(self.folder, "case.h5")):
            raise FileNotFoundError(f"{self.folder}: no case.h5 (not a bfsph run folder)")
        self._cache = {}

    def _file(self, name):
        path = os.path.join(self.folder, name)
        if not os.path.isfile(path):
            raise FileNotFoundError(f"{path}: no such file")
        return path

    def _once(self, key, read):
        if key not in self._cache:
            self._cache[key] = read()
        return self._cache[key]

    # ---- case.h5 -------------------------------------------------------------------------------
    @property
    def case_text(self):
        """The resolved case TOML the run was made from."""
        return self._once("case_text", lambda: self._read_text("case.h5", "case"))

    @property
    def case(self):
        return self._once("case", lambda: tomllib.loads(self.case_text))

    @property
    def dx(self):
        return self.case_attributes["dx"]

    @property
    def case_attributes(self):
        return self._once("case_attributes", lambda: self._read_attributes("case.h5"))

    @property
    def bed(self):
        """The bed sampled densely: x, h (the smoothed bed), dh, d2h, h_input (the profile read)."""
        return self._once("bed", lambda: self._read_group("case.h5", "bottom"))

    @property
    def initial(self):
        """Every particle as seeded: id, kind (0 fluid, 1 wall, 2 dummy), xi, zeta, x, y, u, v, p,
        volume."""
        return self._once("initial", lambda: self._read_group("case.h5", "particles"))

    # ---- run.h5 --------------------------------------------------------------------------------
    @property
    def attributes(self):
        """run.h5's root attributes: status, steps, wall_seconds, threads, bfsph_commit, ..."""
        return self._once("attributes", lambda: self._read_attributes("run.h5"))

    @property
    def status(self):
        return self.attributes.get("status", "running or killed")

    @property
    def log(self):
        """Every step: step, time, dt, ppe_iterations, ppe_residual."""
        return self._once("log", lambda: self._read_group("run.h5", "log"))

    @property
    def timing(self):
        return self._once("timing", lambda: self._read_group("run.h5", "timing"))

    @property
    def monitors(self):
        """run.h5 /monitors as {group: {series: array}}; {} for a run that has none. Per step:
        energy (relative_change, interior_density_drift and each sub-step's work in J/m: their
        cumulative sums are the energy budget) and devices (how often each acted); per process of
        the run: processes (start_step, steps, threads, wall_seconds, and started, version,
        commit, host as lists of str)."""
        def value(dataset):
            v = dataset[()]
            return _decoded(v).split("\n") if dataset.dtype.kind == "S" else v

        def read():
            with h5py.File(self._file("run.h5"), "r") as f:
                if "monitors" not in f:
                    return {}
                return {name: {k: value(v) for k, v in g.items()}
                        for name, g in f["monitors"].items()}
        return self._once("monitors", read)

    def units(self, monitor, series):
        """The unit of a monitor's series ("J/m", "1", "count", "s")."""
        with h5py.File(self._file("run.h5"), "r") as f:
            return _decoded(f["monitors"][monitor][series].attrs.get("unit", b""))

    # ---- snapshots -----------------------------------------------------------------------------
    def snapshot_files(self, every=1):
        return snapshot_files(self.folder, every)

    def snapshot(self, k):
        """The k-th snapshot in time order (negative from the end)."""
        files = self.snapshot_files()
        if not files:
            raise FileNotFoundError(f"{self.folder}/snapshots: no snapshots")
        return Snapshot.read(files[k])

    def snapshots(self, every=1):
        """Every `every`-th snapshot (and the last), read one at a time."""
        for path in self.snapshot_files(every):
            yield Snapshot.read(path)

    # ---- the postprocessor's tables ------------------------------------------------------------
    @property
    def gauges(self):
        """OUT/gauges.csv by column (t_s, then per gauge <name>_depth_m, <name>_top_m, ...)."""
        return self._once("gauges", lambda: self._read_columns("gauges.csv"))

    @property
    def probes(self):
        """OUT/probes.csv by column: t_s, then per [[probe]] <name>_u_m_s, _v_m_s, _p_pa."""
        return self._once("probes", lambda: self._read_columns("probes.csv"))

    @property
    def surface(self):
        """OUT/surface.csv by column: t_s, x_m, depth_m, level_m, one row per station and time."""
        return self._once("surface", lambda: self._read_columns("surface.csv"))

    # ---- helpers -------------------------------------------------------------------------------
    def _read_columns(self, name):
        """A CSV the postprocess wrote, by column; names kept as written (deletechars="")."""
        data = np.genfromtxt(self._file(name), delimiter=",", names=True, deletechars="")
        return {column: np.atleast_1d(data[column]) for column in data.dtype.names}

    def _read_text(self, name, dataset):
        with h5py.File(self._file(name), "r") as f:
            return _decoded(f[dataset][()])

    def _read_attributes(self, name):
        with h5py.File(self._file(name), "r") as f:
            return _attributes(f)

    def _read_group(self, name, group):
        with h5py.File(self._file(name), "r") as f:
            return _group(f[group])

    def __repr__(self):
        return f"bfsph.Run({self.folder!r})"
