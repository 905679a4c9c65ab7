#!/usr/bin/python3
"""The moving-obstacle figures of figures.py (which calls dynamic_figures; its docstring lists
them): one seed's closed-loop trajectories with the movers' traces, that seed animated, and the
rates against the movers' speed. A module of its own so that figures.py stays readable; it
shares figures.py's map drawing and CSV reading."""

import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon, Rectangle  # noqa: E402

from figures import draw_map, read_csv, safe  # noqa: E402


def mover_patch(shape, dx, dy, **kw):
    """A moving obstacle's shape (as experiment.json gives it at t = 0) moved by (dx, dy)."""
    if "box" in shape:
        a, b, c, d = shape["box"]
        return Rectangle((a + dx, b + dy), c - a, d - b, **kw)
    if "circle" in shape:
        cx, cy, r = shape["circle"]
        return Circle((cx + dx, cy + dy), r, **kw)
    return Polygon([(x + dx, y + dy) for x, y in shape["polygon"]], closed=True, **kw)


def mover_centre(shape):
    if "box" in shape:
        a, b, c, d = shape["box"]
        return 0.5 * (a + c), 0.5 * (b + d)
    if "circle" in shape:
        return shape["circle"][0], shape["circle"][1]
    xs = [v[0] for v in shape["polygon"]]
    ys = [v[1] for v in shape["polygon"]]
    return sum(xs) / len(xs), sum(ys) / len(ys)


def run_title(run):
    status = run["status"]
    if run.get("collision"):
        status += " (%s)" % run["collision"]
    return "%s: %s" % (run["label"], status)


def dynamic_traj_figure(scene, d, out):
    """dynamic_traj_SCENE.png: a panel per configuration, its trajectory and the movers' traces
    up to its end, coloured by time on one scale."""
    from matplotlib.colors import Normalize
    runs = [r for r in d["runs"] if r["trajectory"]]
    if not runs:
        return None
    times = d["times"]
    horizon = max(r["trajectory"][-1][3] for r in runs) or 1.0
    norm = Normalize(0.0, horizon)
    cols = min(3, len(runs))
    rows = (len(runs) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 4.0 * rows), squeeze=False)
    for ax in axes.flat[len(runs):]:
        ax.axis("off")
    movers = scene.get("moving", [])
    for ax, run in zip(axes.flat, runs):
        draw_map(ax, scene)
        end = run["trajectory"][-1][3]
        for m, shape in zip(d["movers"], movers):
            cx, cy = mover_centre(shape)
            pts = [(cx + o[0], cy + o[1], t) for o, t in zip(m["offsets"], times) if t <= end]
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], c=[p[2] for p in pts], cmap="viridis",
                       norm=norm, s=3, marker="s", zorder=3)
            ax.add_patch(mover_patch(shape, 0.0, 0.0, fill=False, ec="tab:purple", ls="--", lw=0.8,
                                     zorder=4))
            last = [o for o, t in zip(m["offsets"], times) if t <= end][-1]
            ax.add_patch(mover_patch(shape, last[0], last[1], fc="tab:purple", alpha=0.35, ec="none",
                                     zorder=4))
        xs = [p[0] for p in run["trajectory"]]
        ys = [p[1] for p in run["trajectory"]]
        ax.plot(xs, ys, color="0.5", lw=0.6, zorder=6)
        sc = ax.scatter(xs, ys, c=[p[3] for p in run["trajectory"]], cmap="viridis", norm=norm, s=6,
                        zorder=7)
        if run.get("collision"):
            ax.plot([xs[-1]], [ys[-1]], marker="x", color="red", ms=9, mew=2, zorder=8)
        ax.set_title(run_title(run), fontsize=8)
    fig.colorbar(sc, ax=axes.ravel().tolist(), shrink=0.8, label="time (s)")
    fig.suptitle("%s, seed %d: trajectories (dots) and movers' centres (squares) by time; movers "
                 "dashed at t = 0, filled at the run's end" % (d["scene"], d["seed"]), fontsize=9)
    name = "dynamic_traj_%s.png" % safe(d["scene"])
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)
    return name


