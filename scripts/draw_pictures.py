#!/usr/bin/env python3
"""Draws the pictures of oasis's programs from the CSV and JSON files they write (matplotlib).

    draw_pictures.py survey DIR...      one run's pictures, from oasis_survey --out=DIR
    draw_pictures.py compare DIR        oasis_compare --out=DIR: every run's pictures and the
                                        strategies' uncertainty curves (first seed) in one
    draw_pictures.py tradeoff FILE      bench_tradeoff's JSON: the strategies' fronts

A run's pictures, beside its files:
    trajectory_top.png    true and final estimated tracks over the true saliency map, with the
                          loop closures
    trajectory_time.png   cross-track position against time (revisits show as excursions)
    uncertainty.png       U/U_upper against path length, the revisits marked, the threshold
    saliency.png          the GP's predicted saliency beside the true saliency
    link_reliability.png  (when the run predicted links) observed loop-closure frequency
                          against predicted P_L per bin: the reliability diagram
The files read are described in simulation/survey/include/oasis/survey/picture_data.h and
survey_output.h. Bad or missing input stops with a message naming the file, line and column.
"""

import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the file-only backend)
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from mpl_toolkits.axes_grid1 import make_axes_locatable  # noqa: E402

DPI = 110
TRUE_TRACK = dict(color="black", linewidth=1.8, label="true")
ESTIMATED_TRACK = dict(color="tab:orange", linewidth=1.1, linestyle="--", label="SLAM (final)")
LOOP_CLOSURE = dict(colors="tab:red", linewidths=0.8, alpha=0.9)
FALSE_LOOP_CLOSURE = dict(colors="magenta", linewidths=1.4, linestyles="dotted")
REFUSED_LOOP_CLOSURE = dict(colors="gray", linewidths=0.8, linestyles="dashed")
# One colour per strategy in every picture (others take matplotlib's cycle).
STRATEGY_COLORS = {"open-loop": "tab:blue", "det": "tab:orange", "pdn": "tab:green", "proposed": "tab:red"}
THRESHOLD = dict(color="gray", linestyle="--", linewidth=1.2, label="threshold U_upper")


class InputError(Exception):
    """Input the pictures cannot be drawn from; the message names the file and what is wrong."""


def read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror})") from None
    except json.JSONDecodeError as e:
        raise InputError(f"{path}: not JSON: {e}") from None


def json_field(document, path, *keys):
    value = document
    for key in keys:
        try:
            value = value[key]
        except (KeyError, IndexError, TypeError):
            raise InputError(f"{path}: no field {'/'.join(str(k) for k in keys)}") from None
    return value


class Table:
    """A CSV file's columns by name, numbers where asked for."""

    def __init__(self, path, numeric, text=()):
        self.path = path
        try:
            with open(path, newline="", encoding="utf-8") as f:
                reader = csv.DictReader(f)
                rows = list(reader)
                header = reader.fieldnames or []
        except OSError as e:
            raise InputError(f"{path}: cannot read ({e.strerror})") from None
        for column in (*numeric, *text):
            if column not in header:
                raise InputError(f"{path}: no column '{column}' (columns: {', '.join(header)})")
        self.columns = {}
        for column in numeric:
            values = []
            for line, row in enumerate(rows, start=2):
                try:
                    values.append(float(row[column]))
                except (TypeError, ValueError):
                    raise InputError(f"{path}:{line}: column '{column}' is not a number: {row[column]!r}") from None
            self.columns[column] = np.array(values)
        for column in text:
            self.columns[column] = np.array([row[column] for row in rows])

    def __getitem__(self, column):
        return self.columns[column]

    def __len__(self):
        return len(next(iter(self.columns.values()))) if self.columns else 0


def save(figure, path):
    figure.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(figure)
    return path


# --- one run ---------------------------------------------------------------------------------


