#!/usr/bin/env python3
"""Writes Tests/Accuracy/RESULTS.md from the measured JSON files: the time-against-error
benchmark (Results/<device>/accuracy.json), the skip benchmark and the Vulkan benchmark
(Tests/Benchmarks/Results/). Every figure in it comes from those files; each table names the
device that produced it."""
import glob
import json
import os
import statistics
import subprocess
import sys
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
BENCH = os.path.join(REPO, "Tests", "Benchmarks", "Results")


def load(path):
    with open(path) as f:
        return json.load(f)


def accuracy_section(path, lines):
    data = load(path)
    rel = os.path.relpath(os.path.dirname(path), HERE)
    lines.append("### %s, %dx%d, %d rays per pixel of ground truth\n" %
                 (data["device"], data["width"], data["height"], data["rays_per_pixel"]))
    device = os.path.join(os.path.dirname(path), "device.txt")
    if os.path.exists(device):
        with open(device) as f:
            lines.append("Device: %s.\n" % f.read().strip())
    plot = os.path.join(os.path.dirname(path), "time_vs_error.png")
    subprocess.run([sys.executable, os.path.join(HERE, "plot_time_vs_error.py"), path,
                    "--out", plot], check=True, stdout=subprocess.DEVNULL)
    lines.append("![time against error](%s/time_vs_error.png)\n" % rel)
    by_config = defaultdict(list)
    for r in data["rows"]:
        by_config[r["config"]].append(r)
    lines.append("| configuration | GPU ms (median of views) | RMSE vs ground truth | PSNR vs "
                 "ground truth | mean abs | max abs | RMSE vs converged |")
    lines.append("|---|---|---|---|---|---|---|")
    for config, rs in sorted(by_config.items(), key=lambda kv: statistics.median(
            r["gpu_ms"] for r in kv[1])):
        gt = [r["vs_ground_truth"] for r in rs]
        lines.append("| %s | %.4f | %.4f | %.1f dB | %.4f | %.3f | %.4f |" % (
            config, statistics.median(r["gpu_ms"] for r in rs),
            statistics.mean(g["rmse"] for g in gt), statistics.mean(g["psnr"] for g in gt),
            statistics.mean(g["mean_abs"] for g in gt), max(g["max_abs"] for g in gt),
            statistics.mean(r["vs_converged"]["rmse"] for r in rs)))
    lines.append("")
    lines.append("Per view, the default configuration (StepCount 4, blur 4, FP16) and the "
                 "converged estimator against ground truth:\n")
    lines.append("| scene | camera | radius | HBAO+ RMSE | converged RMSE | classic RMSE |")
    lines.append("|---|---|---|---|---|---|")
    views = defaultdict(dict)
    for r in data["rows"]:
        views[(r["scene"], r["camera"], r["radius"])][r["config"]] = r
    for (scene, camera, radius), configs in views.items():
        d = configs.get("steps4-blur4-FP16")
        c = configs.get("classic-hbao-steps4")
        if d is None:
            continue
        lines.append("| %s | %s | %.3g | %.4f | %.4f | %s |" % (
            scene.split("/")[-1], camera, radius, d["vs_ground_truth"]["rmse"],
            d["converged_vs_ground_truth"]["rmse"],
            "%.4f" % c["vs_ground_truth"]["rmse"] if c else "-"))
    lines.append("")
    maps = sorted(glob.glob(os.path.join(os.path.dirname(path), "*-error.png")))
    if maps:
        lines.append("Error heat maps (|AO - ground truth|, black 0 to yellow 0.25 and beyond):\n")
        for m in maps:
            lines.append("![%s](%s/%s)" % (os.path.basename(m), rel, os.path.basename(m)))
        lines.append("")