def dynamic_animation(scene, d, out, max_frames=150):
    """dynamic_SCENE.gif: the movers and every configuration's robot, one frame a control step
    (fewer when the drive is long), with Pillow."""
    from matplotlib.animation import FuncAnimation, PillowWriter
    runs = [r for r in d["runs"] if r["trajectory"]]
    times = d["times"]
    if not runs or not times:
        return None
    stride = max(1, math.ceil(len(times) / max_frames))
    frames = list(range(0, len(times), stride))
    if frames[-1] != len(times) - 1:
        frames.append(len(times) - 1)
    fig, ax = plt.subplots(figsize=(6.0, 5.4))
    draw_map(ax, scene)
    radius = scene["robot"]["radius"]
    movers = scene.get("moving", [])
    mover_artists = [ax.add_patch(mover_patch(shape, 0, 0, fc="tab:purple", alpha=0.6, ec="none",
                                              zorder=4)) for shape in movers]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    robots, trails = [], []
    for i, run in enumerate(runs):
        c = colours[i % len(colours)]
        robots.append(ax.add_patch(Circle((run["trajectory"][0][0], run["trajectory"][0][1]), radius,
                                          fc=c, ec="black", lw=0.5, alpha=0.8, zorder=7,
                                          label=run_title(run))))
        trails.append(ax.plot([], [], color=c, lw=0.8, zorder=6)[0])
    ax.legend(loc="upper left", fontsize=6, framealpha=0.8)
    title = ax.set_title("", fontsize=9)

    def pose_at(run, t):
        traj = run["trajectory"]
        k = 0
        while k + 1 < len(traj) and traj[k + 1][3] <= t + 1e-9:
            k += 1
        return k

    def draw(frame):
        t = times[frame]
        for artist, m, shape in zip(mover_artists, d["movers"], movers):
            o = m["offsets"][frame]
            if "circle" in shape:
                artist.center = (shape["circle"][0] + o[0], shape["circle"][1] + o[1])
            elif "box" in shape:
                artist.set_xy((shape["box"][0] + o[0], shape["box"][1] + o[1]))
            else:
                artist.set_xy([(x + o[0], y + o[1]) for x, y in shape["polygon"]])
        for run, robot, trail in zip(runs, robots, trails):
            k = pose_at(run, t)
            traj = run["trajectory"][:k + 1]
            robot.center = (traj[-1][0], traj[-1][1])
            trail.set_data([p[0] for p in traj], [p[1] for p in traj])
        title.set_text("%s, seed %d, t = %.1f s" % (d["scene"], d["seed"], t))
        return mover_artists + robots + trails + [title]

    anim = FuncAnimation(fig, draw, frames=frames, blit=False)
    name = "dynamic_%s.gif" % safe(d["scene"])
    anim.save(os.path.join(out, name), writer=PillowWriter(fps=10), dpi=80)
    plt.close(fig)
    return name


def dynamic_rates_figure(out_dir, out):
    """dynamic_rates.png from dynamic_speed.csv: success and collision rate against the movers'
    speed, one line a configuration, Wilson intervals as error bars."""
    rows = read_csv(os.path.join(out_dir, "dynamic_speed.csv"))
    if not rows:
        return None
    by_label = {}
    for r in rows:
        by_label.setdefault(r["label"], []).append(r)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    speeds = sorted({float(r["mover_speed_ratio"]) for r in rows})
    # Labels side by side at each speed, so that their intervals do not hide each other.
    dodge = 0.012 * ((speeds[-1] - speeds[0]) or 1.0)
    for i, (label, rs) in enumerate(by_label.items()):
        rs.sort(key=lambda r: float(r["mover_speed_ratio"]))
        shift = (i - 0.5 * (len(by_label) - 1)) * dodge
        x = [float(r["mover_speed_ratio"]) + shift for r in rs]
        for ax, k, lo, hi in ((axes[0], "solved", "success_ci_low", "success_ci_high"),
                              (axes[1], "collisions", "collision_ci_low", "collision_ci_high")):
            y = [int(r[k]) / int(r["runs"]) for r in rs]
            err = [[yy - float(r[lo]) for yy, r in zip(y, rs)],
                   [float(r[hi]) - yy for yy, r in zip(y, rs)]]
            ax.errorbar(x, y, yerr=err, marker="o", ms=4, capsize=3, label=label)
    for ax, what in zip(axes, ("success rate", "collision rate")):
        ax.set_xlabel("fastest mover's speed / robot's top speed")
        ax.set_ylabel(what)
        ax.set_ylim(-0.03, 1.03)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("Closed loop among moving obstacles (95% Wilson intervals; scenes of one speed "
                 "pooled)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "dynamic_rates.png"), dpi=110)
    plt.close(fig)
    return "dynamic_rates.png"


def dynamic_figures(out_dir, info, out):
    path = os.path.join(out_dir, "dynamic_figures.json")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        data = json.load(f)
    scenes = {s["name"]: s for s in info["scenes"]}
    made = []
    for d in data:
        scene = scenes.get(d["scene"])
        if scene is None:
            continue
        for draw in (dynamic_traj_figure, dynamic_animation):
            name = draw(scene, d, out)
            if name:
                made.append(name)
    if os.path.exists(os.path.join(out_dir, "dynamic_speed.csv")):
        name = dynamic_rates_figure(out_dir, out)
        if name:
            made.append(name)
    return made
