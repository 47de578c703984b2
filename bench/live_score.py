#!/usr/bin/env python3
"""Scores one `slamr live` run (bench/live.sh), or prints the table of all runs.
  live_score.py DIR WORLD SCALE LOAD   one tab-separated line of figures for the run in DIR
  live_score.py --table RUNS.tsv       the markdown table: per world and condition, median and worst
The figures come from `slamr closure` on the run's recording against its ground truth (DIR/closure.txt), and the
live trajectory is checked against that forward run pose by pose (they must be the same run)."""
import math, re, statistics, sys

FIELDS = ["world", "scale", "load", "closure_mm", "ate_rms_mm", "ate_max_mm", "heading_max_deg", "final_mm",
          "final_deg", "live_vs_offline_mm", "dropped"]

def read_traj(path):
    out = {}
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        t, x, y, th = map(float, line.split()[:4])
        out[t] = (x, y, th)
    return out

def score(d, world, scale, load):
    text = open(d + "/closure.txt").read()
    closure = float(re.search(r"cycle closure error ([\d.]+) mm", text).group(1))
    m = re.search(r"forward ATE mean [\d.]+ mm rms ([\d.]+) mm max ([\d.]+) mm, heading rms [\d.]+ deg max ([\d.]+) deg, "
                  r"final pose ([\d.]+) mm ([\d.]+) deg", text)
    live, offline = read_traj(d + "/trajectory.txt"), read_traj(d + "/closure/forward.txt")
    common = [t for t in live if t in offline]
    diff = max((math.hypot(live[t][0] - offline[t][0], live[t][1] - offline[t][1]) for t in common), default=float("nan"))
    if len(common) != len(live):
        diff = float("inf")
    dropped = re.search(r"(\d+) dropped", open(d + ".live.txt").read())
    row = [world, scale, load, closure] + [float(g) for g in m.groups()] + [1000 * diff, int(dropped.group(1)) if dropped else -1]
    print("\t".join(str(v) for v in row))

def table(path):
    rows = [dict(zip(FIELDS, line.rstrip("\n").split("\t"))) for line in open(path) if line.strip()]
    groups = {}
    for r in rows:
        groups.setdefault((r["world"], r["scale"] + "x", r["load"]), []).append(r)
    print("| world | time scale | load | runs | cycle closure mm (median / worst) | ATE rms mm | ATE max mm | heading max ° "
          "| final pose mm | final heading ° | live vs offline, worst mm | dropped |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for key in sorted(groups):
        g = groups[key]
        def mw(f):
            v = [float(r[f]) for r in g]
            return "%.1f / %.1f" % (statistics.median(v), max(v))
        def mw2(f):
            v = [float(r[f]) for r in g]
            return "%.2f / %.2f" % (statistics.median(v), max(v))
        print("| %s | %s | %s | %d | %s | %s | %s | %s | %s | %s | %.3f | %d |" % (
            key[0], key[1], key[2], len(g), mw("closure_mm"), mw("ate_rms_mm"), mw("ate_max_mm"), mw2("heading_max_deg"),
            mw("final_mm"), mw2("final_deg"), max(float(r["live_vs_offline_mm"]) for r in g),
            sum(int(r["dropped"]) for r in g)))

if __name__ == "__main__":
    if sys.argv[1] == "--table":
        table(sys.argv[2])
    else:
        score(*sys.argv[1:5])
