#!/usr/bin/env python3
"""Writes Tests/Accuracy/RESULTS.md from the measured JSON files: the time-against-error
benchmark (Results/<device>/accuracy.json), the calibration (Results/<device>/calibration.json),
the skip benchmark and the Vulkan benchmark
(Tests/Benchmarks/Results/). Every figure in it comes from those files; each table names the
device that produced it."""
import glob
import json
import os
import statistics
import subprocess
import sys
from collections import defaultdict

from plot_time_vs_error import frontiers, summarise

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
BENCH = os.path.join(REPO, "Tests", "Benchmarks", "Results")


def load(path):
    with open(path) as f:
        return json.load(f)


def frontier_section(data, lines):
    """At every time budget of the table, the lowest error against ground truth HBAO+ and classic
    HBAO reach within it (plot_time_vs_error.frontiers), and whether HBAO+'s is the lower."""
    rows = frontiers(summarise(data["rows"]))
    lines.append("The two frontiers: at each time budget (each configuration's median time), the "
                 "lowest RMSE against ground truth of any configuration within it. HBAO+ is to "
                 "be the lower at every budget; where classic HBAO has no configuration that "
                 "fast, HBAO+ is the only one.\n")
    lines.append("| budget, ms | HBAO+ best RMSE | classic HBAO best RMSE | HBAO+ lower |")
    lines.append("|---|---|---|---|")
    lower = 0
    for budget, hbao, classic in rows:
        if hbao is None:
            verdict = "no: no HBAO+ configuration this fast"
        elif classic is None:
            verdict = "yes (classic: none this fast)"
        else:
            verdict = "yes" if hbao < classic else "no"
        lower += verdict.startswith("yes")
        lines.append("| %.4f | %s | %s | %s |" % (
            budget, "-" if hbao is None else "%.4f" % hbao,
            "-" if classic is None else "%.4f" % classic, verdict))
    lines.append("")
    lines.append("HBAO+ is the lower at %d of %d budgets.\n" % (lower, len(rows)))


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
    frontier_section(data, lines)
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


