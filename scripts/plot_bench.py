#!/usr/bin/python3
"""Plots of a bench folder made by oto_bench (which calls this at the end of a
bench, merge or report), into DIR/plots/, per world:
  <world>_progress.png      explored volume and coverage over time per method:
                            mean across trials with the min-max band (metrics.csv)
  <world>_time_distance.png exploration time and movement distance per method,
                            average with min-max bars, beside the paper's
                            averages where it has them (as its Fig. 4(a-c))
  <world>_runtime.png       frontier-update and planning-cycle time over time
                            per method (as its Fig. 4(d); planner_cycles.csv)
  <world>_methods.png       each method's off-screen render (trajectory.png, the
                            oblique view on multi-level worlds) side by side, of
                            its lowest seed in the table (as the paper's Fig. 6)
Uses the trials the report used (DIR/trials.csv, in_table = 1); --oracle-from
names the folder of oracle trials the report took from another bench.
  /usr/bin/python3 scripts/plot_bench.py --out DIR [--paper results/paper_table2.csv] [--oracle-from DIR]
Exit code 3 if matplotlib is not installed (apt-get install python3-matplotlib)."""
import argparse
import csv
import pathlib
import sys

plt = np = None  # imported in main(), after the arguments (--help needs no matplotlib)


def import_plotting():
    global plt, np
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError as e:
        print(f"plot_bench.py: {e} (apt-get install python3-matplotlib)", file=sys.stderr)
        sys.exit(3)

PAPER_ORDER = {"maze": 0, "indoor": 1, "garage": 2}


def world_key(w):
    return (PAPER_ORDER.get(w, len(PAPER_ORDER)), w)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def column(rows, name):
    return np.array([float(r[name]) for r in rows]) if rows else np.zeros(0)


def trials_by_world(out, oracle_from=None):
    """{world: {method: [(trials.csv row, trial dir), ...]}} in the report's order."""
    worlds = {}
    for r in read_csv(out / "trials.csv"):
        if r["in_table"] != "1":
            continue
        d = out / r["world"] / r["method"] / f"seed-{r['seed']}"
        if not d.exists() and oracle_from and r["method"] == "oracle":
            d = oracle_from / r["world"] / r["method"] / f"seed-{r['seed']}"
        worlds.setdefault(r["world"], {}).setdefault(r["method"], []).append((r, d))
    return {w: dict(sorted(m.items())) for w, m in sorted(worlds.items(), key=lambda kv: world_key(kv[0]))}


def colors(methods):
    cycle = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    return {m: cycle[i % len(cycle)] for i, m in enumerate(methods)}


def band(ax, t, series, color, label):
    """Mean across trials with the min-max band; a trial holds its last value after it ends."""
    ys = np.array([np.interp(t, st, sy) for st, sy in series])
    ax.fill_between(t, ys.min(axis=0), ys.max(axis=0), color=color, alpha=0.2, linewidth=0)
    ax.plot(t, ys.mean(axis=0), color=color, label=f"{label} (n={len(series)})")


def plot_progress(world, methods, plots):
    fig, (av, ac) = plt.subplots(1, 2, figsize=(11, 4))
    col = colors(methods)
    data = {}
    for m, trials in methods.items():
        series = []
        for _, d in trials:
            rows = read_csv(d / "metrics.csv") if (d / "metrics.csv").exists() else []
            if rows:
                series.append((column(rows, "time_s"), column(rows, "explored_volume_m3"), column(rows, "coverage")))
        if series:
            data[m] = series
    if not data:
        plt.close(fig)
        return
    t_end = max(s[0][-1] for series in data.values() for s in series)
    t = np.linspace(0.0, t_end, 600)
    for m, series in data.items():
        band(av, t, [(s[0], s[1]) for s in series], col[m], m)
        band(ac, t, [(s[0], s[2]) for s in series], col[m], m)
    av.set(title=f"{world}: explored volume", xlabel="time (s)", ylabel="explored volume (m³)")
    ac.set(title=f"{world}: coverage", xlabel="time (s)", ylabel="coverage of the observable surface", ylim=(0, 1.02))
    for ax in (av, ac):
        ax.grid(alpha=0.3)
        ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(plots / f"{world}_progress.png", dpi=110)
    plt.close(fig)


def paper_value(cell):
    """(value, at_least) of a paper cell: '242.8', '>1500' or '-'."""
    if not cell or cell == "-":
        return None, False
    return (float(cell[1:]), True) if cell.startswith(">") else (float(cell), False)


