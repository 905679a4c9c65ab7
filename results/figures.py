#!/usr/bin/python3
"""Figures of a `planbench run` output directory (Debian's matplotlib, Agg backend).

Usage: figures.py DIR

Reads DIR/experiment.json (scenes with their obstacles, configurations, planned runs),
DIR/records.jsonl (one run record a line) and the report's CSV tables, and writes DIR/figures/:
  paths_SCENE.png     every configuration's paths over the map (the paper's Figures 7 and 10)
  learning_SCENE.png  learners' return and steps per episode, mean and 95% CI band over seeds
  anytime_SCENE.png   anytime planners' best cost over time: every run, the median of the runs
                      with a path by then, and the fraction that have one (log time axis)
  metrics_SCENE.png   success rate and per-metric box plots of every configuration (the paper's
                      Figures 8 and 9; log axes where values span decades)
  table1.png          Table 1's columns: our q-learning and hrl-ddpg (mean, 95% CI) beside the
                      paper's values (of its DDPG-HRL agent); "not run" where one did not run
  learners.png        the Figures 8-9 learners, ddpg and hrl-ddpg among them, ours beside the
                      paper's values
  budget_SCENE.png    equal-budget curves: success rate and median best path length against
                      time, every configuration on one log axis (from budget_curves.csv)
  budget_work_SCENE.png  the same against collision checks (from budget_work_curves.csv)
  generalisation.png  held-out success against the number of training scenes, one line per
                      method that trained on two or more train sets of different sizes, with
                      its 95% interval over the seeds; the other methods on the test scenes as
                      horizontal references
  dynamic_traj_SCENE.png  on a scene with moving obstacles: one seed's driven trajectory of
                      every configuration over the map, beside the movers' traces, both
                      coloured by time (from dynamic_figures.json)
  dynamic_SCENE.gif   the same seed animated: the movers and every configuration's robot
  dynamic_rates.png   success and collision rates against the movers' speed, every
                      configuration, with Wilson intervals (from dynamic_speed.csv)
Every figure is drawn from the records; nothing is drawn for data that is not there.
"""

import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon, Rectangle  # noqa: E402

METRICS = [
    ("planning_time_s", "planning time (s)"),
    ("path_length", "path length (world units)"),
    ("path_steps", "path steps"),
    ("total_corner_rad", "total corner (rad)"),
    ("min_clearance", "min clearance (world units)"),
    ("convergence_time_s", "convergence time (s)"),
    ("convergence_episodes", "convergence episodes"),
    ("cumulative_reward", "cumulative reward"),
]


def load(out_dir):
    with open(os.path.join(out_dir, "experiment.json")) as f:
        info = json.load(f)
    planned = {(label, scene, seed) for label, scene, seed in info["runs"]}
    records, seen = [], set()
    path = os.path.join(out_dir, "records.jsonl")
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                if not line.endswith("\n") or not line.strip():
                    continue  # a record cut short by a kill
                r = json.loads(line)
                key = (r["label"], r["scene"], r["seed"])
                if key in planned and key not in seen:
                    seen.add(key)
                    records.append(r)
    return info, records


def labels_on(info, scene):
    on = {label for label, s, _ in info["runs"] if s == scene}
    return [c["label"] for c in info["configs"] if c["label"] in on]


