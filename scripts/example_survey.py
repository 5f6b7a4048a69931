#!/usr/bin/python3
"""A synthetic surveyed bed profile for the README's tutorial (your own bed profile): a 4 m reach,
one point every 2 cm, a sand bar 0.15 m high (Gaussian, e-folding half-width 0.5 m, at x = 2 m) on
a bed sloping 1 % down to the right, plus survey noise of 4 mm standard deviation
(numpy default_rng(2026): every run writes the same file).
Usage: example_survey.py OUT.csv            write the profile
       example_survey.py --error OUT...     for preprocess outputs OUT/bottom.csv: how far the
                                            smoothed bed h is from the noise-free one"""
import argparse

import numpy as np


def true_bed(x):
    return 0.04 - 0.01 * x + 0.15 * np.exp(-((x - 2.0) / 0.5) ** 2)


def write_survey(path):
    x = np.round(np.arange(0, 4.0 + 1e-9, 0.02), 2)
    z = true_bed(x) + np.random.default_rng(2026).normal(0.0, 0.004, x.size)
    with open(path, "w") as f:
        f.write("# synthetic survey (scripts/example_survey.py): station and bed elevation, metres\n")
        f.write("station,elevation\n")
        f.writelines(f"{a:.2f},{b:.4f}\n" for a, b in zip(x, z))


def print_errors(outs):
    print("output: smoothing_length, |h - noise-free bed| rms and max, bar crest h - true crest")
    for out in outs:
        d = np.genfromtxt(out + "/bottom.csv", delimiter=",", names=True)
        err = d["h"] - true_bed(d["x"])
        with open(out + "/case.resolved.toml") as f:
            s = next(l.split("=")[1].split("#")[0].strip() for l in f
                     if l.startswith("smoothing_length"))
        print(f"{out}: smoothing_length = {s} m, rms {np.sqrt(np.mean(err ** 2)) * 1000:.1f} mm, "
              f"max {np.abs(err).max() * 1000:.1f} mm, crest "
              f"{(d['h'].max() - true_bed(d['x']).max()) * 1000:+.1f} mm")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\nUsage")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", nargs="+", metavar="OUT",
                        help="the CSV to write, or with --error the preprocess output folders")
    parser.add_argument("--error", action="store_true",
                        help="for preprocess outputs OUT/bottom.csv: how far the smoothed bed h is "
                             "from the noise-free one")
    args = parser.parse_args()
    if args.error:
        print_errors(args.out)
    elif len(args.out) != 1:
        parser.error("one CSV to write")
    else:
        write_survey(args.out[0])


if __name__ == "__main__":
    main()
