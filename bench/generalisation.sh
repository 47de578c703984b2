#!/usr/bin/env bash
# SLAM-R on generated worlds it was never tuned on (issue 15): `slamr world generate` worlds x 3 simulator noise
# seeds, each through `slamr closure --world FILE --drive FILE`, with RFID tags and without. Writes a markdown table
# (median, 95th percentile and worst of each figure) and a PNG of the distributions.
#
#   bash bench/generalisation.sh [BUILD_DIR] [OUT_DIR] [SPLIT] [NOISE] [JOBS] [WORLDS] [SLAM_OPTIONS]
#     SPLIT   tuning (default) or reporting
#     NOISE   the simulator's noise profile: realistic (default) or ideal (docs/simulator.md)
#     JOBS    closure runs at once (default 2; the machine's cores are shared, keep it at 2 or less)
#     WORLDS  run only the split's first WORLDS worlds (a quick look; default all)
#     SLAM_OPTIONS  estimator options for every run, one word each (e.g. "--short-range-hole-width 0.1"): to compare
#             a choice on the tuning split; the shipped defaults when empty
# Runs already in OUT_DIR are kept, so an interrupted run resumes; delete OUT_DIR to start afresh.
#
# The two splits. Options of the estimator may be chosen by looking at the TUNING split only. The REPORTING split
# is never used to choose an option: it is run once, at the end, with the options already fixed, and its numbers
# are the ones reported. Do not add reporting seeds to the tuning split or tune on their results.
TUNING_SEEDS=$(seq 1 20)
REPORTING_SEEDS=$(seq 1001 1020)
NOISE_SEEDS="1 2 3"
# World seed s is generated as kind KINDS[s % 6], so each split has every kind (mixed picks one by seed itself).
KINDS=(room lshape ushape corridor office mixed)

set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-bench/out/generalisation}
split=${3:-tuning}
noise=${4:-realistic}
jobs=${5:-2}
limit=${6:-0}
slam_options=${7:-}
slamr="$build/app/slamr/slamr"
plot="$build/bench/distribution_plot"
[ -x "$slamr" ] || { echo "no $slamr: build first (ninja -C $build slamr distribution_plot)" >&2; exit 1; }
case "$split" in
  tuning) seeds=$TUNING_SEEDS ;;
  reporting) seeds=$REPORTING_SEEDS ;;
  *) echo "SPLIT must be tuning or reporting" >&2; exit 1 ;;
esac
[ "$jobs" -le 2 ] || { echo "JOBS must be 1 or 2 (shared cores)" >&2; exit 1; }
[ "$limit" -gt 0 ] && seeds=$(echo "$seeds" | head -n "$limit")
out="$out/$split-$noise"
mkdir -p "$out/worlds" "$out/runs"

# 1. The worlds (each checked by the generator's validator; a failing seed is regenerated deterministically).
for s in $seeds; do
  kind=${KINDS[$((s % 6))]}
  "$slamr" world generate --seed "$s" --kind "$kind" -o "$out/worlds" > "$out/worlds/gen_${kind}_$s.check"
done

# 2. The closure runs: world x noise seed x {tags, no tags}.
runs="$out/runs.list"
: > "$runs"
for s in $seeds; do
  kind=${KINDS[$((s % 6))]}
  for n in $NOISE_SEEDS; do
    for t in tags notags; do echo "gen_${kind}_$s $n $t" >> "$runs"; done
  done
done
run_one() {  # NAME NOISE_SEED tags|notags; a run whose figures are already there is kept (resume)
  local name=$1 n=$2 t=$3 extra=()
  grep -q '^cycle closure error' "$OUT/runs/$name-s$n-$t.txt" 2>/dev/null && return 0
  [ "$t" = notags ] && extra=(--no-tags)
  # shellcheck disable=SC2206  # one option or value per word, by design
  extra+=($SLAM_OPTIONS)
  "$SLAMR" closure --world "$OUT/worlds/$name.world" --drive "$OUT/worlds/$name.drive" --sim-seed "$n" \
    --noise "$NOISE" "${extra[@]}" -o "$OUT/runs/$name-s$n-$t" > "$OUT/runs/$name-s$n-$t.txt" 2>&1 ||
    echo "FAILED $name $n $t" >&2
}
export -f run_one
export SLAMR="$slamr" OUT="$out" NOISE="$noise" SLAM_OPTIONS="$slam_options"
xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ < "$runs"

