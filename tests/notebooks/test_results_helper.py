#!/usr/bin/env python3
"""The checks of python/bubblebed_results.py, the notebooks' helper.

Its unit tables against what the code writes: a short run of a small bed
made here (every column of diagnostics.csv, bubbles.csv and the analysis
has its unit; every case key's unit is that of `bubblebed case
--reference`), and the summaries in docs/exercises/sweeps/ (each figure's
unit is the one summary.md's heading gives). Its figures against numbers
worked by hand. Its errors: a missing file is named, with what makes it.

  test_results_helper.py --app BUILD/app/bubblebed --source PROJECT_ROOT
"""
import argparse
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import unittest
from unittest import mock

o = None   # the command line
br = None  # the module under test


def bubblebed(*args):
    return subprocess.run([str(o.app), *map(str, args)], check=True, capture_output=True, text=True).stdout


def write_run(path, diagnostics=None, bubbles=None, case_text=None):
    """A run directory by hand: the default case, and the given files."""
    path.mkdir(parents=True)
    (path / "case.toml").write_text(case_text or bubblebed("case"))
    for name, text in (("diagnostics.csv", diagnostics), ("bubbles.csv", bubbles)):
        if text is not None:
            (path / name).write_text(text)
    return br.read_run(path)


class UnitsOfWhatTheCodeWrites(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = pathlib.Path(tempfile.mkdtemp(prefix="results_helper_"))
        run_dir = cls.work / "run"
        bubblebed("run", "--domain_width", "0.02", "--particle_count", "100", "--grid_nx", "4",
                  "--end_time", "0.05", "--threads", "1", "--output_interval", "0",
                  "--frame_interval", "0", "--run_dir", run_dir, "--pack_file", cls.work / "packed.bbck")
        bubblebed("analyze", run_dir)
        cls.made = br.read_run(run_dir)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work)

    def assert_every_column_has_a_unit(self, frame, but=()):
        missing = [c for c in frame.columns if c not in br.units(frame) and c not in but]
        self.assertEqual(missing, [], f"{frame.attrs.get('source')}: columns without a unit")

    def test_diagnostics_and_bubbles(self):
        self.assert_every_column_has_a_unit(self.made.diagnostics)
        self.assertEqual(br.units(self.made.diagnostics)["pressure_45mm_Pa"], "Pa")
        self.assertEqual(br.units(self.made.diagnostics)["gas_flux_bubble_45mm_m_s"], "m/s")
        self.assert_every_column_has_a_unit(self.made.bubbles)

    def test_analysis(self):
        for name in ("analysis", "analysis_steady"):
            frame = getattr(self.made, name)
            self.assert_every_column_has_a_unit(frame, but=["value"])  # its row's `unit`
            self.assertIn("unit", frame.columns)
        self.assert_every_column_has_a_unit(self.made.analysis_spectra, but=["power"])
        self.assert_every_column_has_a_unit(self.made.analysis_bubble_sizes)
        self.assert_every_column_has_a_unit(self.made.analysis_bubble_rises)

    def test_case_units_are_the_reference(self):
        reference = {}
        for line in bubblebed("case", "--reference").splitlines():
            cells = [c.strip() for c in line.split("|")]
            if len(cells) > 4 and cells[1].startswith("`"):
                reference[cells[1].strip("`")] = cells[3]
        self.assertGreater(len(reference), 50)
        self.assertEqual(self.made.case_units, reference)
        self.assertEqual(self.made.case["particle_count"], 100)
        self.assertEqual(self.made.case["coupling"], "decoupled")