def calibration_section(path, lines):
    data = load(path)
    lines.append("### %s, %dx%d, %d rays per pixel of ground truth, %d frames per row\n" %
                 (data["device"], data["width"], data["height"], data["rays_per_pixel"],
                  data["frames"]))
    lines.append("| preset | StepCount | blur | depths | Bias | SmallScaleAO | LargeScaleAO | "
                 "PowerExponent | fit's mean PSNR (original's) |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    for p in data["presets"]:
        lines.append("| %s | %d | %d | %s | %.2f | %.3f | %.3f | %.3f | %.2f dB (%.2f dB) |" %
                     (p["name"], p["step_count"], p["blur_radius"], p["depth_storage"], p["bias"],
                      p["small_scale_ao"], p["large_scale_ao"], p["power_exponent"],
                      p["model_mean_psnr"], p["model_mean_psnr_original"]))
    lines.append("")
    bounded = [p["name"] for p in data["presets"] if p["power_exponent"] >= 4.0 - 1e-9]
    if bounded:
        lines.append("PowerExponent ends at the top of its range (4) in %s: the fit would darken "
                     "the occluded parts further (more contrast) if the range let it.\n" %
                     ", ".join(bounded))
    groups = defaultdict(list)
    for r in data["rows"]:
        groups[(r["set"], r["preset"], r["look"])].append(r)
    order = [p["name"] for p in data["presets"]]
    means = {}
    for set_name, title in (("training", "Training views (the fit's own)"),
                            ("held-out", "Held-out scenes (never seen by the fit)")):
        views = sorted({(r["scene"], r["camera"], r["radius"]) for r in data["rows"]
                        if r["set"] == set_name})
        names = ", ".join("%s (%s) at %.3g" % (os.path.basename(s), cam, rad)
                          for s, cam, rad in views)
        lines.append("%s, %d views: %s. Means over the views; GPU time their median.\n" %
                     (title, len(views), names))
        lines.append("| preset | look | GPU ms | mean PSNR | RMSE | mean bias | mean AO |")
        lines.append("|---|---|---|---|---|---|---|")
        for preset in order:
            for look in ("original", "calibrated"):
                rows = groups.get((set_name, preset, look), [])
                if not rows:
                    continue
                ms = statistics.median(r["gpu_ms"] for r in rows)
                psnr = statistics.mean(r["psnr"] for r in rows)
                rmse = statistics.mean(r["rmse"] ** 2 for r in rows) ** 0.5
                bias = statistics.mean(r["mean_bias"] for r in rows)
                mean = statistics.mean(r["mean_ao"] for r in rows)
                means[(set_name, preset, look)] = mean
                name = "%s%s" % (preset, " (the defaults)" if (preset, look) ==
                                 ("Medium", "original") else "")
                lines.append("| %s | %s | %.3f | %.2f dB | %.4f | %+.4f | %.4f |" %
                             (name, look, ms, psnr, rmse, bias, mean))
        lines.append("")
    if ("training", "High", "calibrated") in means:
        high = means[("training", "High", "calibrated")]
        spread = max(abs(means[("training", p, "calibrated")] - high)
                     for p in order if ("training", p, "calibrated") in means)
        lines.append("Mean AO of the calibrated presets on the training views: %s; the largest "
                     "difference from High's is %.4f (the target: at most 0.005).\n" %
                     (", ".join("%s %.4f" % (p, means[("training", p, "calibrated")])
                                for p in order if ("training", p, "calibrated") in means),
                      spread))
    lines.append("Per held-out view, the defaults (Medium's cost with the original's look) "
                 "against calibrated Medium:\n")
    lines.append("| scene | radius | defaults PSNR | calibrated PSNR | defaults bias | "
                 "calibrated bias |")
    lines.append("|---|---|---|---|---|---|")
    for r in data["rows"]:
        if r["set"] != "held-out" or r["preset"] != "Medium" or r["look"] != "original":
            continue
        c = next(x for x in data["rows"] if x["set"] == "held-out" and x["preset"] == "Medium"
                 and x["look"] == "calibrated" and x["scene"] == r["scene"]
                 and x["radius"] == r["radius"])
        lines.append("| %s | %.3g | %.2f dB | %.2f dB | %+.4f | %+.4f |" %
                     (os.path.basename(r["scene"]), r["radius"], r["psnr"], c["psnr"],
                      r["mean_bias"], c["mean_bias"]))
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
    calibrations = sorted(glob.glob(os.path.join(HERE, "Results", "*", "calibration.json")))
    if calibrations:
        lines += ["## Calibrated quality presets", "",
                  "`hbao_calibrate` (`Tests/Accuracy/Calibrate.cpp`, which says how) fits Bias, "
                  "SmallScaleAO, LargeScaleAO and PowerExponent of each quality preset's "
                  "StepCount and blur to the ray-traced ground truth on the five views of the "
                  "time-against-error benchmark at two radii each (the highest mean PSNR, the "
                  "presets held to High's mean AO), and `Config/HBAOQualityPresets.ini` holds "
                  "the fitted values (a test checks it). Every preset then runs through the "
                  "plugin with the original's look (Bias 0.1, SmallScaleAO 1, LargeScaleAO 1, "
                  "PowerExponent 2: the defaults, and the `OriginalDefaults` preset) and with the fitted "
                  "one, on the training views and on models of Debian's assimp-testmodels the "
                  "fit never saw, converted from Collada and 3DS to glTF by "
                  "`convert-held-out.sh` when it runs; radii 2 % and 5 % of each model's "
                  "bounding-box diagonal, the automatic camera. Errors over covered pixels; "
                  "mean bias is the mean of AO minus ground truth.", ""]
        for path in calibrations:
            calibration_section(path, lines)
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
