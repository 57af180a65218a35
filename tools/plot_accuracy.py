#!/usr/bin/env python3
"""Draws the error-against-time front of `plumbago bench --json` (docs/accuracy.md).

    python3 tools/plot_accuracy.py docs/bench-pocl-2core.json -o docs/images/accuracy.png

One panel per workload: each accuracy mode's speed-up over exact on that workload (x, log) against
its blurred mean intensity error (y, log; sigma = 3 cells, what the eye integrates), exact and the
host reference marked apart. Needs matplotlib (pip install matplotlib)."""
import argparse
import json
import math
import sys


def rows_by_workload(results):
    out = {}
    for r in results.get("rows", []):
        out.setdefault(r["workload"], []).append(r)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json", help="the bench's JSON (plumbago bench --json)")
    ap.add_argument("-o", "--output", required=True, help="the image to write (.png, .svg, .pdf)")
    args = ap.parse_args(argv)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib import ticker
    except ImportError:
        sys.exit("plot_accuracy: needs matplotlib (pip install matplotlib)")
    with open(args.json) as f:
        results = json.load(f)
    groups = rows_by_workload(results)
    if not groups:
        sys.exit(f"plot_accuracy: {args.json} holds no rows")
    cols = min(3, len(groups))
    nrows = math.ceil(len(groups) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.4 * nrows), squeeze=False)
    floor = 1e-5  # errors of 0 (exact itself) drawn on the axis' floor
    for ax, (workload, rows) in zip(axes.flat, groups.items()):
        exact = next((r for r in rows if r["mode"] == "exact" and r.get("device") != "reference"), None)
        if exact is None or not exact["seconds"] > 0:
            ax.set_title(f"{workload} (no exact run)")
            continue
        for r in rows:
            speed = exact["seconds"] / r["seconds"] if r["seconds"] > 0 else float("nan")
            err = max(r["blurred_error_mean"], floor)
            ref = r["mode"] == "exact" and r is not exact
            label = "reference" if ref else ("exact (error 0)" if r is exact else r["mode"])
            ax.scatter([speed], [err], marker="s" if ref else ("*" if r is exact else "o"),
                       s=60 if r is exact else 36, color="0.5" if ref else None, zorder=3)
            ax.annotate(label, (speed, err), textcoords="offset points", xytext=(5, 4), fontsize=8)
        sparse = sorted((r for r in rows if r["mode"].startswith("sparse") or r is exact),
                        key=lambda r: r["seconds"], reverse=True)
        ax.plot([exact["seconds"] / r["seconds"] for r in sparse],
                [max(r["blurred_error_mean"], floor) for r in sparse], color="0.7", lw=1, zorder=1)
        ax.set_xscale("log")
        ax.set_yscale("log")
        # speed-ups as plain numbers at a few round values; no labels on the minor ticks
        ax.xaxis.set_major_locator(ticker.FixedLocator([0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50]))
        ax.xaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}\u00d7"))
        ax.xaxis.set_minor_formatter(ticker.NullFormatter())
        ax.set_title(workload, fontsize=10)
        ax.set_xlabel("speed-up over exact")
        ax.set_ylabel("blurred mean error")
        ax.grid(True, which="both", lw=0.3, color="0.85")
    for ax in list(axes.flat)[len(groups):]:
        ax.axis("off")
    dev = results.get("device", "")
    fig.suptitle(f"accuracy modes: error against time ({dev})" if dev else "accuracy modes: error against time",
                 fontsize=11)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(f"plot_accuracy: wrote {args.output}")


if __name__ == "__main__":
    main()