class Run:
    """A run directory's files (oasis_survey --out=DIR, or one of oasis_compare's runs)."""

    def __init__(self, directory):
        self.directory = directory
        file = lambda name: os.path.join(directory, name)  # noqa: E731
        self.pictures = read_json(file("pictures.json"))
        self.summary = read_json(file("summary.json"))
        self.title = json_field(self.pictures, file("pictures.json"), "title")
        self.track = Table(
            file("track.csv"),
            ["id", "time_s", "path_length_m", "true_map_x", "true_map_y", "final_map_x", "final_map_y", "true_v"],
            ["mode"],
        )
        self.uncertainty = Table(file("uncertainty.csv"), ["path_length_m", "uncertainty_fraction"], ["mode"])
        self.closures = Table(file("loop_closures.csv"), ["target", "current", "false_match", "rejected"])
        self.saliency = Table(file("saliency_map.csv"), ["map_x", "map_y", "true_saliency", "predicted_saliency"])
        nx, ny = (int(n) for n in json_field(self.pictures, file("pictures.json"), "map_cells"))
        if nx * ny != len(self.saliency):
            raise InputError(f"{file('saliency_map.csv')}: {len(self.saliency)} cells, pictures.json says {nx} x {ny}")
        self.map_shape = (ny, nx)
        self.row_of_id = {int(i): row for row, i in enumerate(self.track["id"])}
        for column in ("target", "current"):
            for line, keyframe in enumerate(self.closures[column], start=2):
                if int(keyframe) not in self.row_of_id:
                    raise InputError(f"{self.closures.path}:{line}: {column} keyframe {int(keyframe)} is not in track.csv")

    def map_grid(self, column):
        return self.saliency[column].reshape(self.map_shape)

    def map_extent(self):
        x, y = self.saliency["map_x"], self.saliency["map_y"]
        ny, nx = self.map_shape
        half_x = (x.max() - x.min()) / max(nx - 1, 1) / 2 if nx > 1 else 0.5
        half_y = (y.max() - y.min()) / max(ny - 1, 1) / 2 if ny > 1 else 0.5
        return (x.min() - half_x, x.max() + half_x, y.min() - half_y, y.max() + half_y)

    def closure_segments(self, x_column, y_column, kind):
        """The loop closures of one kind ("kept", "false" or "refused") as segments."""
        segments = []
        for target, current, false_match, rejected in zip(self.closures["target"], self.closures["current"],
                                                          self.closures["false_match"], self.closures["rejected"]):
            if kind != ("refused" if rejected else "false" if false_match else "kept"):
                continue
            a, b = self.row_of_id[int(target)], self.row_of_id[int(current)]
            segments.append([(self.track[x_column][a], self.track[y_column][a]),
                             (self.track[x_column][b], self.track[y_column][b])])
        return segments

    def label(self, axis):
        return json_field(self.pictures, os.path.join(self.directory, "pictures.json"), f"map_{axis}_label")


def draw_closures(axes, run, x_column, y_column):
    """The loop closures SLAM kept; false matches and those its screening refused apart."""
    for kind, label, style in (("kept", "loop closures", LOOP_CLOSURE),
                               ("false", "false loop closures", FALSE_LOOP_CLOSURE),
                               ("refused", "refused by screening", REFUSED_LOOP_CLOSURE)):
        segments = run.closure_segments(x_column, y_column, kind)
        if segments or kind == "kept":
            axes.add_collection(LineCollection(segments, label=f"{label} ({len(segments)})", **style))


def saliency_image(axes, run, column, label):
    """The map's saliency (a column of saliency_map.csv) in true proportions, its colour bar beside."""
    image = axes.imshow(run.map_grid(column), origin="lower", extent=run.map_extent(), cmap="viridis",
                        vmin=0.0, vmax=1.0, interpolation="nearest", aspect="equal")
    bar = make_axes_locatable(axes).append_axes("right", size="2.5%", pad=0.1)
    axes.figure.colorbar(image, cax=bar, label=label)


def map_figure(run, columns, width):
    """A figure of `columns` maps side by side, as tall as the map's proportions ask."""
    x0, x1, y0, y1 = run.map_extent()
    height = min(width / columns * (y1 - y0) / (x1 - x0), 9.0) + 1.6  # room for the title and labels
    return plt.subplots(1, columns, figsize=(width, height))


def draw_trajectory_top(run):
    figure, axes = map_figure(run, 1, 10)
    saliency_image(axes, run, "true_saliency", "true saliency")
    draw_closures(axes, run, "true_map_x", "true_map_y")
    axes.plot(run.track["true_map_x"], run.track["true_map_y"], **TRUE_TRACK)
    axes.plot(run.track["final_map_x"], run.track["final_map_y"], **ESTIMATED_TRACK)
    axes.set(title=f"{run.title}: trajectory and loop closures", xlabel=run.label("x"), ylabel=run.label("y"))
    axes.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=5, fontsize="small", frameon=False)
    return save(figure, os.path.join(run.directory, "trajectory_top.png"))