def draw_map(ax, scene):
    """The map in world units: obstacles, the robot's disc at the start and the goal, the goal
    tolerance. Returns the legend handles of what it drew."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    x0, y0, x1, y1 = scene["bounds"]
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, lw=1.0, ec="black"))
    for o in scene["obstacles"]:
        if "box" in o:
            a, b, c, d = o["box"]
            ax.add_patch(Rectangle((a, b), c - a, d - b, fc="0.25", ec="none"))
        elif "circle" in o:
            cx, cy, r = o["circle"]
            ax.add_patch(Circle((cx, cy), r, fc="0.25", ec="none"))
        else:
            ax.add_patch(Polygon(o["polygon"], closed=True, fc="0.25", ec="none"))
    sx, sy, _ = scene["start"]
    gx, gy = scene["goal"]
    radius = scene.get("robot", {}).get("radius", 0.0)
    # The robot's disc, to scale: what a path must keep clear of the obstacles.
    for (x, y), colour in (((sx, sy), "tab:green"), ((gx, gy), "tab:red")):
        if radius > 0:
            ax.add_patch(Circle((x, y), radius, fc="none", ec=colour, lw=1.2, zorder=6))
        ax.plot([x], [y], marker="o", color=colour, ms=3, zorder=6)
    ax.add_patch(Circle((gx, gy), scene["goal_tolerance"], fc="tab:red", ec="none", alpha=0.35,
                        zorder=5))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=6)
    return [Patch(fc="0.25", label="obstacle"),
            Line2D([], [], marker="o", color="tab:green", ls="none", mfc="none", ms=7,
                   label="robot disc at start (radius %g)" % radius),
            Line2D([], [], marker="o", color="tab:red", ls="none", mfc="none", ms=7,
                   label="robot disc at goal"),
            Patch(fc="tab:red", alpha=0.35, label="goal tolerance (%g)" % scene["goal_tolerance"])]


def paths_figure(info, records, scene, out):
    from matplotlib.lines import Line2D
    labels = labels_on(info, scene["name"])
    if not labels:
        return None
    cols = min(4, len(labels))
    rows = math.ceil(len(labels) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 3.6 * rows + 0.7), squeeze=False)
    for ax in axes.flat[len(labels):]:
        ax.axis("off")
    handles = []
    for ax, label in zip(axes.flat, labels):
        handles = draw_map(ax, scene)
        runs = sorted((r for r in records if r["scene"] == scene["name"] and r["label"] == label),
                      key=lambda r: r["seed"])
        solved = [r for r in runs if r["solved"] and r["path"]]
        for r in solved[1:]:
            xs, ys = zip(*[(p[0], p[1]) for p in r["path"]])
            ax.plot(xs, ys, color="tab:blue", lw=0.8, alpha=0.25)
        if solved:
            xs, ys = zip(*[(p[0], p[1]) for p in solved[0]["path"]])
            ax.plot(xs, ys, color="tab:blue", lw=1.8)
            title = "%s\n%d/%d solved (bold: seed %d)" % (label, len(solved), len(runs), solved[0]["seed"])
        else:
            statuses = sorted({r["status"] for r in runs})
            title = "%s\nno path: 0/%d solved (%s)" % (label, len(runs), ", ".join(statuses) or "not run")
        ax.set_title(title, fontsize=9)
    handles += [Line2D([], [], color="tab:blue", lw=1.8, label="path of the lowest solved seed"),
                Line2D([], [], color="tab:blue", lw=0.8, alpha=0.4, label="paths of the other seeds")]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=7, frameon=False)
    x0, y0, x1, y1 = scene["bounds"]
    fig.suptitle("Paths on %s (axes in world units, %g x %g)" % (scene["name"], x1 - x0, y1 - y0))
    fig.tight_layout(rect=(0, 0.7 / (3.6 * rows + 0.7), 1, 0.96))
    name = "paths_%s.png" % safe(scene["name"])
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)
    return name


def mean_band(series):
    """Per episode index: mean and a 95% normal band over the runs that reached that episode."""
    length = max(len(s) for s in series)
    mean, low, high = [], [], []
    for i in range(length):
        v = [s[i] for s in series if i < len(s) and s[i] is not None and math.isfinite(s[i])]
        if not v:
            mean.append(float("nan"))
            low.append(float("nan"))
            high.append(float("nan"))
            continue
        m = sum(v) / len(v)
        half = 0.0
        if len(v) > 1:
            sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))
            half = 1.96 * sd / math.sqrt(len(v))
        mean.append(m)
        low.append(m - half)
        high.append(m + half)
    return mean, low, high


def learning_figure(info, records, scene, out):
    curves = {}
    for label in labels_on(info, scene["name"]):
        runs = [r for r in records if r["scene"] == scene["name"] and r["label"] == label
                and r.get("learning_curve")]
        if runs:
            curves[label] = runs
    if not curves:
        return None
    fig, (ax_r, ax_s) = plt.subplots(1, 2, figsize=(12, 4.4), constrained_layout=True)
    for label, runs in curves.items():
        for ax, index, what in ((ax_r, 2, "return"), (ax_s, 3, "steps")):
            series = [[e[index] for e in r["learning_curve"]] for r in runs]
            mean, low, high = mean_band(series)
            x = list(range(1, len(mean) + 1))
            line, = ax.plot(x, mean, lw=1.0, label="%s (%d runs)" % (label, len(runs)))
            ax.fill_between(x, low, high, color=line.get_color(), alpha=0.2, lw=0)
    ax_r.set_xlabel("episode")
    ax_r.set_ylabel("return (undiscounted)")
    ax_s.set_xlabel("episode")
    ax_s.set_ylabel("steps per episode")
    ax_r.legend(fontsize=8)
    fig.suptitle("Learning curves on %s: mean and 95%% CI band over the seeds still training at each episode"
                 % scene["name"])
    name = "learning_%s.png" % safe(scene["name"])
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)
    return name


def anytime_figure(info, records, scene, out):
    """Per anytime planner, at each time: the median best cost over the runs that have a path
    by then, and below it the fraction of runs that do. A median that rises is then read
    beside the runs that joined it, not as a defect."""
    progress = {}
    for label in labels_on(info, scene["name"]):
        runs = [r for r in records if r["scene"] == scene["name"] and r["label"] == label
                and (info_config(info, label) or {}).get("anytime")]
        if any(r.get("progress") for r in runs):
            progress[label] = [r.get("progress") or [] for r in runs]
    if not progress:
        return None
    fig, (ax, ax_f) = plt.subplots(2, 1, figsize=(7.5, 6.0), sharex=True, constrained_layout=True,
                                   gridspec_kw={"height_ratios": [3, 1.3]})
    starts = [s[0] for runs in progress.values() for run in runs for s in run if s[0] > 0]
    t_min = max(min(starts) / 2 if starts else 1e-4, 1e-6)
    t_max = max(s[0] for runs in progress.values() for run in runs for s in run)
    for label, runs in progress.items():
        end = max([s[0] for run in runs for s in run] + [t_max])
        grid = [t_min * (end / t_min) ** (i / 200.0) for i in range(201)]
        medians, fractions = [], []
        for t in grid:
            # Each run's best cost at time t (none before its first solution).
            at = [next((c for time, c, *_ in reversed(run) if time <= t and c is not None), None)
                  for run in runs]
            have = sorted(c for c in at if c is not None)
            fractions.append(len(have) / len(runs))
            if have:
                n = len(have)
                medians.append(have[n // 2] if n % 2 else 0.5 * (have[n // 2 - 1] + have[n // 2]))
            else:
                medians.append(float("nan"))
        line, = ax.plot(grid, medians, lw=1.6, label="%s (%d runs)" % (label, len(runs)))
        for run in runs:
            if run:
                ax.step([s[0] for s in run], [s[1] for s in run], where="post",
                        color=line.get_color(), lw=0.6, alpha=0.25)
        ax_f.step(grid, fractions, where="post", color=line.get_color(), lw=1.2)
    ax.set_xscale("log")
    ax.set_ylabel("best path cost (world units)")
    ax.legend(fontsize=7)
    ax.set_title("Anytime planners on %s: median best cost of the runs that have a path by then\n"
                 "(thin: each run; below: the fraction of runs with a path)" % scene["name"],
                 fontsize=10)
    ax_f.set_ylim(-0.05, 1.05)
    ax_f.set_ylabel("fraction of runs\nwith a path", fontsize=8)
    ax_f.set_xlabel("time (s, log scale)")
    name = "anytime_%s.png" % safe(scene["name"])
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)
    return name


def info_config(info, label):
    return next((c for c in info["configs"] if c["label"] == label), None)


def spans_decades(values):
    """Whether positive values span more than 30x: a linear axis would flatten all but
    the largest."""
    v = [x for x in values if x is not None and x > 0]
    return len(v) > 1 and max(v) / min(v) > 30 and len(v) == len([x for x in values if x is not None])


def metrics_figure(info, records, scene, out):
    labels = labels_on(info, scene["name"])
    runs_of = {label: [r for r in records if r["scene"] == scene["name"] and r["label"] == label]
               for label in labels}
    panels = []
    for key, title in METRICS:
        data = [[r[key] for r in runs_of[label] if r.get(key) is not None] for label in labels]
        if any(data):
            panels.append((key, title, data))
    if not panels:
        return None
    cols = min(3, len(panels) + 1)
    rows = math.ceil((len(panels) + 1) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(max(4.5, 0.45 * len(labels) + 2) * cols, 3.8 * rows),
                             squeeze=False, constrained_layout=True)
    for ax in axes.flat[len(panels) + 1:]:
        ax.axis("off")
    # First panel: solved out of runs, per configuration.
    ax = axes.flat[0]
    solved = [sum(1 for r in runs_of[label] if r["solved"]) for label in labels]
    totals = [len(runs_of[label]) for label in labels]
    ax.bar(range(1, len(labels) + 1), [s / t if t else 0 for s, t in zip(solved, totals)],
           color="tab:green", alpha=0.7)
    for i, (s_, t) in enumerate(zip(solved, totals)):
        ax.text(i + 1, 0.02, "%d/%d" % (s_, t), ha="center", va="bottom", fontsize=6, rotation=90)
    ax.set_ylim(0, 1.05)
    ax.set_title("success rate (solved / runs)", fontsize=9)
    for ax, (key, title, data) in zip(axes.flat[1:], panels):
        positions = [i + 1 for i, d in enumerate(data) if d]
        log = spans_decades([x for d in data for x in d])
        ax.boxplot([d for d in data if d], positions=positions, widths=0.6)
        if log:
            ax.set_yscale("log")
        ax.set_title(title + (" (log scale)" if log else ""), fontsize=9)
        for i, d in enumerate(data):
            if not d:
                ax.text(i + 1, 0.5, "none", transform=ax.get_xaxis_transform(), ha="center",
                        fontsize=6, color="0.5")
    for ax in axes.flat[:len(panels) + 1]:
        ax.set_xticks(range(1, len(labels) + 1))
        ax.set_xticklabels(labels, rotation=60, ha="right", fontsize=7)
        ax.set_xlim(0.4, len(labels) + 0.6)
    fig.suptitle("Metrics on %s (boxes over the runs that have a value; 'none': no run has one)"
                 % scene["name"])
    name = "metrics_%s.png" % safe(scene["name"])
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)
    return name


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return float("nan")


SERIES_COLOURS = ["tab:blue", "tab:orange", "tab:green"]


def ours_beside_paper(series, key_field, keys, metrics, title, out, name, other_units=None):
    """Per key a group of bars, one per series (name, CSV rows), of our means with CI whiskers;
    the paper's value as a black diamond over the group; a key that a series did not run is
    marked "not run" at its bar's place, never left blank. Time panels are logarithmic.
    other_units: {(metric, key): unit} for values in another unit than the panel's (ddpg's path
    steps are trajectory points): written as a number with its unit, not drawn as a bar that
    would dwarf the others'."""
    other_units = other_units or {}
    present = [k for _, rows in series for k in keys
               if any(r[key_field] == k and math.isfinite(number(r["ours_mean"])) for r in rows)]
    if not present:
        return None
    width = 0.8 / len(series)
    # Panels wide enough for every bar; two rows of them when one row would pass 16 inches.
    panel = max(3.6, 0.3 * len(keys) * len(series) + 1.6)
    cols = len(metrics) if panel * len(metrics) <= 16 else math.ceil(len(metrics) / 2)
    rows_n = math.ceil(len(metrics) / cols)
    fig, axes = plt.subplots(rows_n, cols, figsize=(panel * cols, 3.4 * rows_n + 0.9),
                             squeeze=False)
    for ax in axes.flat[len(metrics):]:
        ax.axis("off")
    for ax, (metric, label) in zip(axes.flat, metrics):
        values = []
        for i, k in enumerate(keys):
            paper = float("nan")
            for j, (_, rows) in enumerate(series):
                x = i + (j - (len(series) - 1) / 2) * width
                row = next((r for r in rows if r[key_field] == k and r["metric"] == metric), None)
                m, lo, hi, p = ((number(row[c]) for c in ("ours_mean", "ours_ci_low", "ours_ci_high", "paper"))
                                if row else [float("nan")] * 4)
                if not math.isfinite(paper):
                    paper = p
                if math.isfinite(m) and (metric, k) in other_units:
                    ax.text(x, 0.5, "%.4g %s" % (m, other_units[(metric, k)]),
                            transform=ax.get_xaxis_transform(), rotation=90, ha="center",
                            va="center", fontsize=7, color="0.2")
                elif math.isfinite(m):
                    err = [[m - lo if math.isfinite(lo) else 0], [hi - m if math.isfinite(hi) else 0]]
                    ax.bar(x, m, width=width * 0.95, color=SERIES_COLOURS[j % len(SERIES_COLOURS)],
                           alpha=0.7, yerr=err, capsize=2)
                    values.append(m)
                else:
                    ran = row is not None and row.get("runs") not in ("0", None)
                    ax.text(x, 0.5, "no value" if ran else "not run", transform=ax.get_xaxis_transform(),
                            rotation=90, ha="center", va="center", fontsize=7, color="0.4")
            if math.isfinite(paper):
                ax.plot(i, paper, marker="D", color="black", ms=5, ls="none")
                values.append(paper)
        if metric.endswith("_s") and values and min(values) > 0:
            ax.set_yscale("log")
            # Label the minor ticks too when the axis spans under two decades, where the
            # default would leave a single labelled tick.
            from matplotlib.ticker import LogFormatterSciNotation
            ax.yaxis.set_minor_formatter(LogFormatterSciNotation(labelOnlyBase=False,
                                                                 minor_thresholds=(2, 0.5)))
            ax.tick_params(axis="y", which="minor", labelsize=6)
            label += " (log scale)"
        ax.set_xticks(range(len(keys)))
        ax.set_xticklabels(keys, rotation=45, ha="right", fontsize=8)
        ax.set_xlim(-0.6, len(keys) - 0.4)
        ax.set_title(label, fontsize=9)
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    handles = [Patch(fc=SERIES_COLOURS[j % len(SERIES_COLOURS)], alpha=0.7,
                     label=n if n == "ours" else "ours: " + n)
               for j, (n, _) in enumerate(series)]
    handles.append(Line2D([], [], marker="D", color="black", ls="none", ms=5, label="the paper"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
    fig.suptitle(title + " (bars: ours, mean and 95% CI; diamonds: the paper)", fontsize=10)
    height = 3.4 * rows_n + 0.9
    fig.tight_layout(rect=(0, 0.45 / height, 1, 1 - 0.35 / height))
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)
    return name


FAMILY_COLOURS = {"grid": "Blues", "sampling": "Oranges", "learner": "Greens"}


def budget_figures(out_dir, out, work=False):
    """budget_SCENE.png from budget_curves.csv (results/budget_curves.cc): one step line per
    configuration, coloured by family, on a log time axis from 1 ms to the budget; with `work`,
    budget_work_SCENE.png from budget_work_curves.csv, on a log axis of collision checks."""
    rows = read_csv(os.path.join(out_dir, "budget_work_curves.csv" if work else "budget_curves.csv"))
    x_key = "checks" if work else "time_s"
    scenes = []
    for r in rows:
        if r["scene"] not in scenes:
            scenes.append(r["scene"])
    made = []
    for scene in scenes:
        curves = {}
        for r in rows:
            if r["scene"] == scene:
                curves.setdefault((r["family"], r["label"]), []).append(r)
        fig, (ax_s, ax_l) = plt.subplots(1, 2, figsize=(13, 5.2), sharex=True, constrained_layout=True)
        families = sorted({f for f, _ in curves}, key=lambda f: list(FAMILY_COLOURS).index(f)
                          if f in FAMILY_COLOURS else 99)
        for family in families:
            labels = [l for f, l in curves if f == family]
            cmap = plt.get_cmap(FAMILY_COLOURS.get(family, "Purples"))
            for i, label in enumerate(labels):
                pts = curves[(family, label)]
                t = [float(p[x_key]) for p in pts]
                success = [100 * float(p["success_rate"]) for p in pts]
                median = [number(p["median_length"]) for p in pts]
                # Shades of the family's colour, and dash patterns, so that neighbours differ.
                colour = cmap(0.55 + 0.45 * i / max(1, len(labels) - 1))
                style = ["-", "--", ":", "-."][i % 4]
                name = "%s (%s)" % (label, family)
                ax_s.step(t, success, where="post", color=colour, ls=style, lw=1.5, label=name)
                ax_l.step(t, median, where="post", color=colour, ls=style, lw=1.5)
                # A dot at each line's time limit (on the work axis: its runs' most checks):
                # where it ends, and a median that only exists there (a single point draws no
                # step).
                ax_s.plot(t[-1:], success[-1:], "o", color=colour, ms=3.5)
                ax_l.plot(t[-1:], median[-1:], "o", color=colour, ms=3.5)
        ax_s.set_xscale("log")
        ax_s.set_ylim(-3, 103)
        ax_s.set_ylabel("runs holding a path to the goal (%)")
        ax_l.set_ylabel("median best path length (world units)")
        for ax in (ax_s, ax_l):
            ax.set_xlabel("collision checks since the query (log)" if work
                          else "wall-clock time since the query (s, log)")
            ax.grid(True, which="both", alpha=0.25)
        ax_l.set_title("median over all runs, drawn once more than half hold a path; each line "
                       "ends (dot) at %s" % ("the most checks one of its runs made" if work
                                             else "its time limit"), fontsize=9)
        ax_s.set_title("success rate", fontsize=9)
        handles, names = ax_s.get_legend_handles_labels()
        ax_l.legend(handles, names, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=7,
                    ncol=1 if len(names) <= 24 else 2)
        if work:
            fig.suptitle("Equal work on %s: collision checks, planners at their progress samples, "
                         "learners after each episode (greedy rollout included)" % scene,
                         fontsize=10)
        else:
            fig.suptitle("Equal budgets on %s: planners from their progress and planning time, "
                         "learners from the greedy path after each episode" % scene, fontsize=10)
        name = ("budget_work_%s.png" if work else "budget_%s.png") % safe(scene)
        fig.savefig(os.path.join(out, name), dpi=110)
        plt.close(fig)
        made.append(name)
    return made


def seed_bootstrap(rates, resamples=2000, confidence=0.95):
    """The mean of per-seed success rates with its percentile-bootstrap interval (seeds
    resampled, fixed generator): a seed is one trained policy, so the seed, not the run, is the
    unit that varies."""
    import random
    rng = random.Random(1)
    n = len(rates)
    mean = sum(rates) / n
    if n < 2:
        return mean, mean, mean
    means = sorted(sum(rng.choice(rates) for _ in range(n)) / n for _ in range(resamples))
    lo = means[int(math.floor((1 - confidence) / 2 * (resamples - 1)))]
    hi = means[int(math.ceil((1 + confidence) / 2 * (resamples - 1)))]
    return mean, lo, hi


def generalisation_figure(info, records, out):
    """generalisation.png: per method that trains (configurations with a train_set), held-out
    success (runs solved / runs on the test scenes, per seed, then the mean over seeds) against
    the size of its train set, with the seeds' 95% bootstrap interval; drawn only when a method
    trained on two or more sizes. The configurations without a train set on the same scenes
    (astar, rrt-star) are horizontal lines at their success rate."""
    sizes = {t["name"]: len(t["scenes"]) for t in info.get("train_sets", [])}
    trained = {c["label"]: c for c in info["configs"] if c.get("train_set") in sizes}
    test_scenes = {scene for label, scene, _ in info["runs"] if label in trained}
    by_label = {}
    for r in records:
        if r.get("kind") or r["scene"] not in test_scenes:
            continue
        by_label.setdefault(r["label"], []).append(r)
    lines = {}
    for label, c in trained.items():
        per_seed = {}
        for r in by_label.get(label, []):
            per_seed.setdefault(r["seed"], []).append(bool(r["solved"]))
        if per_seed:
            rates = [100.0 * sum(v) / len(v) for v in per_seed.values()]
            lines.setdefault(c["method"], []).append((sizes[c["train_set"]],) + seed_bootstrap(rates)
                                                     + (len(rates),))
    lines = {m: sorted(pts) for m, pts in lines.items() if len({p[0] for p in pts}) >= 2}
    if not lines:
        return None
    fig, ax = plt.subplots(figsize=(8, 5), constrained_layout=True)
    colours = plt.get_cmap("tab10")
    for i, (method, pts) in enumerate(sorted(lines.items())):
        x = [p[0] for p in pts]
        mean = [p[1] for p in pts]
        ax.plot(x, mean, "o-", color=colours(i), lw=1.8,
                label="%s (%s seeds)" % (method, "/".join(sorted({str(p[4]) for p in pts}))))
        ax.fill_between(x, [p[2] for p in pts], [p[3] for p in pts], color=colours(i), alpha=0.2)
    refs = [c for c in info["configs"] if c["label"] not in trained and c["label"] in by_label]
    for j, c in enumerate(refs):
        runs = by_label[c["label"]]
        rate = 100.0 * sum(bool(r["solved"]) for r in runs) / len(runs)
        ax.axhline(rate, color="0.3", ls=["--", ":", "-."][j % 3], lw=1.2,
                   label="%s (no training): %.0f%%" % (c["label"], rate))
    ax.set_xscale("log", base=2)
    xs = sorted({p[0] for pts in lines.values() for p in pts})
    ax.set_xticks(xs)
    ax.set_xticklabels([str(v) for v in xs])
    ax.set_ylim(-3, 103)
    ax.set_xlabel("training scenes (log)")
    ax.set_ylabel("held-out runs solved (%), mean over seeds")
    ax.set_title("Success on %d held-out scenes against the number of training scenes\n"
                 "(band: 95%% bootstrap interval over the seeds, each seed one trained policy)"
                 % len(test_scenes), fontsize=10)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8, loc="lower right")
    fig.savefig(os.path.join(out, "generalisation.png"), dpi=110)
    plt.close(fig)
    return "generalisation.png"
