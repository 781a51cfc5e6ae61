#!/usr/bin/python3
"""Trains the tracker's number classifier on crops written by `aimloop dataset`.

    tools/train_number_classifier.py --data out/dataset/train --heldout out/dataset/heldout \
        --out models/number_classifier.onnx --report out/classifier [--seed 1] [--epochs 40]

Classes (the net's output order): sentry, 1-5, outpost, base, negative. Input: the grey patch
the tracker cuts (warpNumberPatch, 20x28 by default), normalised to zero mean and unit spread
(spread floored at 8 DN), exactly as tracker::normalizeNumberPatch does. Output: class
probabilities (softmax inside the net). Exported as ONNX opset 11 with a free batch size.
Reproducible: fixed seeds, one CPU thread, deterministic algorithms. Needs Debian's
python3-torch (1.13), numpy and OpenCV (python3-opencv). docs/classifier.md has the recipe.
"""
import argparse
import csv
import json
import os
import random
import sys

import cv2
import numpy as np
import torch
from torch import nn

CLASS_NAMES = ["sentry", "1", "2", "3", "4", "5", "outpost", "base", "negative"]
NEGATIVE = 8
MIN_SPREAD_DN = 8.0
MAX_VIEW_DEG = 80.0  # truth crops seen more edge-on than this show no readable sticker


def normalise(patch):
    """Matches tracker::normalizeNumberPatch: (p - mean) / max(std, 8)."""
    p = patch.astype(np.float32)
    return (p - p.mean()) / max(float(p.std()), MIN_SPREAD_DN)


