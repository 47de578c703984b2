#!/usr/bin/env python3
"""Where a trajectory's Kuemmerle error comes from: relations within one visit against relations across laps.

    python3 bench/relations_split.py TRAJECTORY RELATIONS [WORST]

Same error as `slamr eval` (pose1^-1 * pose2 * expected^-1, translational norm; trajectory poses matched to the
relation timestamps to the microsecond). A relation whose two timestamps are less than 30 s apart joins scans of
one visit; the others join visits of the same place on different laps, i.e. they measure global consistency.
Prints both means, the cross-lap share of the error sum, and the WORST (default 10) relations with their error in
the first pose's frame (x forward). Pure Python 3.
"""
import math
import sys

SAME_VISIT_S = 30.0


def compose(a, b):
    x, y, th = a
    c, s = math.cos(th), math.sin(th)
    return (x + c * b[0] - s * b[1], y + s * b[0] + c * b[1], th + b[2])


def inverse(p):
    x, y, th = p
    c, s = math.cos(th), math.sin(th)
    return (-c * x - s * y, s * x - c * y, -th)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    worst = int(sys.argv[3]) if len(sys.argv) > 3 else 10
    poses = {}
    for line in open(sys.argv[1]):
        if line.startswith('#') or not line.strip():
            continue
        t, x, y, th = map(float, line.split())
        poses.setdefault(round(t, 6), (x, y, th))
    errors = []  # (translational error, t1, t2, error pose)
    unmatched = 0
    for line in open(sys.argv[2]):
        f = line.split()
        t1, t2 = round(float(f[0]), 6), round(float(f[1]), 6)
        if t1 not in poses or t2 not in poses:
            unmatched += 1
            continue
        e = compose(compose(inverse(poses[t1]), poses[t2]), inverse((float(f[2]), float(f[3]), float(f[7]))))
        errors.append((math.hypot(e[0], e[1]), t1, t2, e))
    if not errors:
        sys.exit("no relation matched the trajectory's timestamps")
    same = [e[0] for e in errors if abs(e[2] - e[1]) < SAME_VISIT_S]
    across = [e[0] for e in errors if abs(e[2] - e[1]) >= SAME_VISIT_S]
    total = sum(same) + sum(across)
    print(f"{len(errors)} relations ({unmatched} unmatched); mean {total / len(errors):.5f} m")
    if same:
        print(f"within one visit (< {SAME_VISIT_S:.0f} s apart): {len(same)}, mean {sum(same) / len(same):.5f} m")
    if across:
        print(f"across laps: {len(across)}, mean {sum(across) / len(across):.5f} m, "
              f"{100 * sum(across) / total:.0f} % of the error sum")
    start = min(poses)  # times below are seconds after the trajectory's first scan
    for err, t1, t2, e in sorted(errors, reverse=True)[:worst]:
        x, y, _ = poses[t1]
        print(f"  {err:.3f} m  t1 {t1 - start:7.1f} s  t2 {t2 - start:7.1f} s  at ({x:.1f}, {y:.1f}) m  "
              f"error forward {e[0]:+.3f} m, left {e[1]:+.3f} m, heading {math.degrees(e[2]):+.2f} deg")


if __name__ == '__main__':
    main()
