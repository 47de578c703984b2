#!/usr/bin/env python3
"""ATE of a slamr navigate (or slamr live) run: trajectory.txt against ground_truth.txt (both `timestamp x y theta`,
the truth already on the trajectory's clock). The estimate is aligned to the truth by the least-squares rigid SE(2)
transform (as core/eval's absoluteTrajectoryError does), then the RMS and the largest position error are printed.

    python3 bench/navigation_ate.py RUN_DIR [RUN_DIR ...]
prints one line per run: RUN_DIR poses N ate_rmse_m E ate_max_m M
"""
import math
import os
import sys


def read_poses(path):
    poses = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            t, x, y, th = (float(v) for v in line.split()[:4])
            poses[round(t, 6)] = (x, y, th)
    return poses


def align(est, tru):
    """The rotation and translation that best map est's points onto tru's (2D Kabsch)."""
    n = len(est)
    ex, ey = sum(p[0] for p in est) / n, sum(p[1] for p in est) / n
    tx, ty = sum(p[0] for p in tru) / n, sum(p[1] for p in tru) / n
    sxx = sum((e[0] - ex) * (t[0] - tx) + (e[1] - ey) * (t[1] - ty) for e, t in zip(est, tru))
    sxy = sum((e[0] - ex) * (t[1] - ty) - (e[1] - ey) * (t[0] - tx) for e, t in zip(est, tru))
    a = math.atan2(sxy, sxx)
    c, s = math.cos(a), math.sin(a)
    return a, tx - (c * ex - s * ey), ty - (s * ex + c * ey)


def ate(run_dir):
    if not os.path.isfile(os.path.join(run_dir, "trajectory.txt")):
        return None
    est_all = read_poses(run_dir + "/trajectory.txt")
    tru_all = read_poses(run_dir + "/ground_truth.txt")
    times = sorted(t for t in est_all if t in tru_all)
    if len(times) < 3:
        return None
    est = [est_all[t] for t in times]
    tru = [tru_all[t] for t in times]
    a, dx, dy = align(est, tru)
    c, s = math.cos(a), math.sin(a)
    errs = [math.hypot(c * e[0] - s * e[1] + dx - t[0], s * e[0] + c * e[1] + dy - t[1]) for e, t in zip(est, tru)]
    return len(times), math.sqrt(sum(e * e for e in errs) / len(errs)), max(errs)


def main(dirs):
    for d in dirs:
        r = ate(d)
        print("%s poses %s ate_rmse_m %s ate_max_m %s" % ((d,) + (("-", "-", "-") if r is None else
                                                         (r[0], "%.3f" % r[1], "%.3f" % r[2]))))


if __name__ == "__main__":
    main(sys.argv[1:])