def draw_trajectory_time(run):
    figure, axes = plt.subplots(figsize=(10, 4.8))
    draw_closures(axes, run, "time_s", "true_v")
    axes.plot(run.track["time_s"], run.track["true_v"], color="black", linewidth=1.6, label="vehicle")
    revisiting = run.track["mode"] == "revisit"
    if revisiting.any():
        axes.plot(run.track["time_s"][revisiting], run.track["true_v"][revisiting], "o", color="tab:orange",
                  markersize=2.5, label="revisiting")
    axes.set(title=f"{run.title}: cross-track position against time", xlabel="time (s)",
             ylabel="cross-track position v (m)")
    axes.grid(alpha=0.3)
    axes.legend(loc="upper left", fontsize="small")
    return save(figure, os.path.join(run.directory, "trajectory_time.png"))


def draw_uncertainty(run):
    figure, axes = plt.subplots(figsize=(10, 5))
    length, fraction = run.uncertainty["path_length_m"], run.uncertainty["uncertainty_fraction"]
    axes.plot(length, fraction, color="tab:blue", linewidth=1.6, label="U (all keyframes)")
    revisiting = run.uncertainty["mode"] == "revisit"
    if revisiting.any():
        axes.plot(length[revisiting], fraction[revisiting], "o", color="tab:orange", markersize=3, label="revisiting")
    axes.axhline(1.0, **THRESHOLD)
    axes.set(title=f"{run.title}: uncertainty", xlabel="path length (m)", ylabel="U / U_upper")
    axes.set_ylim(bottom=0.0)
    axes.grid(alpha=0.3)
    axes.legend(loc="upper left", fontsize="small")
    return save(figure, os.path.join(run.directory, "uncertainty.png"))


def draw_saliency(run):
    figure, (predicted, true) = map_figure(run, 2, 15)
    saliency_image(predicted, run, "predicted_saliency", "S_L")
    predicted.plot(run.track["final_map_x"], run.track["final_map_y"], ".", color="black", markersize=2.5,
                   label="keyframes (final estimate)")
    predicted.set(title=f"{run.title}: GP predicted saliency", xlabel=run.label("x"), ylabel=run.label("y"))
    predicted.legend(loc="upper right", fontsize="x-small", framealpha=0.8)
    saliency_image(true, run, "true_saliency", "S_L")
    true.set(title="true saliency", xlabel=run.label("x"), ylabel=run.label("y"))
    figure.tight_layout()
    return save(figure, os.path.join(run.directory, "saliency.png"))


def draw_link_reliability(run):
    summary_path = os.path.join(run.directory, "summary.json")
    bins = [b for b in json_field(run.summary, summary_path, "link_reliability") if b.get("attempts", 0) > 0]
    if not bins:
        return None
    enough = int(json_field(run.pictures, os.path.join(run.directory, "pictures.json"), "reliability_min_attempts"))
    figure, axes = plt.subplots(figsize=(6.5, 6))
    axes.plot([0, 1], [0, 1], **dict(THRESHOLD, label="perfect calibration"))
    for judged, style in ((True, dict(color="tab:blue", marker="o", linewidth=1.8, markersize=6)),
                          (False, dict(color="tab:orange", marker="o", linestyle="none", markersize=4))):
        chosen = [b for b in bins if (b["attempts"] >= enough) == judged]
        if not chosen:
            continue
        x = [b["mean_predicted"] for b in chosen]
        y = [b["observed"] for b in chosen]
        label = f"bins with >= {enough} attempts" if judged else "bins with fewer"
        axes.plot(x, y, label=label, **style)
        for b in chosen:
            axes.annotate(str(b["attempts"]), (b["mean_predicted"], b["observed"]), textcoords="offset points",
                          xytext=(4, -10), fontsize=7, color=style["color"])
    axes.set(title=f"{run.title}: link reliability", xlabel="predicted P_L (bin mean)",
             ylabel="observed loop-closure frequency", xlim=(0, 1), ylim=(0, 1))
    axes.set_aspect("equal")
    axes.grid(alpha=0.3)
    axes.legend(loc="upper left", fontsize="small", title="numbers: attempts per bin", title_fontsize="x-small")
    return save(figure, os.path.join(run.directory, "link_reliability.png"))


def draw_run(directory):
    run = Run(directory)
    drawn = [draw_trajectory_top(run), draw_trajectory_time(run), draw_uncertainty(run), draw_saliency(run),
             draw_link_reliability(run)]
    return [path for path in drawn if path]


# --- several runs ----------------------------------------------------------------------------


