"""Structure-aware mutants of a bfsph HDF5 file, for the readers' robustness test.

    h5_mutants.py BASE.h5 OUTDIR COUNT SEED

Writes OUTDIR/mutant_NNN.h5: each a valid HDF5 copy of BASE.h5 with one to three of its datasets
or root attributes replaced by one of another shape, type or length (2-D, scalar, empty, one
element more or fewer, strings fixed and variable-length, arrays of strings, integers for
floats, a compound), or removed, or a group put in their place. Prints one line per mutant
naming what was changed. Deterministic for a seed.
"""
import random
import sys

import h5py
import numpy as np


def names_of(f):
    datasets = []
    f.visititems(lambda name, obj: datasets.append("/" + name) if isinstance(obj, h5py.Dataset) else None)
    return datasets, list(f.attrs.keys())


def replacement(rng, n):
    kind = rng.choice(["2d", "scalar", "empty", "longer", "shorter", "fixed_string", "vlen_string",
                       "string_array", "int8", "float32", "compound", "nan", "huge_length"])
    if kind == "2d":
        return kind, np.zeros((max(n, 1), 2))
    if kind == "scalar":
        return kind, np.float64(1.5)
    if kind == "empty":
        return kind, np.zeros(0)
    if kind == "longer":
        return kind, np.ones(n + 1)
    if kind == "shorter":
        return kind, np.ones(max(n - 1, 0))
    if kind == "fixed_string":
        return kind, np.array(b"bfsph", dtype="S5")
    if kind == "vlen_string":
        return kind, "bfsph"
    if kind == "string_array":
        return kind, np.array([b"a", b"b", b"c"])
    if kind == "int8":
        return kind, np.ones(n, dtype=np.int8)
    if kind == "float32":
        return kind, np.ones(n, dtype=np.float32)
    if kind == "compound":
        return kind, np.zeros(n, dtype=[("a", "f8"), ("b", "i4")])
    if kind == "nan":
        return kind, np.full(n, np.nan)
    return kind, np.ones(min(4 * n + 1000, 100000))


def main():
    base, out, count, seed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    rng = random.Random(seed)
    with h5py.File(base, "r") as f:
        datasets, attrs = names_of(f)
    for k in range(count):
        path = f"{out}/mutant_{k:03d}.h5"
        with open(base, "rb") as src, open(path, "wb") as dst:
            dst.write(src.read())
        changes = []
        with h5py.File(path, "r+") as f:
            for _ in range(rng.randint(1, 3)):
                if rng.random() < 0.7 and datasets:
                    name = rng.choice(datasets)
                    if name not in f or not isinstance(f[name], h5py.Dataset):
                        continue
                    n = f[name].shape[0] if f[name].shape else 1
                    del f[name]
                    action = rng.random()
                    if action < 0.1:
                        changes.append(f"{name}: removed")
                    elif action < 0.2:
                        f.create_group(name)
                        changes.append(f"{name}: a group")
                    else:
                        kind, value = replacement(rng, n)
                        f[name] = value
                        changes.append(f"{name}: {kind}")
                elif attrs:
                    key = rng.choice(attrs)
                    kind, value = replacement(rng, 1)
                    if rng.random() < 0.15:
                        if key in f.attrs:
                            del f.attrs[key]
                        changes.append(f"/:{key}: removed")
                    else:
                        f.attrs[key] = value
                        changes.append(f"/:{key}: {kind}")
        print(f"{path}\t{'; '.join(changes)}")


main()
