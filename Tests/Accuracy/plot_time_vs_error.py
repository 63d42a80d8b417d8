#!/usr/bin/env python3
"""Draws hbao_accuracy_benchmark's JSON: GPU time against error, one point per configuration
(the mean over the benchmark's views and radii), against the ray-traced ground truth and against
the converged estimator, with the frontier of HBAO+ and of classic HBAO (the lowest error within
each time budget). Debian's python3-matplotlib."""
import argparse
import json
import statistics
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def summarise(rows):
    by_config = defaultdict(list)
    for r in rows:
        by_config[r["config"]].append(r)
    out = {}
    for config, rs in by_config.items():
        out[config] = {
            "gpu_ms": statistics.median(r["gpu_ms"] for r in rs),
            "rmse_truth": statistics.mean(r["vs_ground_truth"]["rmse"] for r in rs),
            "rmse_converged": statistics.mean(r["vs_converged"]["rmse"] for r in rs),
        }
    return out


def frontiers(summary, key="rmse_truth"):
    """The two frontiers: at each time budget (every configuration's median time, in order), the
    lowest error of any HBAO+ configuration and of any classic HBAO one whose time is within it
    (None where none is). Rows of (budget ms, HBAO+ error or None, classic error or None)."""
    rows = []
    for budget in sorted({s["gpu_ms"] for s in summary.values()}):
        best = {True: None, False: None}
        for config, s in summary.items():
            classic = config.startswith("classic")
            if s["gpu_ms"] <= budget and (best[classic] is None or s[key] < best[classic]):
                best[classic] = s[key]
        rows.append((budget, best[False], best[True]))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("json", nargs="+", help="accuracy.json files (one per device)")
    parser.add_argument("--out", default="time_vs_error.png")
    args = parser.parse_args()
    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    markers = ["o", "s", "^", "D"]
    for i, path in enumerate(args.json):
        with open(path) as f:
            data = json.load(f)
        summary = summarise(data["rows"])
        label = "%s, %dx%d" % (data["device"], data["width"], data["height"])
        for ax, key, title in ((axes[0], "rmse_truth", "against ray-traced ground truth"),
                               (axes[1], "rmse_converged", "against the converged estimator")):
            for config, s in sorted(summary.items()):
                classic = config.startswith("classic")
                ax.scatter(s["gpu_ms"], s[key], marker="x" if classic else markers[i % 4],
                           color="red" if classic else "C%d" % i,
                           label=label if config == "steps4-blur4-FP16" else None)
                if config in ("steps4-blur4-FP16", "steps8-blur4-FP16", "steps4-bluroff-FP16",
                              "classic-hbao-steps4", "steps4-blur4-FP16-dual"):
                    ax.annotate(config, (s["gpu_ms"], s[key]), fontsize=7,
                                xytext=(4, 2), textcoords="offset points")
            # Each frontier as a step line: the lowest error within each time budget.
            rows = frontiers(summary, key)
            for column, colour, name in ((1, "C%d" % i, "HBAO+"), (2, "red", "classic HBAO")):
                points = [(r[0], r[column]) for r in rows if r[column] is not None]
                if points:
                    ax.step([p[0] for p in points], [p[1] for p in points], where="post",
                            color=colour, alpha=0.5, linewidth=1,
                            label="%s frontier" % name if ax is axes[0] and i == 0 else None)
            ax.set_xlabel("GPU time per frame, ms (median)")
            ax.set_ylabel("RMSE (mean over views and radii)")
            ax.set_title(title)
            ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("HBAO+ configurations and classic HBAO (red x): run time against error")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
