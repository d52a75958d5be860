#!/usr/bin/python3
"""A movie of a run's particle snapshots (issue 16), drawn with matplotlib's ffmpeg writer.

Called by `saltation movie RUN.h5 -o movie.mp4`, which passes the box it reads from the
run's configuration. Shows the box from the side (streamwise x across, height z up): the
whole box on the left, the bed and the saltation layer enlarged on the right. Grains are
drawn at their true diameter (in data units, so the two panels agree) and coloured by
speed; the bed height h is the dashed line; the simulated time is in the title.

    /usr/bin/python3 scripts/render_movie.py RUN.h5 OUT.mp4 --box-x LX --box-z LZ
        [--diameter D] [--until T] [--fps N] [--still T PNG]

Run with Debian's /usr/bin/python3 (matplotlib, h5py, numpy from Debian's packages) and
Debian's ffmpeg.
"""
import argparse
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import animation  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402
import numpy as np  # noqa: E402

# The enlarged panel shows from the box floor to this many mean diameters above the bed:
# the launch heights (20-40 d above h by default) and most of the saltation layer.
ZOOM_ABOVE_BED_DIAMETERS = 60.0
# In the whole-box panel a grain is under a pixel across; an outline this wide [pt] in its
# own colour keeps the saltating grains visible there (the enlarged panel has none).
OVERVIEW_OUTLINE_POINTS = 0.6
# Speeds above this percentile of every frame's grains share the top colour, so that the
# few fastest grains do not wash out the colours of the rest.
SPEED_COLOUR_PERCENTILE = 99.9


def read_snapshots(path, until):
    with h5py.File(path, "r") as f:
        if "snapshots" not in f:
            sys.exit(f"{path}: no /snapshots (run with time.snapshot_interval > 0)")
        names = sorted(f["snapshots"].keys())
        frames = []
        for name in names:
            g = f["snapshots"][name]
            t = float(g.attrs["time"])
            if until is not None and t > until * (1 + 1e-9):
                continue
            frames.append((t, g["position"][()], g["velocity"][()], g["diameter"][()]))
        # h as the dynamics used it (bed_height.definition), sampled every time.sample_interval.
        bed = None
        if "timeseries/bed_height" in f:
            bed = (f["timeseries/time"][()], f["timeseries/bed_height"][()])
    if not frames:
        sys.exit(f"{path}: no snapshots up to t = {until} s")
    return frames, bed


def bed_height_at(bed, t):
    if bed is None or len(bed[0]) == 0:
        return None
    return float(np.interp(t, bed[0], bed[1]))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run")
    p.add_argument("out")
    p.add_argument("--box-x", type=float, required=True, help="streamwise period [m]")
    p.add_argument("--box-z", type=float, required=True, help="box height [m]")
    p.add_argument("--diameter", type=float, default=None, help="mean diameter d [m] (zoom panel)")
    p.add_argument("--until", type=float, default=None, help="last snapshot time [s]")
    p.add_argument("--fps", type=int, default=20)
    p.add_argument("--still", nargs=2, metavar=("T", "PNG"), default=None,
                   help="also save the frame nearest time T [s] as PNG")
    a = p.parse_args()

    frames, bed = read_snapshots(a.run, a.until)
    d = a.diameter if a.diameter else float(np.mean(frames[0][3]))
    speeds = np.concatenate([np.linalg.norm(v, axis=1) for _, _, v, _ in frames])
    vmax = max(float(np.percentile(speeds, SPEED_COLOUR_PERCENTILE)), 1e-3)
    h0 = bed_height_at(bed, frames[0][0]) or float(np.median(frames[0][1][:, 2]))
    zoom_top = min(a.box_z, h0 + ZOOM_ABOVE_BED_DIAMETERS * d)

    mm = 1e3
    fig = plt.figure(figsize=(7.2, 7.2), dpi=150)
    grid = fig.add_gridspec(1, 3, width_ratios=[0.22, 1.0, 0.05], wspace=0.35)
    ax_box, ax_zoom, ax_bar = (fig.add_subplot(grid[0, i]) for i in range(3))
    norm = matplotlib.colors.Normalize(0.0, vmax)
    cmap = plt.get_cmap("viridis")
    axes, bed_lines = (ax_box, ax_zoom), []
    for ax, top in zip(axes, (a.box_z, zoom_top)):
        ax.set_xlim(0, a.box_x * mm)
        ax.set_ylim(0, top * mm)
        ax.set_aspect("equal")
        ax.set_xlabel("x [mm]")
        ax.set_facecolor("0.97")
        bed_lines.append(ax.axhline(0, color="crimson", ls="--", lw=1.0, label="bed height h"))
    ax_box.set_ylabel("z [mm]")
    ax_box.set_title("whole box\n(grains outlined)", fontsize=9)
    ax_zoom.set_title(f"bed and saltation layer (to h + {ZOOM_ABOVE_BED_DIAMETERS:.0f} d)", fontsize=9)
    ax_zoom.legend(loc="upper right", fontsize=8)
    fig.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), cax=ax_bar, label="speed [m/s]")
    title = fig.suptitle("")
    grains = []  # this frame's circles, one collection per panel

    def draw(k):
        t, x, v, diam = frames[k]
        xz = np.column_stack([np.mod(x[:, 0], a.box_x), x[:, 2]]) * mm
        speed = np.linalg.norm(v, axis=1)
        for c in grains:
            c.remove()
        grains.clear()
        for ax, outline in zip(axes, (OVERVIEW_OUTLINE_POINTS, 0.0)):
            # units="xy": widths are full diameters in data units, i.e. true size.
            c = EllipseCollection(widths=diam * mm, heights=diam * mm, angles=np.zeros(len(diam)),
                                  units="xy", offsets=xz, offset_transform=ax.transData,
                                  cmap=cmap, norm=norm, linewidths=outline)
            c.set_array(speed)
            c.set_edgecolor("face")
            ax.add_collection(c)
            grains.append(c)
        h = bed_height_at(bed, t)
        for line in bed_lines:
            line.set_visible(h is not None)
            if h is not None:
                line.set_ydata([h * mm, h * mm])
        title.set_text(f"t = {t:.3f} s   ({len(diam)} grains)")
        return grains + bed_lines + [title]

    if a.still:
        ts = np.array([f[0] for f in frames])
        # Clamped first: for T far beyond the last frame (the command's "last shown" default)
        # every |ts - T| rounds to T itself, and argmin would pick the first frame.
        draw(int(np.argmin(np.abs(ts - np.clip(float(a.still[0]), ts[0], ts[-1])))))
        fig.savefig(a.still[1])
    writer = animation.FFMpegWriter(fps=a.fps, codec="libx264", bitrate=-1,
                                    extra_args=["-pix_fmt", "yuv420p", "-crf", "28"])
    anim = animation.FuncAnimation(fig, draw, frames=len(frames), blit=False)
    anim.save(a.out, writer=writer)
    print(f"{a.out}: {len(frames)} frames, t = {frames[0][0]:.3f} .. {frames[-1][0]:.3f} s")


if __name__ == "__main__":
    main()
