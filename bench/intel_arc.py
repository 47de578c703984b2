#!/usr/bin/env python3
"""Are Intel's bowed inner walls in the data or in the estimate? (issue 2)

    python3 bench/intel_arc.py TRAJECTORY [DATASETS_DIR]

TRAJECTORY is `slamr map`'s trajectory.txt for intel.clf. For one pass along each inner corridor the script
builds two point clouds of the same scans: one at the trajectory's poses, one at poses chained from the
Kuemmerle ground-truth relations alone (consecutive relations composed from the pass's first pose, so the
estimator contributes nothing but that start). In each cloud it fits the inner wall (and, for contrast, a wall
of the same corridor across from it) with x = a + b*y and x = a + b*y + c*y^2, and prints the rms of both fits,
the curvature 2c (1/m) and the sagitta of the quadratic over the fitted span. It also fits the inner wall in
each single scan of the pass: one scan is placed by one rigid pose, which cannot bend it.
Pure Python 3 (no numpy); reads the logs in place.
"""
import math
import os
import sys

LOG_START_S = 976052857.0  # intel's first ipc timestamp, rounded down; times below are relative to it

# (name, pass start s, pass end s, [(wall, x0, x1, y0, y1)]) in the map frame of `slamr map` (the first
# odometry pose). The boxes hold one wall each over the span where the pass sees it.
PASSES = [
    ("west corridor", 285.0, 331.0, [("inner wall (bowed)", -6.6, -5.2, -12.8, -4.6),
                                     ("outer wall", -8.6, -7.6, -9.6, -4.8)]),
    ("east corridor", 125.0, 161.0, [("inner wall (bowed)", 10.8, 11.9, -18.2, -8.3),
                                     ("outer wall", 12.9, 13.9, -18.2, -13.2)]),
]


def compose(a, b):
    x, y, th = a
    c, s = math.cos(th), math.sin(th)
    return (x + c * b[0] - s * b[1], y + s * b[0] + c * b[1], th + b[2])


def read_trajectory(path):
    poses = {}
    for line in open(path):
        if line.startswith('#') or not line.strip():
            continue
        t, x, y, th = map(float, line.split())
        poses.setdefault(round(t, 6), (x, y, th))
    return poses


def read_scans(path):
    scans = {}
    for line in open(path):
        if not line.startswith('FLASER'):
            continue
        f = line.split()
        n = int(f[1])
        scans.setdefault(round(float(f[2 + n + 6]), 6), [float(r) for r in f[2:2 + n]])
    return scans


def chain_ground_truth(relations_path, start_pose, t0, t1):
    """Poses from composing consecutive relations (each timestamp to its nearest later one) from start_pose."""
    forward = {}
    for line in open(relations_path):
        f = line.split()
        a, b = round(float(f[0]), 6), round(float(f[1]), 6)
        if t0 <= a - LOG_START_S <= t1 and a < b < a + 5.0:
            forward.setdefault(a, []).append((b, (float(f[2]), float(f[3]), float(f[7]))))
    t = min(forward)
    chain = {t: start_pose(t)}
    while t in forward:
        b, z = min(forward[t])
        chain[b] = compose(chain[t], z)
        t = b
    return chain


def hits(ranges, pose):
    # FLASER with 180 beams: CARMEN's guess, -90 deg to +89 deg in 1 deg steps (docs/carmen_format.md).
    for k, r in enumerate(ranges):
        if 0.2 < r < 10.0:
            a = pose[2] - math.pi / 2 + k * math.pi / 180
            yield pose[0] + r * math.cos(a), pose[1] + r * math.sin(a)


