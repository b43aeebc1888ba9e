#!/usr/bin/env python3
"""Tables from a run series (scripts/run_series.sh): per world and variant,
time and distance mean/min/max, coverage, collisions, status counts and
planning medians; then each variant's distance and time relative to a
reference variant (default tare). --seeds A-B keeps seeds A..B only (the
seeds 1-5 of the OTO issue out of a 10-seed bench).
  scripts/summarize_runs.py OUT [--reference tare] [--seeds A-B]"""
import argparse
import json
import pathlib
import statistics
import sys


def load(out, seeds=None):
    runs = {}
    for f in sorted(pathlib.Path(out).glob("*/*/seed-*/summary.json")):
        world, variant = f.parts[-4], f.parts[-3]
        r = json.loads(f.read_text())
        if seeds and not seeds[0] <= r["seed"] <= seeds[1]:
            continue
        runs.setdefault(world, {}).setdefault(variant, []).append(r)
    return runs


def fmt(v, d=0):
    return f"{v:.{d}f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", metavar="OUT", help="a run series folder")
    ap.add_argument("--reference", default="tare", help="the variant the others are compared with")
    ap.add_argument("--seeds", metavar="A-B", help="only seeds A to B")
    args = ap.parse_args()
    ref, seeds = args.reference, None
    if args.seeds:
        try:
            seeds = tuple(int(x) for x in args.seeds.split("-"))
            assert len(seeds) == 2
        except (ValueError, AssertionError):
            sys.exit("summarize_runs.py: --seeds wants A-B, e.g. 1-5")
    runs = load(args.out, seeds)
    print("| world | variant | n | time s mean (min–max) | distance m mean (min–max) | coverage min | collisions | status | planner ms median | frontier update ms median | full detector ms median |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for world, variants in runs.items():
        for variant, rs in sorted(variants.items()):
            t = [r["exploration_time_s"] for r in rs]
            d = [r["distance_m"] for r in rs]
            status = {}
            for r in rs:
                status[r["status"]] = status.get(r["status"], 0) + 1
            full = [r["full_frontier_ms"]["median"] for r in rs if "full_frontier_ms" in r]
            upd = [r["frontier_update_ms"]["median"] for r in rs if "frontier_update_ms" in r]
            print(f"| {world} | {variant} | {len(rs)} | {fmt(statistics.mean(t))} ({fmt(min(t))}–{fmt(max(t))}) | "
                  f"{fmt(statistics.mean(d))} ({fmt(min(d))}–{fmt(max(d))}) | {min(r['coverage'] for r in rs):.3f} | "
                  f"{sum(r['collisions'] for r in rs)} | {' '.join(f'{k} {v}' for k, v in sorted(status.items()))} | "
                  f"{fmt(statistics.median(r['planner_ms']['median'] for r in rs), 1)} | "
                  f"{fmt(statistics.median(upd), 3) if upd else '–'} | "
                  f"{fmt(statistics.median(full), 3) if full else '–'} |")
    print()
    print(f"Relative to {ref}, over the seeds both ran to status complete with coverage >= 0.95")
    print("(mean of per-seed ratios; runs that missed are counted, not compared):")
    print()
    print("| world | variant | seeds compared | distance ratio | time ratio | missed (seed: status, coverage) |")
    print("|---|---|---|---|---|---|")
    for world, variants in runs.items():
        if ref not in variants:
            continue
        base = {r["seed"]: r for r in variants[ref]}
        for variant, rs in sorted(variants.items()):
            if variant == ref:
                continue
            ok = lambda r: r["status"] == "complete" and r["coverage"] >= 0.95
            pairs = [(r, base[r["seed"]]) for r in rs if r["seed"] in base and ok(r) and ok(base[r["seed"]])]
            missed = ", ".join(f"{r['seed']}: {r['status']}, {r['coverage']:.3f}" for r in rs if not ok(r))
            if pairs:
                dr = statistics.mean(a["distance_m"] / b["distance_m"] for a, b in pairs)
                tr = statistics.mean(a["exploration_time_s"] / b["exploration_time_s"] for a, b in pairs)
                print(f"| {world} | {variant} | {len(pairs)} | {dr:.3f} | {tr:.3f} | {missed or '–'} |")
            else:
                print(f"| {world} | {variant} | 0 | – | – | {missed or '–'} |")


if __name__ == "__main__":
    main()