class SummariesOfTheExercises(unittest.TestCase):
    """docs/exercises/sweeps/: what `bubblebed summarize` wrote for the exercises."""

    def test_units_are_those_of_summary_md(self):
        sweeps = sorted(p.parent for p in (o.source / "docs/exercises/sweeps").glob("*/summary.csv"))
        self.assertTrue(sweeps, "no summary.csv under docs/exercises/sweeps")
        for path in sweeps:
            sweep = br.read_sweep(path)
            heading = (path / "summary.md").read_text().splitlines()[0].strip("| ").split(" | ")
            said = {}
            for column, words in zip(sweep.summary.columns[len(sweep.keys) + 1:], heading[len(sweep.keys) + 1:]):
                said[column] = re.search(r"\[([^\]]+)\]$", words).group(1)
            self.assertEqual(said, {c: br.SUMMARY_UNITS[c] for c in said}, path)
            self.assertEqual(list(sweep.summary.columns[len(sweep.keys):]), list(br.SUMMARY_UNITS), path)
            self.assertEqual(list(sweep.summary.index), sweep.names)

    def test_run_for_finds_a_point(self):
        sweep = br.read_sweep(o.source / "docs/exercises/sweeps/onset")
        with self.assertRaisesRegex(br.MissingResult, r"no run in .*inlet_velocity_0\.8"):
            sweep.run_for(inlet_velocity=0.8)
        with self.assertRaisesRegex(br.ResultsError, "no point .* has inlet_velocity = 0.85"):
            sweep.run_for(inlet_velocity=0.85)
        with self.assertRaisesRegex(br.ResultsError, "sweeps inlet_velocity, not coupling"):
            sweep.require("coupling")


class Figures(unittest.TestCase):
    """The figures of the helper against numbers worked by hand."""

    def setUp(self):
        self.work = pathlib.Path(tempfile.mkdtemp(prefix="results_helper_"))

    def tearDown(self):
        shutil.rmtree(self.work)

    def test_buoyant_weight_of_the_paper_bed(self):
        run = write_run(self.work / "run")
        # docs/exercises/1_onset_of_bubbling.md: N m g (1 - rho_g/rho_p) / (W d_p)
        self.assertAlmostEqual(br.buoyant_weight_per_area(run.case), 638.5, delta=0.05)

    def test_census_and_figures(self):
        # censuses at 0, 0.01, 0.02 s (bubble_min_cells = 4): a large bubble 1
        # erupts at 0.02; a small one, 2, erupts too but never counts; 3 appears at 0.01
        bubbles = "\n".join([
            ",".join(br.BUBBLES_UNITS),
            "0,1,present,6,0.04,0.05,1e-4,0.01128,0.04,0.06",
            "0,2,present,2,0.04,0.02,3e-5,0.00618,0.01,0.03",
            "0.01,1,present,8,0.04,0.07,2e-4,0.01596,0.06,0.09",
            "0.01,3,present,5,0.02,0.03,1e-4,0.01128,0.02,0.04",
            "0.02,3,present,5,0.02,0.04,1e-4,0.01128,0.03,0.05",
            "0.02,1,erupted,8,0.04,0.07,2e-4,0.01596,0.06,0.09",
            "0.02,2,erupted,2,0.04,0.02,3e-5,0.00618,0.01,0.03",
        ]) + "\n"
        weight = 638.5
        diagnostics = "t_s,bed_height_p99_m,bed_pressure_drop_Pa,imbalance_y_N,particle_drag_y_N\n" + "".join(
            f"{t:.3f},{0.1 + 0.01 * (t > 0.01)},{weight * (0.5 if t < 0.01 else 1.0)},1,4\n"
            for t in (0.0, 0.005, 0.01, 0.015, 0.02))
        run = write_run(self.work / "run", diagnostics, bubbles)
        census = br.bubble_census(run)
        self.assertEqual(list(census["bubbles"]), [1, 2, 1])
        self.assertEqual(list(census["eruptions"]), [0, 0, 1])
        self.assertAlmostEqual(census["diameter_m"].iloc[1], (0.01596 + 0.01128) / 2)
        with self.assertWarnsRegex(UserWarning, "second half"):
            f = br.run_figures(run, start=br.STEADY_START)  # the run ends before it: from 0.01 s
        self.assertAlmostEqual(f["pressure_drop_over_weight"], 1.0, delta=1e-4)
        self.assertAlmostEqual(f["imbalance_over_drag"], 0.25)
        self.assertAlmostEqual(f["bed_height_range_m"], 0.01)
        self.assertAlmostEqual(f["bubbles_per_census"], 1.5)
        self.assertAlmostEqual(f["bubble_eruptions_per_s"], 1 / 0.02)
        self.assertAlmostEqual(f["bubble_diameter_m"], (0.01596 + 0.01128 * 2) / 3)
        self.assertAlmostEqual(br.run_figures(run, 0.0, 0.01)["pressure_drop_over_weight"], 0.5, delta=1e-4)

    def test_units_in_labels(self):
        run = write_run(self.work / "run", "t_s,bed_height_p99_m\n0,0.1\n")
        self.assertEqual(br.label(run.diagnostics, "bed_height_p99_m"), "bed_height_p99_m [m]")
        self.assertEqual(list(br.with_units(run.diagnostics).columns), ["t_s [s]", "bed_height_p99_m [m]"])


