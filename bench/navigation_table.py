#!/usr/bin/env python3
"""The table of bench/navigation.sh: one row per world group (shipped, generated) and overall, from each run's
result.txt (written by slamr navigate, measured by the simulator on the true world). A tag goal counts as reached
when the navigator reached it and the true end is within 0.15 m and 10 degrees of its target (issue 17)."""
import os
import re
import statistics
import sys
from collections import Counter

KEYS = ("time_s", "path_m", "min_clearance_m", "contacts", "shortest_m", "coverage", "goal_error_m", "goal_error_deg")


def parse(line):
    m = re.match(r"result (reached|failed (.*?)) time_s ", line)
    if not m:
        return None
    r = {"reached": m.group(1) == "reached", "reason": m.group(2) or ""}
    for key in KEYS:
        v = re.search(r"\b%s (\S+)" % key, line)
        if v:
            r[key] = float(v.group(1))
    return r


def load(out):
    runs = []
    for name in sorted(os.listdir(os.path.join(out, "runs"))):
        path = os.path.join(out, "runs", name, "result.txt")
        if not os.path.isfile(path):
            continue
        with open(path) as f:
            line = next((l for l in f if l.startswith("result ")), "")
        r = parse(line)
        if r:
            world, goal = name.split("__")
            r.update(world=world, goal=goal, generated=world.startswith("gen_"))
            runs.append(r)
    return runs


def within(r):
    return r["reached"] and r.get("goal_error_m", 1e9) <= 0.15 and r.get("goal_error_deg", 1e9) <= 10.0


def median(values, fmt):
    return fmt % statistics.median(values) if values else "–"


def reason_kind(reason):
    """The reason without the tag's label or the object's place, so that alike failures count together."""
    reason = re.sub(r" at \(.*?\)", "", reason)
    return re.sub(r"^tag not on the map yet: .*", "tag not on the map yet", reason)


def failures(runs):
    c = Counter(reason_kind(r["reason"]) if not r["reached"] else "off the pose (> 0.15 m or 10°)"
                for r in runs if not within(r))
    return "; ".join("%s: %d" % (k, v) for k, v in sorted(c.items())) or "none"


def tag_row(label, runs):
    tags = [r for r in runs if r["goal"] != "explore"]
    if not tags:
        return None
    ok = [r for r in tags if within(r)]
    ratios = [r["path_m"] / r["shortest_m"] for r in ok if r.get("shortest_m", 0) > 0.05]
    return "| %s | %d | %.1f %% (%d) | %d | %s | %s | %s | %s |" % (
        label, len(tags), 100.0 * len(ok) / len(tags), len(ok), sum(int(r["contacts"]) for r in tags),
        median([r["min_clearance_m"] for r in tags], "%.3f m"), failures(tags), median([r["time_s"] for r in ok], "%.1f s"),
        median(ratios, "%.2f"))


def explore_row(label, runs):
    ex = [r for r in runs if r["goal"] == "explore"]
    if not ex:
        return None
    cov = [r.get("coverage", 0.0) for r in ex]
    return "| %s | %d | %d | %d | %s | %.1f %% | %.1f %% | %s | %s |" % (
        label, len(ex), sum(r["reached"] for r in ex), sum(int(r["contacts"]) for r in ex),
        "; ".join("%s: %s" % (r["world"], r["reason"]) for r in ex if not r["reached"]) or "none",
        100.0 * statistics.median(cov), 100.0 * min(cov), sum(c >= 0.95 for c in cov),
        median([r["time_s"] for r in ex], "%.0f s"))


def main(out):
    runs = load(out)
    groups = [("shipped", [r for r in runs if not r["generated"]]), ("generated", [r for r in runs if r["generated"]]),
              ("all", runs)]
    print("Tag goals (reached = the navigator reached it and the true end is within 0.15 m and 10° of its target):\n")
    print("| worlds | goals | reached | contacts | median least clearance | failures by reason | median time | median path ratio |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for label, rs in groups:
        row = tag_row(label, rs)
        if row:
            print(row)
    print("\nExplore from each world's start (coverage: the share of the true reachable floor the map classifies):\n")
    print("| worlds | runs | back at the start | contacts | failures | median coverage | least coverage | ≥ 95 % | median time |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for label, rs in groups:
        row = explore_row(label, rs)
        if row:
            print(row)
    print("\nPer run (failures and misses):\n")
    for r in runs:
        if not within(r) or int(r["contacts"]) > 0 or (r["goal"] == "explore" and r.get("coverage", 0) < 0.95):
            print("- %s %s: %s, error %s m / %s°, contacts %d, coverage %s" % (
                r["world"], r["goal"], "reached" if r["reached"] else "failed " + r["reason"],
                r.get("goal_error_m", "–"), r.get("goal_error_deg", "–"), int(r["contacts"]), r.get("coverage", "–")))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "bench/out/navigation/ideal")
