#!/usr/bin/python3
"""Scores the number classifier on labelled real frames: every labelled plate is cut as the
tracker cuts it (tracker::warpNumberPatch, re-done here with the same OpenCV calls) from its
four labelled corners, normalised as tracker::normalizeNumberPatch does, and classified by
the ONNX model through OpenCV's dnn (the tracker's runtime).

    tools/eval_number_classifier.py --model models/number_classifier.onnx \
        --set pylabel_outpost ../shared/realdata/pylabel_outpost/resources/test_dataset/images \
              ../shared/realdata/pylabel_outpost/resources/test_dataset/labels pylabel \
        [--set NAME IMAGES LABELS sjtu4pt]... [--out out/classifier/real.json] [--crops DIR]

Formats: `pylabel` (cls cx cy w h x1 y1 .. x4 y4; cls 0-7 blue G,1-5,outpost,base; 8-15
red) and `sjtu4pt` (cls x1 y1 .. x4 y4; cls = colour * 9 + sticker). Corners TL, BL, BR, TR,
normalised. Prints and writes the confusion matrix per set and over all sets.
"""
import argparse
import glob
import json
import os
import sys

import cv2
import numpy as np

CLASS_NAMES = ["sentry", "1", "2", "3", "4", "5", "outpost", "base", "negative"]
PATCH_W, PATCH_H = 20, 28
HEIGHT_OVER_BAR = 2.0
WIDTH_OVER_SPACING = 0.6
MIN_SPREAD_DN = 8.0


def patch_corners(k):
    """tracker::numberPatchCorners for keypoints TL, BL, BR, TR (4x2 float)."""
    def stretched(top, bottom):
        c = 0.5 * (top + bottom)
        half = 0.5 * HEIGHT_OVER_BAR * (bottom - top)
        return c - half, c + half
    lt, lb = stretched(k[0], k[1])
    rt, rb = stretched(k[3], k[2])
    inset = 0.5 * (1.0 - WIDTH_OVER_SPACING)
    lerp = lambda a, b, t: a + t * (b - a)
    return np.float32([lerp(lt, rt, inset), lerp(lb, rb, inset), lerp(lb, rb, 1 - inset),
                       lerp(lt, rt, 1 - inset)])


def warp_patch(bgr, k):
    w, h = PATCH_W - 1, PATCH_H - 1
    dst = np.float32([[0, 0], [0, h], [w, h], [w, 0]])
    m = cv2.getPerspectiveTransform(patch_corners(k), dst)
    patch = cv2.warpPerspective(bgr, m, (PATCH_W, PATCH_H), flags=cv2.INTER_LINEAR,
                                borderMode=cv2.BORDER_CONSTANT, borderValue=0)
    return cv2.cvtColor(patch, cv2.COLOR_BGR2GRAY)


def normalise(patch):
    p = patch.astype(np.float32)
    return (p - p.mean()) / max(float(p.std()), MIN_SPREAD_DN)


def read_labels(path, fmt):
    plates = []
    for line in open(path):
        v = line.split()
        if not v:
            continue
        cls = int(float(v[0]))
        if fmt == "pylabel":
            number, pts = cls % 8, v[5:13]
        else:
            sticker = cls % 9
            number, pts = (7 if sticker == 8 else sticker), v[1:9]
        plates.append((number, np.float32(pts).reshape(4, 2)))
    return plates


def find_image(images, stem):
    for ext in (".png", ".jpg", ".jpeg", ".bmp"):
        p = os.path.join(images, stem + ext)
        if os.path.exists(p):
            return p
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", required=True)
    ap.add_argument("--set", nargs=4, action="append", required=True,
                    metavar=("NAME", "IMAGES", "LABELS", "FORMAT"))
    ap.add_argument("--out", help="JSON report")
    ap.add_argument("--crops", help="also write each plate's patch here (PNG)")
    args = ap.parse_args()
    net = cv2.dnn.readNetFromONNX(args.model)
    report, total = {}, np.zeros((9, 9), dtype=np.int64)
    for name, images, labels, fmt in args.set:
        if fmt not in ("pylabel", "sjtu4pt"):
            sys.exit(f"--set {name}: format must be pylabel or sjtu4pt, got {fmt}")
        m = np.zeros((9, 9), dtype=np.int64)
        plates = []
        for label in sorted(glob.glob(os.path.join(labels, "*.txt"))):
            stem = os.path.splitext(os.path.basename(label))[0]
            image_path = find_image(images, stem)
            if image_path is None:
                sys.exit(f"{label}: no image {stem}.* in {images}")
            bgr = cv2.imread(image_path)
            h, w = bgr.shape[:2]
            for i, (number, pts) in enumerate(read_labels(label, fmt)):
                k = pts * np.float32([w, h])
                patch = warp_patch(bgr, k)
                net.setInput(normalise(patch)[None, None])
                prob = net.forward()[0]
                pred = int(np.argmax(prob))
                m[number, pred] += 1
                plates.append({"image": stem, "plate": i, "true": CLASS_NAMES[number],
                               "predicted": CLASS_NAMES[pred], "score": float(prob[pred])})
                if args.crops:
                    os.makedirs(args.crops, exist_ok=True)
                    cv2.imwrite(os.path.join(args.crops, f"{name}_{stem}_{i}.png"), patch)
        total += m
        right = int(np.trace(m))
        print(f"{name}: {right} of {int(m.sum())} plates right")
        for p in plates:
            print(f"  {p['image']} #{p['plate']}: true {p['true']}, predicted {p['predicted']} "
                  f"({p['score']:.2f})")
        report[name] = {"confusion": m.tolist(), "right": right, "plates": plates}
    print(f"all sets: {int(np.trace(total))} of {int(total.sum())} right; called negative: "
          f"{int(total[:8, 8].sum())}")
    report["all"] = {"confusion": total.tolist(), "classes": CLASS_NAMES}
    if args.out:
        os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
        with open(args.out, "w") as f:
            json.dump(report, f, indent=2)


if __name__ == "__main__":
    main()