def polyfit(points, degree):
    """Least squares x(y) of the given degree; returns (coefficients, rms)."""
    n = degree + 1
    a = [[sum(y ** (i + j) for _, y in points) for j in range(n)] for i in range(n)]
    b = [sum(x * y ** i for x, y in points) for i in range(n)]
    for i in range(n):
        for j in range(i + 1, n):
            f = a[j][i] / a[i][i]
            a[j] = [a[j][k] - f * a[i][k] for k in range(n)]
            b[j] -= f * b[i]
    c = [0.0] * n
    for i in reversed(range(n)):
        c[i] = (b[i] - sum(a[i][k] * c[k] for k in range(i + 1, n))) / a[i][i]
    rms = math.sqrt(sum((x - sum(c[k] * y ** k for k in range(n))) ** 2 for x, y in points) / len(points))
    return c, rms


def report(label, points):
    if len(points) < 10:
        print(f"    {label}: {len(points)} points, too few to fit")
        return
    _, line_rms = polyfit(points, 1)
    c, quad_rms = polyfit(points, 2)
    span = max(y for _, y in points) - min(y for _, y in points)
    turn_deg = math.degrees(abs(2 * c[2]) * span)
    print(f"    {label}: {len(points)} points over {span:.1f} m; line rms {line_rms:.3f} m, quadratic rms "
          f"{quad_rms:.3f} m, curvature {2 * c[2]:+.4f} 1/m (the tangent turns {turn_deg:.0f} deg), "
          f"sagitta {abs(c[2]) * (span / 2) ** 2:.2f} m")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    data = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), '..', '..', 'shared',
                                                                 'datasets')
    trajectory = read_trajectory(sys.argv[1])
    scans = read_scans(os.path.join(data, 'intel.clf'))
    relations = os.path.join(data, 'intel.relations')
    for name, t0, t1, walls in PASSES:
        truth = chain_ground_truth(relations, lambda t: trajectory[t], t0, t1)
        print(f"{name}: {len(truth)} scans of the pass {t0:.0f}-{t1:.0f} s")
        ours = {t: p for t, p in trajectory.items() if t0 <= t - LOG_START_S <= t1}
        # A heading drift that bent the wall would have to turn the robot by the wall's tangent change; the
        # ground truth's heading change along the pass bounds what drift there can be.
        times = sorted(truth)
        drift = max(abs((truth[t][2] - truth[times[0]][2]) - (trajectory[t][2] - trajectory[times[0]][2]))
                    for t in times)
        path_m = sum(math.hypot(truth[b][0] - truth[a][0], truth[b][1] - truth[a][1])
                     for a, b in zip(times, times[1:]))
        print(f"  heading change along the pass, slamr minus ground truth: at most {math.degrees(drift):.2f} deg "
              f"over {path_m:.1f} m of path")
        for wall, x0, x1, y0, y1 in walls:
            print(f"  {wall}")
            for label, poses in (("ground-truth chain", truth), ("slamr trajectory", ours)):
                points = [(x, y) for t, p in poses.items() if t in scans
                          for x, y in hits(scans[t], p) if x0 < x < x1 and y0 < y < y1]
                report(label, points)
        # One scan alone has no drift: a rigid pose cannot bend what it sees. Fit the inner wall in each scan of
        # the pass that sees at least 4 m of it (the pose only picks the points; curvature is rigid-invariant).
        _, x0, x1, y0, y1 = walls[0]
        curvatures = []
        for t, p in sorted(ours.items()):
            if t not in scans:
                continue
            points = [(x, y) for x, y in hits(scans[t], p) if x0 < x < x1 and y0 < y < y1]
            if len(points) >= 30 and max(y for _, y in points) - min(y for _, y in points) >= 4.0:
                curvatures.append(2.0 * polyfit(points, 2)[0][2])
        curvatures.sort()
        if curvatures:
            print(f"  inner wall in single scans: {len(curvatures)} scans see >= 4 m of it; curvature median "
                  f"{curvatures[len(curvatures) // 2]:+.4f} 1/m (quartiles {curvatures[len(curvatures) // 4]:+.4f}, "
                  f"{curvatures[3 * len(curvatures) // 4]:+.4f})")


if __name__ == '__main__':
    main()