def load_crops(folder):
    """Crops of one dataset folder kept for training or scoring, with their labels."""
    images, labels, sources = [], [], []
    with open(os.path.join(folder, "crops.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if row["source"] == "truth" and (row["unoccluded"] != "1"
                                             or float(row["view_deg"]) > MAX_VIEW_DEG):
                continue
            image = cv2.imread(os.path.join(folder, row["file"]), cv2.IMREAD_GRAYSCALE)
            if image is None:
                sys.exit(f"{folder}/crops.csv: cannot read crop {row['file']}")
            images.append(image)
            labels.append(int(row["class"]))
            sources.append(row["source"])
    if not images:
        sys.exit(f"{folder}/crops.csv: no usable crops")
    return images, np.array(labels, dtype=np.int64), sources


def font_digits(per_class, rng, height, width):
    """Digits 1-5 drawn in OpenCV's Hershey fonts, bold and filling most of the patch: more
    kinds of real-looking digit than the simulator's one font (docs/classifier.md). Drawn at 4x
    and shrunk, so the strokes are anti-aliased like a camera's."""
    images, labels = [], []
    fonts = [cv2.FONT_HERSHEY_SIMPLEX, cv2.FONT_HERSHEY_DUPLEX, cv2.FONT_HERSHEY_TRIPLEX]
    s = 4
    for digit in range(1, 6):
        for _ in range(per_class):
            canvas = np.full((height * s, width * s), rng.uniform(5, 70), np.float32)
            font = fonts[rng.integers(len(fonts))]
            thickness = int(rng.integers(3, 9))
            (tw, th), _ = cv2.getTextSize(str(digit), font, 1.0, thickness)
            scale = rng.uniform(0.6, 0.95) * height * s / th
            (tw, th), _ = cv2.getTextSize(str(digit), font, scale, thickness)
            x = (width * s - tw) / 2 + rng.uniform(-0.08, 0.08) * width * s
            y = (height * s + th) / 2 + rng.uniform(-0.06, 0.06) * height * s
            cv2.putText(canvas, str(digit), (int(x), int(y)), font, scale,
                        float(rng.uniform(110, 255)), thickness, cv2.LINE_AA)
            images.append(cv2.resize(canvas, (width, height), interpolation=cv2.INTER_AREA))
            labels.append(digit)
    return images, np.array(labels, dtype=np.int64)


def augment(image, rng, max_zoom):
    """A small random change of the cut: keypoint error, zoom, blur, noise, brightness. Zoom
    up to max_zoom covers bars found shorter than the plate's (the patch, twice the bar length
    tall, then holds only the middle of the sticker)."""
    h, w = image.shape
    scale = rng.uniform(0.9, max_zoom)
    angle = rng.uniform(-6.0, 6.0)
    m = cv2.getRotationMatrix2D(((w - 1) / 2, (h - 1) / 2), angle, scale)
    m[0, 2] += rng.uniform(-1.5, 1.5)
    m[1, 2] += rng.uniform(-1.5, 1.5)
    out = cv2.warpAffine(image.astype(np.float32), m, (w, h), flags=cv2.INTER_LINEAR,
                         borderMode=cv2.BORDER_REPLICATE)
    if rng.random() < 0.3:
        out = cv2.GaussianBlur(out, (3, 3), rng.uniform(0.3, 1.0))
    out = out * rng.uniform(0.5, 2.0) + rng.normal(0.0, rng.uniform(0.0, 4.0), out.shape)
    return np.clip(out, 0, 255)


class NumberNet(nn.Module):
    """Three small convolutions (c, 2c, 4c channels) and two dense layers (8c units): ~20k
    weights at c = 4, ~80k at c = 8."""

    def __init__(self, height, width, c):
        super().__init__()
        self.features = nn.Sequential(
            nn.Conv2d(1, c, 3, padding=1), nn.BatchNorm2d(c), nn.ReLU(), nn.MaxPool2d(2),
            nn.Conv2d(c, 2 * c, 3, padding=1), nn.BatchNorm2d(2 * c), nn.ReLU(), nn.MaxPool2d(2),
            nn.Conv2d(2 * c, 4 * c, 3, padding=1), nn.BatchNorm2d(4 * c), nn.ReLU())
        flat = 4 * c * (height // 4) * (width // 4)
        self.head = nn.Sequential(nn.Flatten(), nn.Linear(flat, 8 * c), nn.ReLU(), nn.Dropout(0.2),
                                  nn.Linear(8 * c, len(CLASS_NAMES)))

    def forward(self, x):
        return self.head(self.features(x))


class WithSoftmax(nn.Module):
    def __init__(self, net):
        super().__init__()
        self.net = net

    def forward(self, x):
        return torch.softmax(self.net(x), dim=1)


def to_tensor(images):
    return torch.from_numpy(np.stack([normalise(i) for i in images])[:, None, :, :])


def confusion(net, images, labels):
    with torch.no_grad():
        pred = net(to_tensor(images)).argmax(1).numpy()
    m = np.zeros((len(CLASS_NAMES), len(CLASS_NAMES)), dtype=np.int64)
    for t, p in zip(labels, pred):
        m[t, p] += 1
    return m


def markdown(m):
    head = "| true \\ predicted | " + " | ".join(CLASS_NAMES) + " | recall |\n"
    head += "|" + "---|" * (len(CLASS_NAMES) + 2) + "\n"
    rows = []
    for i, name in enumerate(CLASS_NAMES):
        total = m[i].sum()
        recall = f"{m[i, i] / total:.3f}" if total else "-"
        rows.append(f"| {name} | " + " | ".join(str(v) for v in m[i]) + f" | {recall} |")
    return head + "\n".join(rows) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", nargs="+", required=True, help="dataset folders to train on")
    ap.add_argument("--heldout", required=True, help="dataset folder scored, never trained on")
    ap.add_argument("--out", required=True, help="ONNX file to write")
    ap.add_argument("--report", required=True, help="folder for confusion.json / confusion.md")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--epochs", type=int, default=40)
    ap.add_argument("--batch", type=int, default=128)
    ap.add_argument("--font-digits", type=int, default=0,
                    help="per digit 1-5, this many bold font-drawn patches join the training set")
    ap.add_argument("--channels", type=int, default=4,
                    help="channels of the first convolution (the others 2x and 4x this)")
    ap.add_argument("--max-zoom", type=float, default=1.35,
                    help="largest zoom of the training augmentation (smallest 0.9)")
    args = ap.parse_args()

    random.seed(args.seed)
    np.random.seed(args.seed)
    torch.manual_seed(args.seed)
    torch.set_num_threads(1)
    torch.use_deterministic_algorithms(True)
    rng = np.random.default_rng(args.seed)

    images, labels = [], []
    for folder in args.data:
        i, l, _ = load_crops(folder)
        images += i
        labels.append(l)
    height, width = images[0].shape
    if args.font_digits:
        f_images, f_labels = font_digits(args.font_digits, rng, height, width)
        images += f_images
        labels.append(f_labels)
    labels = np.concatenate(labels)
    counts = np.bincount(labels, minlength=len(CLASS_NAMES))
    print("training crops per class:", dict(zip(CLASS_NAMES, counts.tolist())))
    held_images, held_labels, held_sources = load_crops(args.heldout)

    net = NumberNet(height, width, args.channels)
    # Rare classes weigh more, so the negatives' numbers do not swamp the stickers.
    weights = torch.tensor(np.where(counts > 0, counts.sum() / np.maximum(counts, 1), 0.0) /
                           len(CLASS_NAMES), dtype=torch.float32).clamp(max=20.0)
    loss_fn = nn.CrossEntropyLoss(weight=weights)
    opt = torch.optim.Adam(net.parameters(), lr=2e-3, weight_decay=1e-4)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=args.epochs)
    y = torch.from_numpy(labels)
    for epoch in range(args.epochs):
        net.train()
        order = rng.permutation(len(images))
        x = torch.from_numpy(np.stack([normalise(augment(images[k], rng, args.max_zoom))
                                       for k in order])[:, None])
        yo = y[order]
        total = 0.0
        for b in range(0, len(order), args.batch):
            opt.zero_grad()
            loss = loss_fn(net(x[b:b + args.batch]), yo[b:b + args.batch])
            loss.backward()
            opt.step()
            total += loss.item() * len(yo[b:b + args.batch])
        sched.step()
        if epoch % 5 == 4 or epoch == args.epochs - 1:
            net.eval()
            m = confusion(net, held_images, held_labels)
            print(f"epoch {epoch + 1}: loss {total / len(order):.4f}, held-out accuracy "
                  f"{np.trace(m) / m.sum():.4f}")

    net.eval()
    m = confusion(net, held_images, held_labels)
    os.makedirs(args.report, exist_ok=True)
    by_source = {}
    with torch.no_grad():
        pred = net(to_tensor(held_images)).argmax(1).numpy()
    for s in sorted(set(held_sources)):
        idx = [k for k, v in enumerate(held_sources) if v == s]
        by_source[s] = {"crops": len(idx),
                        "accuracy": float(np.mean(pred[idx] == held_labels[idx]))}
    report = {"classes": CLASS_NAMES, "confusion": m.tolist(), "accuracy": float(np.trace(m) / m.sum()),
              "by_source": by_source, "train_crops_per_class": counts.tolist(),
              "seed": args.seed, "epochs": args.epochs, "font_digits": args.font_digits,
              "channels": args.channels, "max_zoom": args.max_zoom,
              "patch": [width, height]}
    with open(os.path.join(args.report, "confusion.json"), "w") as f:
        json.dump(report, f, indent=2)
    with open(os.path.join(args.report, "confusion.md"), "w") as f:
        f.write(markdown(m))
    print(markdown(m))
    print("held-out accuracy by crop source:", by_source)

    dummy = torch.zeros(1, 1, height, width)
    torch.onnx.export(WithSoftmax(net), dummy, args.out, opset_version=11,
                      input_names=["patch"], output_names=["prob"],
                      dynamic_axes={"patch": {0: "n"}, "prob": {0: "n"}})
    print(f"wrote {args.out} ({os.path.getsize(args.out)} bytes)")


if __name__ == "__main__":
    main()
