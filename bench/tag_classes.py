#!/usr/bin/env python3
"""Tabulates the tag error of bench/tag_classes.sh's runs by the class of the tagged object.

Usage: tag_classes.py OUT_DIR   (OUT_DIR holds worlds/*.world and runs/NAME-sN.txt)
The class comes from the generated object's name and size (core/sim/object_placer.cpp): pot_ = cylinder,
box_ = free-standing box, cabinet_ = box against a wall (long when over 1 m along it), corner_ = corner cabinet.
"""
import pathlib
import re
import shlex
import sys


def world_classes(path):
    """tag id -> class, from a .world file."""
    objects, tags = {}, {}
    for line in path.read_text(encoding="utf-8").splitlines():
        words = shlex.split(line, comments=True)
        if not words:
            continue
        if words[0] == "box":
            name, width = words[1], float(words[4])
            if name.startswith("corner_"):
                objects[name] = "corner"
            elif name.startswith("cabinet_"):
                objects[name] = "wall, long" if width > 1.0 else "wall"
            else:
                objects[name] = "free box"
        elif words[0] == "cylinder":
            objects[words[1]] = "cylinder"
        elif words[0] == "tag":
            tags[words[1]] = words[2]
    return {tag: objects.get(obj, "other") for tag, obj in tags.items()}


def rank(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, int(q * (len(v) - 1) + 0.5))]


def main():
    out = pathlib.Path(sys.argv[1])
    rows = []
    for txt in sorted((out / "runs").glob("*.txt")):
        m = re.match(r"(gen_[a-z]+_\d+)-s(\d+)$", txt.stem)
        if not m:
            continue
        classes = world_classes(out / "worlds" / (m.group(1) + ".world"))
        text = txt.read_text(encoding="utf-8", errors="replace")
        for t in re.finditer(r"^tag (\S+) \(.*\) error ([-0-9.]+) mm reads", text, re.M):
            rows.append((m.group(1), int(m.group(2)), t.group(1), classes.get(t.group(1), "other"), float(t.group(2))))
    print("| class | tags | median (mm) | within 50 mm | beyond 100 mm | worst (mm) |")
    print("|---|---|---|---|---|---|")
    for cls in ["cylinder", "free box", "wall", "wall, long", "corner", "other", "all"]:
        v = [r[4] for r in rows if cls == "all" or r[3] == cls]
        if not v:
            continue
        within = 100.0 * sum(x <= 50 for x in v) / len(v)
        print(f"| {cls} | {len(v)} | {rank(v, .5):.1f} | {within:.0f} % | {sum(x > 100 for x in v)} | {max(v):.1f} |")
    with open(out / "tag_classes.tsv", "w", encoding="utf-8") as f:
        f.write("world\tnoise_seed\ttag\tclass\terror_mm\n")
        for r in rows:
            f.write("\t".join(str(x) for x in r) + "\n")


if __name__ == "__main__":
    main()