def skip_section(lines):
    for path in sorted(glob.glob(os.path.join(BENCH, "skip_benchmark_*.json"))):
        data = load(path)
        lines.append("### %s, %s\n" % (data["device"], data["size"]))
        lines.append("| sky | total ms | AO passes ms | total / covered | AO / covered |")
        lines.append("|---|---|---|---|---|")
        for s in data["sky_fraction"]:
            lines.append("| %.0f %% | %.4f | %.4f | %.3f | %.3f |" % (
                100 * s["sky"], s["total_ms"], s["ao_passes_ms"], s["total_ratio"],
                s["ao_ratio"]))
        lines.append("")
        lines.append("| feature | on ms | off ms | on / default | off / default |")
        lines.append("|---|---|---|---|---|")
        for f in data["features"]:
            lines.append("| %s | %.4f | %.4f | %.3f | %.3f |" % (
                f["feature"], f["on_ms"], f["off_ms"], f["on_over_default"],
                f["off_over_default"]))
        lines.append("")
        lines.append("Default measured first and last (noise between identical runs): %.4f and "
                     "%.4f ms. RenderAO CPU time per call in steady state: median %.2f us, p99 "
                     "%.2f us, %d allocations over %d calls.\n" % (
                         data["default_first_ms"], data["default_last_ms"],
                         data["render_ao_cpu"]["median_us"], data["render_ao_cpu"]["p99_us"],
                         data["render_ao_cpu"]["allocations"], data["render_ao_cpu"]["calls"]))


def main():
    lines = ["# HBAO+ results: fast and accurate, measured", "",
             "Generated by `Tests/Accuracy/make-results.sh` from the JSON files next to it and in "
             "`Tests/Benchmarks/Results/`; do not edit by hand. Each table names the GPU (or CPU "
             "driver) that produced it. Timings compare only within one table.", "",
             "## Run time against error", "",
             "Every configuration of StepCount 4/8, blur off/2/4, FP16/FP32 depth storage and one "
             "or two layers, and classic HBAO (full resolution, per-pixel random rotation, the "
             "same 8 directions x 4 steps), on five views (the courtyard's overview and figure "
             "cameras, assimp's 2CylinderEngine, two procedural scenes) at two radii each. Bias 0 "
             "and PowerExponent 1, normals rebuilt from depth. Errors are over covered pixels: "
             "against the ray-traced ground truth (Embree, cosine-weighted rays with HBAO+'s "
             "falloff, from the camera's own hits) and against the converged estimator (HBAO+'s "
             "estimator, 64 directions x 32 steps, full resolution, no jitter, on the same depth "
             "buffer). The ground truth error mixes sampling error with what any screen-space "
             "method misses (hidden and off-screen geometry); the converged-estimator error is "
             "the sampling error alone.", ""]
    for path in sorted(glob.glob(os.path.join(HERE, "Results", "*", "accuracy.json"))):
        accuracy_section(path, lines)
    tests = sorted(glob.glob(os.path.join(HERE, "Results", "*", "accuracy_tests.txt")))
    if tests:
        lines += ["## Halo and temporal stability", "",
                  "Printed by `hbao_accuracy_tests` (`Tests/Accuracy/HaloTests.cpp`, "
                  "`TemporalStabilityTests.cpp`, which say how each figure is defined). Halo: "
                  "dual layer's error against ground truth in the region where the courtyard's "
                  "figure hides occluders (target: 25 % lower than one layer). Flicker: the mean "
                  "temporal standard deviation of AO on static surface points over 64 frames of "
                  "sub-pixel camera motion (target: at least 2x lower than classic HBAO).", ""]
        for path in tests:
            lines.append("```")
            with open(path) as f:
                lines += [l.rstrip() for l in f if l.startswith(("halo", "flicker", "  mean"))]
            lines.append("```")
            lines.append("")
    stress = sorted(glob.glob(os.path.join(HERE, "Results", "*", "stress_tests.txt")))
    if stress:
        lines += ["## Numerical stability", "",
                  "The table `hbao_stress_tests` prints (`Tests/Stress/`): each case and its "
                  "measured worst error.", ""]
        for path in stress:
            lines.append("```")
            with open(path) as f:
                lines += [l.rstrip() for l in f]
            lines.append("```")
            lines.append("")
    lines += ["## Skip what a scene does not need", "",
              "The covered courtyard view with its top rows made sky; each optional feature on, "
              "and off with its other parameters set (a disabled feature must cost nothing).", ""]
    skip_section(lines)
    out = os.path.join(HERE, "RESULTS.md")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote", out)


if __name__ == "__main__":
    main()