# 3. One line per run and per tag, then the table and the plot.
python3 - "$out" "$split" "$noise" <<'PY'
import pathlib, re, sys
out, split, noise = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3]
num = r"([-0-9.]+)"
figures = [  # (name in the table, regex on closure.txt, unit)
    ("cycle closure (mm)", r"^cycle closure error " + num, "mm"),
    ("forward ATE mean (mm)", r"^forward ATE mean " + num, "mm"),
    ("backward ATE mean (mm)", r"^backward ATE mean " + num, "mm"),
    ("odometry ATE mean (mm)", r"^odometry ATE mean " + num, "mm"),
    ("final heading error, forward (deg)", r"^final heading error forward " + num, "deg"),
    ("final heading error, backward (deg)", r"^final heading error forward [-0-9.]+ deg backward " + num, "deg"),
    ("cycle closure heading (deg)", r"^cycle closure heading error " + num, "deg"),
]
rows, tags, missing = [], [], []
for txt in sorted((out / "runs").glob("*.txt")):
    m = re.match(r"(gen_[a-z]+_\d+)-s(\d+)-(tags|notags)$", txt.stem)
    if not m:
        continue
    text = txt.read_text(encoding="utf-8", errors="replace")
    cond = "tags" if m.group(3) == "tags" else "no tags"
    values = {}
    for name, rx, _ in figures:
        f = re.search(rx, text, re.M)
        if f:
            values[name] = float(f.group(1))
    if len(values) < len(figures):
        missing.append(txt.name)
        continue
    fwd, bwd = values["forward ATE mean (mm)"], values["backward ATE mean (mm)"]
    values["backward / forward ATE"] = bwd / fwd if fwd > 0 else float("inf")
    rows.append((m.group(1), int(m.group(2)), cond, values))
    for t in re.finditer(r"^tag (\S+) \((.*)\) error " + num + " mm reads", text, re.M):
        tags.append((m.group(1), int(m.group(2)), cond, t.group(1), t.group(2), float(t.group(3))))

def rank(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, int(q * (len(v) - 1) + 0.5))]

names = [f[0] for f in figures] + ["backward / forward ATE"]
lines = [f"# Generalisation: {split} split, noise {noise}", "",
         f"{len({r[0] for r in rows})} generated worlds x noise seeds 1-3, `slamr closure --world --drive --noise {noise}`"
         f" ({len(rows)} runs; {len(missing)} without figures).", "",
         "| figure | condition | runs | median | 95th percentile | worst |", "|---|---|---|---|---|---|"]
tsv = ["metric\tcondition\tvalue"]
for name in names:
    for cond in ("tags", "no tags"):
        v = [r[3][name] for r in rows if r[2] == cond]
        if not v:
            continue
        lines.append(f"| {name} | {cond} | {len(v)} | {rank(v, .5):.2f} | {rank(v, .95):.2f} | {max(v):.2f} |")
        tsv += [f"{name}\t{cond}\t{x}" for x in v]
tv = [t[5] for t in tags if t[2] == "tags"]
if tv:
    lines.append(f"| tag error (mm), every read tag | tags | {len(tv)} | {rank(tv, .5):.1f} | {rank(tv, .95):.1f} | {max(tv):.1f} |")
    tsv += [f"tag error (mm)\ttags\t{x}" for x in tv]
closure = [r[3]["cycle closure (mm)"] for r in rows if r[2] == "tags"]
ratio = [r[3]["backward / forward ATE"] for r in rows if r[2] == "tags"]
lines += ["", "Issue 15's targets on these runs (with tags):"]
if closure:
    lines.append(f"- cycle closure < 50 mm in {100 * sum(c < 50 for c in closure) / len(closure):.0f} % of runs "
                 f"(target >= 95 %), median {rank(closure, .5):.1f} mm (target < 15 mm)")
if ratio:
    lines.append(f"- backward ATE <= 1.5 x forward in {sum(r <= 1.5 for r in ratio)} of {len(ratio)} runs (target: all)")
if tv:
    lines.append(f"- tags within 50 mm: {100 * sum(t <= 50 for t in tv) / len(tv):.0f} % (target >= 95 %), "
                 f"beyond 100 mm: {sum(t > 100 for t in tv)} (target: none)")
lines += ["", "Worst runs by cycle closure (with tags):", "", "| world | noise seed | closure (mm) | fwd ATE | bwd ATE |",
          "|---|---|---|---|---|"]
for w, n, c, v in sorted((r for r in rows if r[2] == "tags"), key=lambda r: -r[3]["cycle closure (mm)"])[:5]:
    lines.append(f"| {w} | {n} | {v['cycle closure (mm)']:.1f} | {v['forward ATE mean (mm)']:.1f} | "
                 f"{v['backward ATE mean (mm)']:.1f} |")
if missing:
    lines += ["", "Runs without figures (see their .txt): " + ", ".join(missing)]
(out / "generalisation.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
(out / "results.tsv").write_text("\n".join(tsv) + "\n", encoding="utf-8")
with open(out / "runs.tsv", "w", encoding="utf-8") as f:
    f.write("world\tnoise_seed\tcondition\t" + "\t".join(names) + "\n")
    for w, n, c, v in rows:
        f.write(f"{w}\t{n}\t{c}\t" + "\t".join(f"{v[k]:.3f}" for k in names) + "\n")
with open(out / "tags.tsv", "w", encoding="utf-8") as f:
    f.write("world\tnoise_seed\tcondition\ttag\tlabel\terror_mm\n")
    for t in tags:
        f.write("\t".join(str(x) for x in t) + "\n")
print("\n".join(lines))
PY
if [ -x "$plot" ]; then
  "$plot" "$out/results.tsv" "$out/generalisation.png" && echo "plot: $out/generalisation.png"
else
  echo "no $plot: ninja -C $build distribution_plot for the PNG" >&2
fi
