#!/usr/bin/env python3
"""The time-against-error frontiers that RESULTS.md and its plots are drawn from
(plot_time_vs_error.frontiers, make_results.frontier_section), on small made-up benchmark rows
whose answers can be worked out by hand."""
import os
import re
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_results import frontier_section  # noqa: E402
from plot_time_vs_error import frontiers, summarise  # noqa: E402


def row(config, gpu_ms, rmse_truth, rmse_converged=0.01):
    return {"config": config, "gpu_ms": gpu_ms, "vs_ground_truth": {"rmse": rmse_truth},
            "vs_converged": {"rmse": rmse_converged}}


class Frontiers(unittest.TestCase):
    def test_each_budget_takes_the_lowest_error_within_it(self):
        summary = {
            "classic-hbao-steps4": {"gpu_ms": 1.0, "rmse_truth": 0.10},
            "steps4-bluroff-FP16": {"gpu_ms": 2.0, "rmse_truth": 0.09},
            "steps4-blur4-FP16": {"gpu_ms": 3.0, "rmse_truth": 0.07},
            # Slower and worse than the blur-4 one: it must not raise the frontier at 4 ms.
            "steps8-blur4-FP16": {"gpu_ms": 4.0, "rmse_truth": 0.08},
        }
        self.assertEqual(frontiers(summary), [
            (1.0, None, 0.10),
            (2.0, 0.09, 0.10),
            (3.0, 0.07, 0.10),
            (4.0, 0.07, 0.10),
        ])

    def test_a_budget_under_every_classic_time_has_no_classic_error(self):
        summary = {
            "steps4-bluroff-FP16": {"gpu_ms": 0.5, "rmse_truth": 0.09},
            "classic-hbao-steps4": {"gpu_ms": 0.7, "rmse_truth": 0.08},
        }
        self.assertEqual(frontiers(summary), [(0.5, 0.09, None), (0.7, 0.09, 0.08)])

    def test_the_other_error_is_chosen_by_key(self):
        summary = {
            "steps4-blur4-FP16": {"gpu_ms": 1.0, "rmse_truth": 0.09, "rmse_converged": 0.02},
            "classic-hbao-steps4": {"gpu_ms": 1.0, "rmse_truth": 0.10, "rmse_converged": 0.01},
        }
        self.assertEqual(frontiers(summary, "rmse_converged"), [(1.0, 0.02, 0.01)])

    def test_a_configuration_time_is_the_median_of_its_views(self):
        rows = [row("steps4-blur4-FP16", ms, 0.1) for ms in (3.0, 1.0, 2.0)]
        self.assertEqual(summarise(rows)["steps4-blur4-FP16"]["gpu_ms"], 2.0)


class FrontierSection(unittest.TestCase):
    def section(self, rows):
        lines = []
        frontier_section({"rows": rows}, lines)
        return lines

    def test_verdicts_and_the_count_of_budgets_where_hbao_plus_is_lower(self):
        lines = self.section([
            row("classic-hbao-steps4", 1.0, 0.10),
            row("steps4-bluroff-FP16", 2.0, 0.11),  # within 2 ms but worse than classic
            row("steps4-blur4-FP16", 3.0, 0.07),
        ])
        table = [line for line in lines if re.match(r"\| \d", line)]
        self.assertEqual(table, [
            "| 1.0000 | - | 0.1000 | no: no HBAO+ configuration this fast |",
            "| 2.0000 | 0.1100 | 0.1000 | no |",
            "| 3.0000 | 0.0700 | 0.1000 | yes |",
        ])
        self.assertIn("HBAO+ is the lower at 1 of 3 budgets.\n", lines)

    def test_a_budget_without_classic_counts_for_hbao_plus(self):
        lines = self.section([
            row("steps4-bluroff-FP16", 1.0, 0.09),
            row("classic-hbao-steps4", 2.0, 0.10),
        ])
        self.assertIn("| 1.0000 | 0.0900 | - | yes (classic: none this fast) |", lines)
        self.assertIn("HBAO+ is the lower at 2 of 2 budgets.\n", lines)


if __name__ == "__main__":
    unittest.main()
