#!/usr/bin/env python3
"""Side views of a 52-card ribbon spread: laid out by messypile (mode
believable) and with the fixed offsets digital tabletops use (each card flat,
one thickness above the one before). Writes docs/spread-vs-fixed.svg.

    cargo run --release -p messypile-cli -- arrange spread --count 52 \\
      | cargo run --release -p messypile-cli -- layout --mode believable > spread.json
    python3 scripts/spread-picture.py spread.json > docs/spread-vs-fixed.svg
"""
import json
import sys


def rotate(q, v):
    x, y, z, w = q
    vx, vy, vz = v
    # v' = v + 2 w (q × v) + 2 q × (q × v)
    tx, ty, tz = 2 * (y * vz - z * vy), 2 * (z * vx - x * vz), 2 * (x * vy - y * vx)
    return (vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx))


def side(item, position, rotation):
    lo, hi = item["min"], item["max"]
    pts = []
    for cx in (lo[0], hi[0]):
        for cy in (lo[1], hi[1]):
            for cz in (lo[2], hi[2]):
                r = rotate(rotation, (cx, cy, cz))
                pts.append((position[0] + r[0], position[1] + r[1]))
    # The side view of a box is the hull of its projected corners.
    pts = sorted(set(pts))
    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def main():
    layout = json.load(open(sys.argv[1]))
    items = layout["items"]
    t = items[0]["max"][1] - items[0]["min"][1]
    real = [(it, it["position"], it["rotation"]) for it in items]
    fixed = [(it, [it["x"], (k + 0.5) * t, it["z"]], [0.0, 0.0, 0.0, 1.0]) for k, it in enumerate(items)]
    xs = [p[0] for it, pos, rot in real for p in side(it, pos, rot)]
    x0, x1 = min(xs), max(xs)
    width, sx, sy = 900.0, 900.0 / (x1 - x0), 900.0 / (x1 - x0) * 10.0  # heights ×10
    rows = []
    top = 0.0
    for k, (name, cards) in enumerate([("messypile, mode believable", real), ("fixed offsets (each card one thickness higher)", fixed)]):
        base = 90 + k * 290
        high = max(p[1] for it, pos, rot in cards for p in side(it, pos, rot))
        last = cards[-1][1][1]
        top = max(top, high)
        rows.append(f'<text x="20" y="{base - high * sy - 16:.0f}" font-size="14">{name}: last card\'s centre {last * 1000:.2f} mm above the table, top {high * 1000:.2f} mm</text>')
        rows.append(f'<line x1="20" y1="{base}" x2="{20 + width}" y2="{base}" stroke="#555" stroke-width="1"/>')
        for i, (it, pos, rot) in enumerate(cards):
            pts = " ".join(f"{20 + (p[0] - x0) * sx:.2f},{base - p[1] * sy:.2f}" for p in side(it, pos, rot))
            shade = int(235 - 120 * i / max(1, len(cards) - 1))
            rows.append(f'<polygon points="{pts}" fill="rgb({shade},{shade},{min(255, shade + 20)})" stroke="#333" stroke-width="0.4"/>')
    print(f'<svg xmlns="http://www.w3.org/2000/svg" width="{width + 40:.0f}" height="420" viewBox="0 0 {width + 40:.0f} 420" font-family="sans-serif">')
    print('<rect width="100%" height="100%" fill="#f4f1ea"/>')
    print(f'<text x="20" y="410" font-size="11" fill="#555">Side views of a {len(items)}-card ribbon spread, 15 mm apart; heights ×10.</text>')
    print("\n".join(rows))
    print("</svg>")


if __name__ == "__main__":
    main()
