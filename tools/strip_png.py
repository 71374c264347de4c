#!/usr/bin/env python3
"""Joins PNGs of one size and format side by side: strip_png.py OUT.png IN.png... (the README's
animation strips; no image library needed)."""
import sys

from zoom_png import read_png, write_png


def main():
    target, sources = sys.argv[1], sys.argv[2:]
    images = [read_png(s) for s in sources]
    width, height, colour, _, _ = images[0]
    if any(i[:3] != images[0][:3] for i in images):
        sys.exit("strip_png.py: the images differ in size or format")
    rows = [b"".join(i[4][y] for i in images) for y in range(height)]
    write_png(target, width * len(images), height, colour, rows)


if __name__ == "__main__":
    main()
