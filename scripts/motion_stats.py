#!/usr/bin/env python3
"""How the vehicle spent its exploration time, per world and method of a bench
folder (oto_bench --out DIR), from each trial's trajectory.csv (10 Hz):
driving, turning in place, standing; mean speed overall and while driving.
Medians over the trials (one row per world and method). Explains time
differences that distances do not (a planner that stops to turn, or whose
paths the follower drives slowly).
  scripts/motion_stats.py DIR [--seeds A-B]
A sample interval counts as driving when the base moved faster than
0.05 m/s, as turning in place when it did not and the heading turned faster
than 0.1 rad/s, else as standing. Only samples up to the trial's
exploration_time_s count. Distances here add up the 10 Hz steps, a little
more than the simulator's distance_m (which counts steps of >= 0.2 m)."""
import argparse
import csv
import json
import math
import pathlib
import statistics
import sys

DRIVE_MPS = 0.05
TURN_RPS = 0.1


def trial_stats(trajectory, end_s):
    drive = turn = stand = dist = 0.0
    prev = None
    with open(trajectory, newline="") as f:
        for row in csv.DictReader(f):
            t = float(row["t"])
            if t > end_s + 1e-9:
                break
            cur = (t, float(row["x"]), float(row["y"]), float(row["z"]), float(row["yaw"]))
            if prev is not None and cur[0] > prev[0]:
                dt = cur[0] - prev[0]
                step = math.dist(cur[1:4], prev[1:4])
                dyaw = abs(math.remainder(cur[4] - prev[4], 2 * math.pi))
                if step / dt > DRIVE_MPS:
                    drive += dt
                    dist += step
                elif dyaw / dt > TURN_RPS:
                    turn += dt
                else:
                    stand += dt
            prev = cur
    total = drive + turn + stand
    return {
        "time_s": total,
        "drive_s": drive,
        "turn_s": turn,
        "stand_s": stand,
        "speed_mps": dist / total if total > 0 else 0.0,
        "drive_speed_mps": dist / drive if drive > 0 else 0.0,
    }


def seed_range(text):
    try:
        a, b = (int(x) for x in text.split("-"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected A-B, e.g. 1-5, got '{text}'")
    return (a, b)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", type=pathlib.Path, metavar="DIR", help="a bench folder")
    ap.add_argument("--seeds", type=seed_range, metavar="A-B", help="only seeds A to B")
    args = ap.parse_args()
    out, seeds = args.out, args.seeds
    rows = {}
    for summary in sorted(out.glob("*/*/seed-*/summary.json")):
        trajectory = summary.with_name("trajectory.csv")
        if not trajectory.exists():
            continue
        s = json.loads(summary.read_text())
        if seeds and not seeds[0] <= s["seed"] <= seeds[1]:
            continue
        stats = trial_stats(trajectory, s["exploration_time_s"])
        rows.setdefault((s["world"], s["method"]), []).append(stats)
    if not rows:
        sys.exit(f"motion_stats.py: no trials with trajectory.csv under {out}")
    print("| world | method | trials | time s | driving s | turning in place s | standing s |"
          " speed m/s | speed while driving m/s |")
    print("|---|---|---|---|---|---|---|---|---|")
    for (world, method), trials in sorted(rows.items()):
        med = {k: statistics.median(t[k] for t in trials) for k in trials[0]}
        print(f"| {world} | {method} | {len(trials)} | {med['time_s']:.0f} | {med['drive_s']:.0f} |"
              f" {med['turn_s']:.0f} | {med['stand_s']:.0f} | {med['speed_mps']:.2f} | {med['drive_speed_mps']:.2f} |")


if __name__ == "__main__":
    main()