class Errors(unittest.TestCase):
    """A missing file is named, with the command that makes it."""

    def setUp(self):
        self.work = pathlib.Path(tempfile.mkdtemp(prefix="results_helper_"))

    def tearDown(self):
        shutil.rmtree(self.work)

    def test_run(self):
        with self.assertRaisesRegex(br.MissingResult, "no run directory .*nowhere: `bubblebed run --run_dir"):
            br.read_run(self.work / "nowhere")
        (self.work / "empty").mkdir()
        with self.assertRaisesRegex(br.MissingResult, "no case.toml in .*empty: not a run directory"):
            br.read_run(self.work / "empty")
        run = write_run(self.work / "run", diagnostics="")
        with self.assertRaisesRegex(br.ResultsError, "diagnostics.csv is empty"):
            run.diagnostics
        with self.assertRaisesRegex(br.MissingResult, "no bubbles.csv in .*run: .*bubble_interval"):
            run.bubbles
        with self.assertRaisesRegex(br.MissingResult, re.escape(f"no analysis_steady.csv in {run.path}: "
                                                                f"run `bubblebed analyze {run.path}` first")):
            run.analysis_steady
        self.assertIsNone(run.outcome)

    def test_sweep(self):
        with self.assertRaisesRegex(br.MissingResult, "no points.csv in .*: not a sweep directory .*bubblebed sweep"):
            br.read_sweep(self.work)
        (self.work / "points.csv").write_text("name,inlet_velocity\ninlet_velocity_0.5,0.5\n")
        sweep = br.read_sweep(self.work)
        self.assertEqual(sweep.keys, ["inlet_velocity"])
        with self.assertRaisesRegex(br.MissingResult, re.escape(f"no summary.csv in {self.work}: "
                                                                f"run `bubblebed summarize {self.work}` first")):
            sweep.summary
        with self.assertRaisesRegex(br.MissingResult, "no run in .*inlet_velocity_0.5: the point has not run"):
            sweep.run("inlet_velocity_0.5")

    def test_sweep_from_environment(self):
        with mock.patch.dict(os.environ, {"BUBBLEBED_SWEEP": str(self.work / "missing")}):
            with self.assertRaises(br.MissingResult) as said:
                br.sweep_from_environment("out/exercises/onset", "bubblebed sweep cases/exercises/onset.toml")
        for part in (str(self.work / "missing"), "BUBBLEBED_SWEEP=", "bubblebed sweep cases/exercises/onset.toml"):
            self.assertIn(part, str(said.exception))
        with mock.patch.dict(os.environ):
            os.environ.pop("BUBBLEBED_SWEEP", None)
            with self.assertRaisesRegex(br.MissingResult, "the default; BUBBLEBED_SWEEP is not set"):
                br.sweep_from_environment("no/such/sweep", "make it", root=self.work)


def main():
    global o, br
    parser = argparse.ArgumentParser()
    parser.add_argument("--app", required=True, type=pathlib.Path)
    parser.add_argument("--source", required=True, type=pathlib.Path)
    o, rest = parser.parse_known_args()
    o.source = o.source.resolve()
    sys.path.insert(0, str(o.source / "python"))
    sys.dont_write_bytecode = True  # keeps python/ free of __pycache__
    import bubblebed_results
    br = bubblebed_results
    unittest.main(argv=[sys.argv[0], *rest], verbosity=2)


if __name__ == "__main__":
    main()