def draw_compare(directory):
    """Every run's pictures, and the first seed's uncertainty curve of every strategy in one."""
    compare_path = os.path.join(directory, "compare.json")
    compare = read_json(compare_path)
    seeds = json_field(compare, compare_path, "seeds")
    strategies = json_field(compare, compare_path, "strategies")
    if not seeds or not strategies:
        raise InputError(f"{compare_path}: no seeds or no strategies")
    drawn = []
    for strategy, result in strategies.items():
        for entry in json_field(result, compare_path, "runs"):
            drawn += draw_run(os.path.join(directory, f"{strategy}-seed{entry['seed']}"))
    figure, axes = plt.subplots(figsize=(10, 5.5))
    for strategy in strategies:
        curve = Table(os.path.join(directory, f"{strategy}-seed{seeds[0]}", "uncertainty.csv"),
                      ["path_length_m", "uncertainty_fraction"])
        axes.plot(curve["path_length_m"], curve["uncertainty_fraction"], linewidth=1.6, label=strategy,
                  color=STRATEGY_COLORS.get(strategy))
    axes.axhline(1.0, **THRESHOLD)
    scenario = json_field(compare, compare_path, "scenario")
    axes.set(title=f"{scenario}: uncertainty, seed {seeds[0]}", xlabel="path length (m)", ylabel="U / U_upper")
    axes.set_ylim(bottom=0.0)
    axes.grid(alpha=0.3)
    axes.legend(loc="upper left", fontsize="small")
    drawn.append(save(figure, os.path.join(directory, "uncertainty_comparison.png")))
    return drawn


def draw_tradeoff(path, out):
    """Mean U/U_upper against path length: each strategy's front, its default point ringed."""
    report = read_json(path)
    strategies = json_field(report, path, "strategies")
    seeds = json_field(report, path, "seeds")
    figure, axes = plt.subplots(figsize=(9, 6))
    for strategy, points in strategies.items():
        medians = [json_field(p, path, "median") for p in points]
        front = sorted(zip((m["path_length_m"] for m in medians),
                           (m["exploration_mean_uncertainty_fraction"] for m in medians),
                           (p["default"] for p in points), (p["setting"] for p in points)))
        x, y, _, settings = zip(*front)
        knobs = sorted({setting.split("=")[0] for setting in settings if setting})
        label = f"{strategy} ({', '.join(knobs)})" if knobs else strategy
        (line,) = axes.plot(x, y, marker="o", linewidth=1.8, markersize=5, label=label,
                            color=STRATEGY_COLORS.get(strategy))
        for xi, yi, is_default, setting in front:
            if is_default:
                axes.plot(xi, yi, marker="o", markersize=13, markerfacecolor="none", markeredgecolor="black",
                          markeredgewidth=1.3, linestyle="none")
            if setting:
                axes.annotate(setting.split("=")[-1], (xi, yi), textcoords="offset points", xytext=(7, 7),
                              fontsize=8, color=line.get_color())
    axes.plot([], [], marker="o", markersize=13, markerfacecolor="none", markeredgecolor="black", linestyle="none",
              label="default setting")
    scenario = json_field(report, path, "scenario")
    axes.set(title=f"{scenario}: mean U/U_upper against path length (medians over {len(seeds)} seeds)",
             xlabel="path length (m)", ylabel="mean U / U_upper while exploring")
    axes.grid(alpha=0.3)
    axes.legend(loc="best", fontsize="small")
    return [save(figure, out or os.path.join(os.path.dirname(os.path.abspath(path)), "tradeoff.png"))]


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    commands = parser.add_subparsers(dest="command", required=True)
    commands.add_parser("survey", help="one run's pictures").add_argument("directories", nargs="+")
    commands.add_parser("compare", help="oasis_compare's output directory").add_argument("directory")
    tradeoff = commands.add_parser("tradeoff", help="bench_tradeoff's JSON report")
    tradeoff.add_argument("file")
    tradeoff.add_argument("--out", help="the picture (default: tradeoff.png beside the file)")
    args = parser.parse_args(argv)
    try:
        if args.command == "survey":
            drawn = [path for directory in args.directories for path in draw_run(directory)]
        elif args.command == "compare":
            drawn = draw_compare(args.directory)
        else:
            drawn = draw_tradeoff(args.file, args.out)
    except InputError as e:
        print(f"draw_pictures: {e}", file=sys.stderr)
        return 1
    where = os.path.commonpath([os.path.dirname(os.path.abspath(path)) for path in drawn]) if drawn else "-"
    shown = os.path.relpath(where) if not os.path.relpath(where).startswith("..") else where
    print(f"draw_pictures: drew {len(drawn)} picture{'s' if len(drawn) != 1 else ''} in {shown}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
