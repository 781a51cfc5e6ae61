#!/usr/bin/python3
"""Copies a small, fixed sample of a held-out `aimloop dataset` folder's crops into the
number classifier's test data (tests/data/classifier, read by tests/tracker/number_classifier_test.cpp).

    tools/sample_classifier_crops.py out/dataset/heldout tests/data/classifier [--per-class 12]

Of the crops the training script scores (its filter: truth crops unoccluded and seen less
than 80 degrees from head-on; every detector and negative crop), takes per class the given
number spread evenly over the class's crops in crops.csv order (so over both colours and the
whole run), copies the PNGs and writes heldout.csv (file, class, source, distance_m,
view_deg). Old PNGs in the destination are removed first. Deterministic: no randomness.
"""
import argparse
import csv
import glob
import os
import shutil
import sys

MAX_VIEW_DEG = 80.0  # as tools/train_number_classifier.py
CLASSES = 9


def scored(row):
    """The training script's filter (load_crops)."""
    return row["source"] != "truth" or (row["unoccluded"] == "1"
                                        and float(row["view_deg"]) <= MAX_VIEW_DEG)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dataset", help="held-out dataset folder (with crops.csv)")
    ap.add_argument("dest", help="folder to fill, e.g. tests/data/classifier")
    ap.add_argument("--per-class", type=int, default=12)
    args = ap.parse_args()
    index = os.path.join(args.dataset, "crops.csv")
    if not os.path.exists(index):
        sys.exit(f"{index}: not found (run `aimloop dataset` first)")
    by_class = [[] for _ in range(CLASSES)]
    with open(index, newline="") as f:
        for row in csv.DictReader(f):
            if scored(row):
                by_class[int(row["class"])].append(row)
    picked = []
    for c, rows in enumerate(by_class):
        n = len(rows)
        if n < args.per_class:
            sys.exit(f"{index}: class {c} has {n} usable crops, --per-class wants {args.per_class}")
        # Midpoints of per_class equal slices of the class's crops.
        picked += [rows[(2 * k + 1) * n // (2 * args.per_class)] for k in range(args.per_class)]
    os.makedirs(args.dest, exist_ok=True)
    for old in glob.glob(os.path.join(args.dest, "*.png")):
        os.remove(old)
    with open(os.path.join(args.dest, "heldout.csv"), "w", newline="") as f:
        out = csv.writer(f, lineterminator="\n")
        out.writerow(["file", "class", "source", "distance_m", "view_deg"])
        for row in picked:
            name = os.path.basename(row["file"])
            shutil.copyfile(os.path.join(args.dataset, row["file"]), os.path.join(args.dest, name))
            out.writerow([name, row["class"], row["source"], row["distance_m"], row["view_deg"]])
    print(f"wrote {len(picked)} crops and heldout.csv to {args.dest}")


if __name__ == "__main__":
    main()