def safe(name):
    s = "".join(c if c.isalnum() or c in "-_." else "_" for c in name)
    return "_" + s if not s or s[0] == "." else s


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    out_dir = sys.argv[1]
    info, records = load(out_dir)
    out = os.path.join(out_dir, "figures")
    os.makedirs(out, exist_ok=True)
    made = []
    for scene in info["scenes"]:
        for draw in (paths_figure, learning_figure, anytime_figure, metrics_figure):
            name = draw(info, records, scene, out)
            if name:
                made.append(name)
    # Table 1 is of the paper's DDPG-HRL agent: our hrl-ddpg (hrl-M1..hrl-M6) beside our
    # q-learning (M1..M6) under the same conditions.
    table1 = read_csv(os.path.join(out_dir, "table1.csv"))
    table1_hrl = read_csv(os.path.join(out_dir, "table1_hrl.csv"))
    name = ours_beside_paper([("q-learning (M1..M6)", table1), ("hrl-ddpg (hrl-M1..hrl-M6)", table1_hrl)],
                             "row", ["M1", "M2", "M3", "M4", "M5", "M6"],
                             [("convergence_time_s", "convergence time (s)"),
                              ("convergence_episodes", "rounds"),
                              ("path_length_lattice", "path length (lattice units)"),
                              ("total_corner_rad", "total corner (rad)")],
                             "Table 1 (the paper's values are of its DDPG-HRL agent)", out, "table1.png")
    if name:
        made.append(name)
    learners = read_csv(os.path.join(out_dir, "learners.csv"))
    name = ours_beside_paper([("ours", learners)], "label",
                             ["q-learning", "dqn", "pdqn", "a3c", "ddqn", "ddpg", "hrl-ddpg"],
                             [("planning_time_s", "planning time (s)"), ("path_steps", "path steps"),
                              ("convergence_time_s", "convergence time (s)"),
                              ("cumulative_reward", "cumulative reward\n(ddpg: its own reward, not comparable)")],
                             "Figures 8-9: learners (path steps: lattice moves; hrl-ddpg: options; "
                             "ddpg: trajectory points)", out, "learners.png",
                             {("path_steps", "ddpg"): "trajectory points"})
    if name:
        made.append(name)
    made += budget_figures(out_dir, out)
    name = generalisation_figure(info, records, out)
    if name:
        made.append(name)
    if os.path.exists(os.path.join(out_dir, "budget_work_curves.csv")):
        made += budget_figures(out_dir, out, work=True)
    from figures_dynamic import dynamic_figures  # a sibling module (this file's folder)
    made += dynamic_figures(out_dir, info, out)
    print("figures.py: %d figures in %s" % (len(made), out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