def plot_time_distance(world, methods, paper, plots):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    names = list(methods)
    x = np.arange(len(names))
    has_paper = any((world, m) in paper for m in names)
    width = 0.38 if has_paper else 0.6
    for ax, field, pfield, label in ((axes[0], "exploration_time_s", "time_avg_s", "exploration time (s)"),
                                     (axes[1], "distance_m", "distance_avg_m", "movement distance (m)")):
        vals = [column([r for r, _ in methods[m]], field) for m in names]
        avg = np.array([v.mean() for v in vals])
        err = np.array([[a - v.min() for a, v in zip(avg, vals)], [v.max() - a for a, v in zip(avg, vals)]])
        capped = [any(r["status"] == "time_cap" for r, _ in methods[m]) for m in names]
        off = -width / 2 if has_paper else 0.0
        bars = ax.bar(x + off, avg, width, yerr=err, capsize=4, label="ours (avg, min–max)")
        for b, c, v in zip(bars, capped, vals):
            if c:
                ax.annotate(">cap", (b.get_x() + b.get_width() / 2, v.max()), xytext=(0, 3),
                            textcoords="offset points", ha="center", va="bottom")
        if has_paper:
            pv = [paper_value(paper[(world, m)][pfield]) if (world, m) in paper else (None, False) for m in names]
            heights = [v if v is not None else 0.0 for v, _ in pv]
            pb = ax.bar(x + width / 2, heights, width, hatch="//", fill=False, label="paper Table II (avg)")
            for b, (v, at_least) in zip(pb, pv):
                if v is not None and at_least:
                    ax.annotate(">", (b.get_x() + b.get_width() / 2, b.get_height()), ha="center", va="bottom")
        ax.set_xticks(x, names)
        ax.set(title=f"{world}: {label.split(' (')[0]}", ylabel=label)
        ax.grid(axis="y", alpha=0.3)
        ax.legend(loc="best")
    fig.tight_layout()
    fig.savefig(plots / f"{world}_time_distance.png", dpi=110)
    plt.close(fig)


def plot_runtime(world, methods, plots):
    data = {}
    for m, trials in methods.items():
        cycles = [read_csv(d / "planner_cycles.csv") for _, d in trials if (d / "planner_cycles.csv").exists()]
        cycles = [c for c in cycles if c]
        if cycles:
            data[m] = cycles
    if not data:
        return
    fig, (af, ap) = plt.subplots(1, 2, figsize=(11, 4))
    col = colors(methods)
    t_end = max(column(c, "t_s")[-1] for cycles in data.values() for c in cycles)
    edges = np.linspace(0.0, t_end + 1.0, 81)
    mid = 0.5 * (edges[:-1] + edges[1:])
    for m, cycles in data.items():
        for ax, name in ((af, "frontier_update_ms"), (ap, "total_ms")):
            # Each method reports its own statistics: plot the ones it has.
            rows = [[r for r in c if r.get(name)] for c in cycles]
            rows = [c for c in rows if c]
            if not rows:
                continue
            t = np.concatenate([column(c, "t_s") for c in rows])
            v = np.concatenate([column(c, name) for c in rows])
            idx = np.digitize(t, edges) - 1
            mean = np.array([v[idx == i].mean() if np.any(idx == i) else np.nan for i in range(len(mid))])
            ax.plot(mid, mean, color=col[m], label=f"{m} (median {np.median(v):.2f} ms)")
    af.set(title=f"{world}: frontier update", xlabel="time (s)", ylabel="ms per cycle (mean over trials)")
    ap.set(title=f"{world}: planning cycle", xlabel="time (s)", ylabel="ms per cycle (mean over trials)")
    for ax in (af, ap):
        ax.set_yscale("log")
        ax.grid(alpha=0.3)
        ax.legend(loc="best")
    fig.tight_layout()
    fig.savefig(plots / f"{world}_runtime.png", dpi=110)
    plt.close(fig)


def plot_renders(world, methods, plots):
    panels = []
    for m, trials in methods.items():
        for r, d in sorted(trials, key=lambda t: int(t[0]["seed"])):
            png = next((d / n for n in ("trajectory_oblique.png", "trajectory.png") if (d / n).exists()), None)
            if png:
                panels.append((m, r, plt.imread(png)))
                break
    if not panels:
        return
    order = {m: i for i, m in enumerate(("oto", "tare", "gbp", "nbvp", "oracle"))}
    panels.sort(key=lambda p: (order.get(p[0], len(order)), p[0]))
    h, w = panels[0][2].shape[:2]
    cols = 2 if len(panels) == 4 else min(len(panels), 3)
    rows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(6.0 * cols, 6.0 * h / w * rows + 0.5 * rows), squeeze=False)
    for ax in axes.flat:
        ax.axis("off")
    for ax, (m, r, img) in zip(axes.flat, panels):
        ax.imshow(img)
        ax.set_title(f"{m}, seed {r['seed']}: {float(r['exploration_time_s']):.0f} s, "
                     f"{float(r['distance_m']):.0f} m, coverage {float(r['coverage']):.3f} ({r['status']})", fontsize=10)
    fig.tight_layout()
    fig.savefig(plots / f"{world}_methods.png", dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, type=pathlib.Path)
    ap.add_argument("--paper", type=pathlib.Path)
    ap.add_argument("--oracle-from", type=pathlib.Path)
    args = ap.parse_args()
    import_plotting()
    if not (args.out / "trials.csv").exists():
        sys.exit(f"plot_bench.py: {args.out}/trials.csv not found (run oto_bench report first)")
    paper = {}
    if args.paper and args.paper.exists():
        paper = {(r["world"], r["method"]): r for r in read_csv(args.paper)}
    plots = args.out / "plots"
    plots.mkdir(exist_ok=True)
    for world, methods in trials_by_world(args.out, args.oracle_from).items():
        plot_progress(world, methods, plots)
        plot_time_distance(world, methods, paper, plots)
        plot_runtime(world, methods, plots)
        plot_renders(world, methods, plots)


if __name__ == "__main__":
    main()
