#!/usr/bin/python3
"""Check the frames testRender.sh rendered of the floating-cylinder tank (water 0.12 m x 0.08 m,
a cylinder of D = 0.02 m on the surface, walls on three sides):

  type.png    the requested size; most of the tank drawn; the fluid, solid and wall colours
              each present in proportion; the cylinder above the bulk of the water (not
              flipped); the walls left and right of the water
  body.png    the body's colour present, the water lighter than opaque fluid (translucent)
  normal.png  faceNormal:x (into the fluid) on the walls: the left wall red, the right one blue

    checkFrames.py <frame directory> <width> <height>
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bin"))
from fvpRenderLib import BACKGROUND, BODY_COLOURS, TYPE_COLOURS  # noqa: E402

failures = []


def check(ok, what):
    print(f"  {'ok  ' if ok else 'FAIL'} {what}")
    if not ok:
        failures.append(what)


def load(path, width, height):
    check(os.path.isfile(path), f"{path} exists")
    if not os.path.isfile(path):
        return None
    img = plt.imread(path)[:, :, :3]
    check(img.shape[:2] == (height, width), f"{os.path.basename(path)}: {img.shape[1]} x "
          f"{img.shape[0]} pixels, requested {width} x {height}")
    return img


def near(img, colour, tol=3.0 / 255):
    return np.all(np.abs(img - np.asarray(colour)) <= tol, axis=2)


def view(img):
    """The image left of the colour-bar/legend column (fvpRender's default width 0.16)."""
    return img[:, :int(0.84 * img.shape[1])]


def drawn(img):
    return ~near(img, BACKGROUND, 8.0 / 255)


def main():
    frames, width, height = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    total = width * height

    print("type.png")
    img = load(os.path.join(frames, "type.png"), width, height)
    if img is not None:
        share = drawn(img).sum() / total
        check(share > 0.25, f"particles drawn on {100 * share:.0f} % of the image (> 25 %)")
        masks = {t: near(img, TYPE_COLOURS[t]) for t in ("fluid", "solid", "wall", "dummy")}
        counts = {t: int(m.sum()) for t, m in masks.items()}
        print(f"  pixels per type colour: {counts}")
        check(counts["fluid"] > 0.15 * total, "fluid colour on > 15 % of the image")
        check(counts["solid"] > 0.002 * total, "solid colour on > 0.2 % of the image")
        check(counts["wall"] + counts["dummy"] > 0.02 * total, "wall colours on > 2 %")
        present = sum(1 for c in counts.values() if c > 0.001 * total)
        check(present >= 3, f"{present} distinct type colours (>= 3)")
        if counts["fluid"] and counts["solid"] and counts["wall"]:
            tank = {t: view(m) for t, m in masks.items()}
            rows = {t: np.nonzero(m)[0].mean() for t, m in tank.items() if m.any()}
            cols = {t: np.nonzero(m)[1] for t, m in tank.items() if m.any()}
            check(rows["solid"] < rows["fluid"],
                  "the cylinder above the bulk of the water (image rows grow downwards)")
            check(cols["wall"].min() < cols["fluid"].min() and
                  cols["wall"].max() > cols["fluid"].max(), "walls left and right of the water")

    print("body.png")
    img = load(os.path.join(frames, "body.png"), width, height)
    if img is not None:
        body = near(img, BODY_COLOURS[0]).sum()
        check(body > 0.002 * total, f"body colour on {body} pixels (> 0.2 % of the image)")
        opaque = near(img, TYPE_COLOURS["fluid"]).sum()
        check(opaque < 0.01 * total, "no opaque fluid colour (the water is translucent)")
        bluish = (img[:, :, 2] > img[:, :, 0] + 0.05) & drawn(img)
        check(bluish.sum() > 0.15 * total, "translucent blue water on > 15 % of the image")

    print("normal.png")
    img = load(os.path.join(frames, "normal.png"), width, height)
    if img is not None:
        img = view(img)
        width = img.shape[1]
        # Only the walls are coloured by the scalar; fluid and cylinder keep their type colour.
        coloured = (drawn(img) & (np.abs(img[:, :, 0] - img[:, :, 2]) > 0.2) &
                    ~near(img, TYPE_COLOURS["fluid"]) & ~near(img, TYPE_COLOURS["solid"]))
        cols = np.nonzero(coloured)[1]
        check(len(cols) > 0.01 * total, "walls coloured by the scalar")
        if len(cols):
            mid = 0.5 * (cols.min() + cols.max())
            left = coloured & (np.arange(width)[None, :] < mid)
            right = coloured & (np.arange(width)[None, :] > mid)
            check(left.any() and (img[left][:, 0] > img[left][:, 2]).mean() > 0.9,
                  "left wall (n_x = +1: the normal points into the fluid) red")
            check(right.any() and (img[right][:, 2] > img[right][:, 0]).mean() > 0.9,
                  "right wall (n_x = -1) blue")

    if failures:
        print(f"checkFrames: {len(failures)} check(s) failed")
        sys.exit(1)
    print("checkFrames: all checks pass")


if __name__ == "__main__":
    main()
