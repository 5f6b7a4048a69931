"""HDF5 checks for the robustness tests (h5py, /usr/bin/python3).

  h5_check.py same A B [--ignore-attr NAME ...] [--only GROUP]
                                                  every dataset and attribute of A equals B's
                                                  bit for bit (NaN equals NaN), or only those
                                                  under GROUP (e.g. log); exit 1 otherwise
  h5_check.py readable DIR                        every *.h5 under DIR opens and every dataset
                                                  in it reads completely; exit 1 otherwise
"""
import pathlib
import sys

import h5py
import numpy as np


def walk(f):
    """(name, object) for the root and everything below it."""
    items = [("/", f)]
    f.visititems(lambda name, obj: items.append((name, obj)))
    return items


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype != b.dtype or a.shape != b.shape:
        return False
    if a.dtype.kind in "fc":
        # Compare the stored bytes: exact, and NaN payloads count as equal to themselves.
        return a.tobytes() == b.tobytes()
    return np.array_equal(a, b)


def same(path_a, path_b, ignore, only):
    problems = []
    with h5py.File(path_a, "r") as fa, h5py.File(path_b, "r") as fb:
        objs_a, objs_b = dict(walk(fa)), dict(walk(fb))
        if only:
            objs_a = {k: v for k, v in objs_a.items() if k == only or k.startswith(only + "/")}
            objs_b = {k: v for k, v in objs_b.items() if k == only or k.startswith(only + "/")}
            if not objs_a:
                problems.append(f"no {only} in {path_a}")
        if set(objs_a) != set(objs_b):
            problems.append(f"objects differ: {sorted(set(objs_a) ^ set(objs_b))}")
        for name in sorted(set(objs_a) & set(objs_b)):
            oa, ob = objs_a[name], objs_b[name]
            keys = (set(oa.attrs) | set(ob.attrs)) - ignore
            for k in sorted(keys):
                if k not in oa.attrs or k not in ob.attrs or not same_bits(oa.attrs[k], ob.attrs[k]):
                    problems.append(f"{name}: attribute {k} differs: "
                                    f"{oa.attrs.get(k)!r} vs {ob.attrs.get(k)!r}")
            if isinstance(oa, h5py.Dataset):
                va, vb = oa[()], ob[()]
                if np.shape(va) != np.shape(vb):
                    problems.append(f"{name}: shape {np.shape(va)} vs {np.shape(vb)}")
                elif not same_bits(va, vb):
                    diff = np.flatnonzero(np.asarray(va != vb).ravel())
                    problems.append(f"{name}: {len(diff)} of {np.size(va)} entries differ")
    for p in problems:
        print(f"{path_a} vs {path_b}: {p}", file=sys.stderr)
    return not problems


def readable(folder):
    bad = 0
    files = sorted(pathlib.Path(folder).rglob("*.h5"))
    for p in files:
        try:
            with h5py.File(p, "r") as f:
                for name, obj in walk(f):
                    if isinstance(obj, h5py.Dataset):
                        obj[()]
        except Exception as e:  # noqa: BLE001 - any failure to read is the finding
            print(f"{p}: does not read: {e}", file=sys.stderr)
            bad += 1
    print(f"{len(files)} .h5 files under {folder}, {bad} unreadable")
    return bad == 0 and len(files) > 0


def main(argv):
    if len(argv) >= 3 and argv[0] == "same":
        ignore, only = set(), None
        rest = argv[3:]
        while len(rest) >= 2 and rest[0] in ("--ignore-attr", "--only"):
            if rest[0] == "--ignore-attr":
                ignore.add(rest[1])
            else:
                only = rest[1].strip("/")
            rest = rest[2:]
        if rest:
            print(__doc__, file=sys.stderr)
            return 2
        return 0 if same(argv[1], argv[2], ignore, only) else 1
    if len(argv) == 2 and argv[0] == "readable":
        return 0 if readable(argv[1]) else 1
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
