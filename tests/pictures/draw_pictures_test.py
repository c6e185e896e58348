"""scripts/draw_pictures.py end to end: oasis_compare's files of a tiny survey drawn into every
picture (each a PNG of the expected size with more than one colour), a bench_tradeoff report
drawn, and bad input stopped with a message naming the file, line and column.

ctest runs it (tests/CMakeLists.txt) with OASIS_BIN_DIR (the programs), OASIS_SCRIPT (the
script) and OASIS_SCRATCH_DIR set."""

import json
import os
import shutil
import struct
import subprocess
import sys
import unittest

BIN_DIR = os.environ["OASIS_BIN_DIR"]
SCRIPT = os.environ["OASIS_SCRIPT"]
SCRATCH = os.environ["OASIS_SCRATCH_DIR"]
RUN_PICTURES = ["trajectory_top.png", "trajectory_time.png", "uncertainty.png", "saliency.png"]


def draw(*arguments):
    return subprocess.run([sys.executable, SCRIPT, *arguments], capture_output=True, text=True, timeout=300)


def png_size(path):
    """(width, height) from the PNG signature and IHDR chunk; fails on anything else."""
    with open(path, "rb") as f:
        header = f.read(24)
    assert header[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return struct.unpack(">II", header[16:24])


def distinct_colours(path):
    import matplotlib.image

    pixels = matplotlib.image.imread(path)
    return len({tuple(p) for p in pixels.reshape(-1, pixels.shape[-1])[::97]})


class DrawPicturesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = os.path.join(SCRATCH, "compare")
        shutil.rmtree(SCRATCH, ignore_errors=True)
        os.makedirs(SCRATCH)
        scenario = os.path.join(SCRATCH, "tiny.scenario")
        with open(scenario, "w") as f:
            f.write("base = basin-band\nname = tiny\nlength_u = 4\nlength_v = 1.2\nbudget_ms = 0\n"
                    "uncertainty_threshold = 2e-5\n")
        run = subprocess.run([os.path.join(BIN_DIR, "oasis_compare"), f"--scenario_file={scenario}",
                              "--strategies=pdn,proposed", "--seeds=1,2", "--iterations=4", f"--out={cls.out}"],
                             capture_output=True, text=True, timeout=600,
                             env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))
        if run.returncode != 0:
            raise AssertionError(f"oasis_compare failed:\n{run.stdout}\n{run.stderr}")
        cls.program_output = run.stdout

    def test_the_program_says_how_to_draw_the_pictures(self):
        self.assertIn(f"python3 scripts/draw_pictures.py compare {self.out}", self.program_output)

    def test_compare_draws_every_runs_pictures_and_the_comparison(self):
        result = draw("compare", self.out)
        self.assertEqual(result.returncode, 0, result.stderr)
        expected = [os.path.join(self.out, "uncertainty_comparison.png")]
        for run in ("pdn-seed1", "pdn-seed2", "proposed-seed1", "proposed-seed2"):
            expected += [os.path.join(self.out, run, picture) for picture in RUN_PICTURES]
        # Only the proposed planner predicts links, so only its runs have a reliability diagram.
        expected += [os.path.join(self.out, run, "link_reliability.png") for run in ("proposed-seed1", "proposed-seed2")]
        self.assertFalse(os.path.exists(os.path.join(self.out, "pdn-seed1", "link_reliability.png")))
        self.assertIn(f"drew {len(expected)} pictures", result.stdout)
        for path in expected:
            with self.subTest(picture=path):
                width, height = png_size(path)
                self.assertGreater(width, 500)
                self.assertGreater(height, 300)
                self.assertGreater(distinct_colours(path), 5)

    def test_survey_draws_one_run(self):
        run = os.path.join(SCRATCH, "one-run")
        shutil.copytree(os.path.join(self.out, "proposed-seed1"), run)
        result = draw("survey", run)
        self.assertEqual(result.returncode, 0, result.stderr)
        for picture in RUN_PICTURES + ["link_reliability.png"]:
            png_size(os.path.join(run, picture))

    def test_tradeoff_draws_the_fronts(self):
        point = lambda setting, default, length, u: {  # noqa: E731
            "setting": setting, "default": default,
            "median": {"path_length_m": length, "exploration_mean_uncertainty_fraction": u}}
        report = {"scenario": "tiny", "seeds": [1, 2], "strategies": {
            "open-loop": [point("", True, 70.0, 1.2)],
            "pdn": [point("pdn_trigger=1", True, 100.0, 0.9), point("pdn_trigger=0.8", False, 104.0, 0.88)],
            "proposed": [point("alpha=0.9", True, 101.0, 0.82), point("alpha=0.5", False, 80.0, 1.0)]}}
        path = os.path.join(SCRATCH, "tradeoff.json")
        with open(path, "w") as f:
            json.dump(report, f)
        result = draw("tradeoff", path)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertGreater(png_size(os.path.join(SCRATCH, "tradeoff.png"))[0], 500)

    def broken_copy(self, name, file, edit):
        run = os.path.join(SCRATCH, name)
        shutil.rmtree(run, ignore_errors=True)
        shutil.copytree(os.path.join(self.out, "proposed-seed1"), run)
        path = os.path.join(run, file)
        with open(path) as f:
            lines = f.read().split("\n")
        edit(lines)
        with open(path, "w") as f:
            f.write("\n".join(lines))
        return run

    def assert_refused(self, arguments, message):
        result = draw(*arguments)
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        self.assertIn(message, result.stderr)
        self.assertNotIn("Traceback", result.stderr)

    def test_bad_input_is_refused_naming_file_line_and_column(self):
        missing = os.path.join(SCRATCH, "no-such-run")
        self.assert_refused(["survey", missing], f"{missing}/pictures.json: cannot read")

        def not_a_number(lines):
            lines[3] = "x" + lines[3][lines[3].index(","):]
        run = self.broken_copy("bad-number", "track.csv", not_a_number)
        self.assert_refused(["survey", run], f"{run}/track.csv:4: column 'id' is not a number: 'x'")

        def renamed_column(lines):
            lines[0] = lines[0].replace("true_v", "v")
        run = self.broken_copy("bad-column", "track.csv", renamed_column)
        self.assert_refused(["survey", run], f"{run}/track.csv: no column 'true_v'")

        def unknown_keyframe(lines):
            lines[1] = "99999" + lines[1][lines[1].index(","):]
        run = self.broken_copy("bad-keyframe", "loop_closures.csv", unknown_keyframe)
        self.assert_refused(["survey", run], f"{run}/loop_closures.csv:2: target keyframe 99999 is not in track.csv")

        def short_map(lines):
            del lines[1]
        run = self.broken_copy("short-map", "saliency_map.csv", short_map)
        self.assert_refused(["survey", run], f"{run}/saliency_map.csv:")

        def not_json(lines):
            lines[0] = "{"
        run = self.broken_copy("bad-json", "pictures.json", not_json)
        self.assert_refused(["survey", run], f"{run}/pictures.json: not JSON")


if __name__ == "__main__":
    unittest.main()
