"""The snapshot files of a run folder, shared by the scripts that read them.
snapshot_files(OUT, every=1): OUT/snapshots/snap_*.h5 in time order, every `every`-th one and
always the last; [] when there are none (each caller says what that means for it)."""
import glob


def snapshot_files(out, every=1):
    files = sorted(glob.glob(out + "/snapshots/snap_*.h5"))
    picked = files[::every]
    if files and (len(files) - 1) % every:
        picked.append(files[-1])
    return picked
