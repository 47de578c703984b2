#!/usr/bin/env python3
"""Is a corridor bowed by the estimate, or built that way? Compare its width in raw scans and in the map.

A single scan is rigid: the corridor's width across the robot (the nearest return left plus the nearest return
right, from the beams within 0.25 m of the robot's lateral axis) needs no pose estimate. Heading drift can bend a
corridor in the map, but it cannot change its width; so a corridor whose width changes along its length in the raw
scans is not straight-walled in the building. The estimated trajectory only says where along the corridor each
scan was taken. The same width is then measured in the map (PGM + YAML from `slamr map`) across the robot's median
position in each 1 m bin: if the map is right, the two columns agree.

  bench/corridor_width.py LOG MAP_DIR --box XMIN XMAX YMIN YMAX --heading-deg H

MAP_DIR holds trajectory.txt, map.pgm and map.yaml. Bearings follow core/io/carmen_lines.cpp (180 FLASER beams
span 179 deg). No-return and max-range readings are skipped.
"""
import argparse
import math
import os
import statistics


def fov_rad(beams):
    return {180: math.radians(179.0), 360: math.radians(179.5)}.get(beams, math.pi)


def read_trajectory(path):
    poses = []
    with open(path) as f:
        for line in f:
            if line.startswith('#') or not line.strip():
                continue
            poses.append(tuple(map(float, line.split()[:4])))
    return poses


def read_flaser_by_time(path, wanted):
    scans = {}
    with open(path, errors='replace') as f:
        for line in f:
            if not line.startswith('FLASER '):
                continue
            fields = line.split()
            try:
                key = round(float(fields[-3]), 6)  # the ipc timestamp, as in trajectory.txt
                if key in wanted:
                    scans[key] = [float(v) for v in fields[2:2 + int(fields[1])]]
            except (ValueError, IndexError):
                continue
    return scans


def scan_width_m(ranges, half_band_m=0.25):
    inc = fov_rad(len(ranges)) / (len(ranges) - 1)
    left, right = [], []
    for i, r in enumerate(ranges):
        if r <= 0.05 or r >= 40:
            continue
        a = -math.pi / 2 + i * inc
        if abs(r * math.cos(a)) < half_band_m:
            (left if math.sin(a) > 0 else right).append(abs(r * math.sin(a)))
    return min(left) + min(right) if left and right else None


class Map:
    def __init__(self, directory):
        meta = {}
        with open(os.path.join(directory, 'map.yaml')) as f:
            for line in f:
                if ':' in line and not line.startswith('#'):
                    k, v = line.split(':', 1)
                    meta[k.strip()] = v.strip()
        self.res = float(meta['resolution'])
        self.ox, self.oy = (float(v) for v in meta['origin'].strip('[]').split(',')[:2])
        with open(os.path.join(directory, meta['image']), 'rb') as f:
            data = f.read()
        tokens, pos = [], 0
        while len(tokens) < 4:  # P5, width, height, maxval, skipping comments
            while data[pos:pos + 1].isspace():
                pos += 1
            if data[pos:pos + 1] == b'#':
                pos = data.index(b'\n', pos) + 1
                continue
            end = pos
            while not data[end:end + 1].isspace():
                end += 1
            tokens.append(data[pos:end])
            pos = end
        self.w, self.h = int(tokens[1]), int(tokens[2])
        self.px = data[pos + 1:]

    def occupied(self, x, y):
        c = int((x - self.ox) / self.res)
        r = self.h - 1 - int((y - self.oy) / self.res)
        if not (0 <= c < self.w and 0 <= r < self.h):
            return True
        return self.px[r * self.w + c] < 100  # black = occupied (negate 0)

    def width_m(self, x, y, dir_rad, limit_m=20.0):
        nx, ny = -math.sin(dir_rad), math.cos(dir_rad)
        total = 0.0
        for sign in (1, -1):
            d = 0.0
            while d < limit_m and not self.occupied(x + sign * d * nx, y + sign * d * ny):
                d += self.res / 4
            total += d
        return total


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('log')
    ap.add_argument('map_dir')
    ap.add_argument('--box', nargs=4, type=float, required=True, metavar=('XMIN', 'XMAX', 'YMIN', 'YMAX'))
    ap.add_argument('--heading-deg', type=float, required=True, help='corridor axis; scans along either direction')
    ap.add_argument('--tolerance-deg', type=float, default=8.0)
    ap.add_argument('--min-scans', type=int, default=10)
    args = ap.parse_args()
    xmin, xmax, ymin, ymax = args.box
    axis = math.radians(args.heading_deg)

    def along_axis(th):
        return abs((th - axis + math.pi / 2) % math.pi - math.pi / 2) < math.radians(args.tolerance_deg)

    poses = [p for p in read_trajectory(os.path.join(args.map_dir, 'trajectory.txt'))
             if xmin < p[1] < xmax and ymin < p[2] < ymax and along_axis(p[3])]
    scans = read_flaser_by_time(args.log, {round(p[0], 6) for p in poses})
    grid = Map(args.map_dir)
    bins = {}
    for t, x, y, th in poses:
        ranges = scans.get(round(t, 6))
        w = scan_width_m(ranges) if ranges and len(ranges) > 1 else None
        if w is not None:
            bins.setdefault(round(x * math.cos(axis) + y * math.sin(axis)), []).append((w, x, y))
    print(f"{len(poses)} scans along {args.heading_deg:g} deg in x {xmin:g}..{xmax:g}, y {ymin:g}..{ymax:g}")
    print("| along axis (m) | scans | width in single scans, median (p25–p75) (m) | width in the map (m) |")
    print("|---|---|---|---|")
    for k in sorted(bins):
        v = bins[k]
        if len(v) < args.min_scans:
            continue
        widths = [w for w, _, _ in v]
        q = statistics.quantiles(widths)
        mx, my = statistics.median(x for _, x, _ in v), statistics.median(y for _, _, y in v)
        print(f"| {k} | {len(v)} | {statistics.median(widths):.2f} ({q[0]:.2f}–{q[2]:.2f}) | "
              f"{grid.width_m(mx, my, axis):.2f} |")


if __name__ == '__main__':
    main()
