#!/usr/bin/python3
"""Figures 1 and 2 of Pähtz et al. (GRL 2015) from a `saltation reproduce` results folder.

Reads <folder>/fits.json (written by `saltation reproduce`) and the ensemble files it
names, and writes fig1.png/pdf and fig2.png/pdf into the folder (model.md §10). Run with
Debian's /usr/bin/python3 (matplotlib and h5py from Debian's packages).

    /usr/bin/python3 scripts/plot_figures.py results/paper-reproduction
"""
import json
import pathlib
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

G = 9.81


def cumulative_trapezoid(y, x):
    out = np.zeros_like(y)
    out[1:] = np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(x))
    return out


def mass_and_flux(f, sel, point):
    """Ensemble-mean M(t), Q(t) of a selection. A transport base is not a recorded series: it
    is the counting family interpolated linearly in the offset at its height Delta_b
    (docs/transport-base.md), as the analysis does per sample."""
    if "transport_base" not in point:
        return f[f"/timeseries/M_{sel}"][()], f[f"/timeseries/Q_{sel}"][()]
    names = f["/timeseries"].attrs["selections"]
    names = (names.decode() if isinstance(names, bytes) else names).split(",")
    family = sorted((offset_of(n), n) for n in names if offset_of(n) is not None)
    k = np.array([x for x, _ in family])
    x = min(max(point["transport_base"]["height"], k[0]), k[-1])
    hi = min(max(1, int(np.searchsorted(k, x))), len(k) - 1)
    w = (x - k[hi - 1]) / (k[hi] - k[hi - 1])
    a, b = family[hi - 1][1], family[hi][1]
    m = (1 - w) * f[f"/timeseries/M_{a}"][()] + w * f[f"/timeseries/M_{b}"][()]
    q = (1 - w) * f[f"/timeseries/Q_{a}"][()] + w * f[f"/timeseries/Q_{b}"][()]
    return m, q


def figure1(folder, fits, point, name="fig1"):
    sel = fits["selection"]
    with h5py.File(folder / point["ensemble_file"], "r") as f:
        t = f["/timeseries/time"][()]
        m, q = mass_and_flux(f, sel, point)
        v = np.divide(q, m, out=np.zeros_like(q), where=m > 0)
    ms, vs, qs = point["M_s"]["value"], point["V_s"]["value"], point["Q_s"]["value"]
    fig, ax = plt.subplots(figsize=(6.0, 4.2))
    ax.plot(t, m / ms, "k--", label=r"$M/M_s$")
    ax.plot(t, v / vs, "k-.", label=r"$V/V_s$")
    ax.plot(t, q / qs, "k-", label=r"$Q/Q_s$")
    fit = point["saturation_fit"]
    if fit.get("status") in ("converged", "overshoots", "converged_from_above"):
        sign = 1.0 if fit["status"] == "converged_from_above" else -1.0  # the approach from above
        x = cumulative_trapezoid(v, t)
        window = (t >= fit["window_t_start"]) & (t <= fit["window_t_end"])
        qs_fit, x0, ls = fit["Q_s"]["value"], fit["x0"]["value"], fit["L_s"]["value"]
        model = qs_fit * (1.0 + sign * np.exp(-(x[window] - x0) / ls)) / qs
        step = max(1, window.sum() // 25)
        ax.plot(t[window][::step], model[::step], "rx", ms=5,
                label=rf"Eq. (5) fit, $L_s$ = {1e3 * ls:.1f} mm"
                + {"converged": "", "converged_from_above": " (from above)"}.get(fit["status"], " (overshoots)"))
    ax.axhline(1.0, color="0.7", lw=0.8)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("normalised value [-]")
    ax.set_title(rf"$u_*$ = {point['shear_velocity']:.2f} m/s, {fits['samples']} samples, "
                 f"'above the bed' = {sel}", fontsize=9)
    # The launched grains are fast while M is still small, so V/V_s starts far above 1;
    # show that start without letting it flatten the approach to saturation.
    top = np.nanmax(np.concatenate([m / ms, v / vs, q / qs]))
    ax.set_ylim(0, min(3.0, max(1.6, 1.05 * top)))
    ax.legend(loc="lower right")
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(folder / f"{name}.{ext}", dpi=150)
    plt.close(fig)


def step_response_points(fits):
    """The step response's converged L_s (issue 27 §3): u*, L_s, bootstrap low/high, V_s."""
    rows = []
    for p in fits.get("step_response", []):
        f = p["saturation_fit"]
        if f.get("status") not in ("converged", "converged_from_above"):
            continue
        b = f.get("bootstrap", {})
        ok = b.get("status") == "ok"
        rows.append((p["shear_velocity"], f["L_s"]["value"], b["low"] if ok else np.nan, b["high"] if ok else np.nan,
                     p["V_s"]["value"]))
    return np.array(rows).reshape(-1, 5)


def lines_of(sweep, descent_lines=None):
    """a, b, c, alpha of the u* > 4 u_t lines: the sweep's, or those under the descent's u_t."""
    if descent_lines is None:
        return ({k: sweep[k]["value"] for k in ("a", "b", "c", "alpha") if sweep.get(k)})
    out = {}
    par = lambda line, k: (descent_lines.get(line, {}).get("parameters") or {}).get(k)
    for key, line, k in (("a", "affine", "a"), ("b", "affine", "b"), ("c", "proportional", "c"),
                         ("alpha", "velocity", "alpha")):
        if par(line, k):
            out[key] = par(line, k)["value"]
    return out


def figure2(folder, fits, name="fig2", descent_lines=None):
    """Figure 2. With descent_lines (fits.json's threshold.lines_under_descent_u_t, issue 27 §5),
    the axis and the u* > 4 u_t lines use the descent's u_t instead of the Q_s law's."""
    sweep = fits["sweep"]
    ut = sweep["u_t"]["value"] if sweep.get("u_t") else float("nan")
    ut_source = r"from $Q_s = A(u_*^2 - u_t^2)$"
    if descent_lines is not None:
        ut, ut_source = descent_lines["u_t"], "half of the descent's samples sustain transport"
    lines = lines_of(sweep, descent_lines)
    # Without a threshold (too few points near it, e.g. the quick preset) plot against u*.
    scale = ut if np.isfinite(ut) else 1.0
    pts = [p for p in fits["points"] if p["saturation_fit"].get("status") in ("converged", "converged_from_above")]
    if not pts:
        pts_note = "no converged L_s fit"
        fig, ax = plt.subplots(figsize=(6.0, 4.5))
        ax.text(0.5, 0.5, pts_note, ha="center", va="center", transform=ax.transAxes)
        for ext in ("png", "pdf"):
            fig.savefig(folder / f"{name}.{ext}", dpi=150)
        plt.close(fig)
        return
    u = np.array([p["shear_velocity"] for p in pts])
    ls = np.array([p["saturation_fit"]["L_s"]["value"] for p in pts])
    lo = np.array([p["saturation_fit"]["L_s"]["ci_low"] for p in pts])
    hi = np.array([p["saturation_fit"]["L_s"]["ci_high"] for p in pts])
    boot = [p["saturation_fit"].get("bootstrap") for p in pts]
    # L_s against V_s^2/g (the paper's inset) is a panel of its own, to the right: drawn inside
    # the main axes it hid the points at low u*, where L_s from above is large.
    fig, (ax, inset) = plt.subplots(1, 2, figsize=(9.0, 4.5), gridspec_kw={"width_ratios": [2, 1]})
    # A fit on a nearly flat, noisy curve can have an interval many orders wider than L_s:
    # such points are drawn open, without that bar (it would only run off the axes).
    bounded = (hi - lo) < 3 * np.nanmax(ls)
    yerr = 1e3 * np.vstack([ls - lo, hi - ls])
    # Q approaching Q_s from above (model.md §9, the opposite-sign fit): its own marker.
    above = np.array([p["saturation_fit"]["status"] == "converged_from_above" for p in pts])
    for k, fmt, label in ((bounded & ~above, "ko", "DEM, 95 % fit interval"),
                          (bounded & above, "k^", "DEM, Q from above, 95 % fit interval")):
        if k.any():
            ax.errorbar(u[k] / scale, 1e3 * ls[k], yerr=yerr[:, k], fmt=fmt, capsize=3, label=label)
    if (~bounded).any():
        ax.plot(u[~bounded] / scale, 1e3 * ls[~bounded], "o", mfc="white", mec="k",
                label="DEM, fit interval unbounded")
    has_boot = np.array([bool(b) and b.get("status") == "ok" for b in boot])
    if has_boot.any():
        blo = np.array([b["low"] if ok else np.nan for b, ok in zip(boot, has_boot)])
        bhi = np.array([b["high"] if ok else np.nan for b, ok in zip(boot, has_boot)])
        k = has_boot
        ax.errorbar(u[k] / scale * 1.01, 1e3 * ls[k], yerr=1e3 * np.vstack([ls[k] - blo[k], bhi[k] - ls[k]]),
                    fmt="none", ecolor="0.6", capsize=2, label="95 % bootstrap over samples")
    top = np.nanmax(np.where(bounded, hi, ls))
    if has_boot.any():
        top = max(top, np.nanmax(np.where(has_boot & (bhi < 3 * np.nanmax(ls)), bhi, ls)))
    # The step response from the next lower u*'s saturated states (issue 27 §3): a second series.
    steps = step_response_points(fits)
    if len(steps):
        su, sl, slo, shi = steps[:, 0], steps[:, 1], steps[:, 2], steps[:, 3]
        # A percentile interval may leave out its own point estimate: such a bar ends at the point.
        err = 1e3 * np.maximum(0, np.vstack([sl - np.where(np.isfinite(slo), slo, sl),
                                             np.where(np.isfinite(shi), shi, sl) - sl]))
        ax.errorbar(su / scale * 0.99, 1e3 * sl, yerr=err, fmt="s", color="tab:red", mfc="white", capsize=2,
                    label="step response from the next lower $u_*$, 95 % bootstrap")
        top = max(top, np.nanmax(np.where(shi < 3 * np.nanmax(ls), shi, sl)))
    ax.set_ylim(0, 1.1e3 * top)
    uu = np.linspace(4 * ut, max(u.max(), 4 * ut) * 1.02, 100) if np.isfinite(ut) else u
    if "a" in lines and "b" in lines:
        a, b = lines["a"], lines["b"]
        ax.plot(uu / ut, 1e3 * (a * uu ** 2 / G - b), "k--",
                label=rf"$L_s = a u_*^2/g - b$, a = {a:.2f}, b = {1e3 * b:.1f} mm")
    if "c" in lines:
        c = lines["c"]
        ax.plot(uu / ut, 1e3 * c * uu ** 2 / G, "k:", label=rf"$L_s = c u_*^2/g$, c = {c:.2f}")
    ax.set_xlabel(r"$u_*/u_t$ [-]" + rf"  ($u_t$ = {ut:.3f} m/s, {ut_source})" if np.isfinite(ut)
                  else r"$u_*$ [m/s]  ($u_t$ not determined: the lines need it)")
    ax.set_ylabel(r"saturation length $L_s$ [mm]")
    # Below the axes: inside, the legend hid points whatever corner it took.
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize=8, frameon=False)
    fig.subplots_adjust(bottom=0.27, wspace=0.3)
    vs = np.array([p["V_s"]["value"] for p in pts])
    # The same markers as the main panel; points without a bounded interval are left out here.
    for k, fmt in ((bounded & ~above, "ko"), (bounded & above, "k^")):
        if k.any():
            inset.errorbar(vs[k] ** 2 / G * 1e3, 1e3 * ls[k], yerr=yerr[:, k], fmt=fmt, ms=4, capsize=2)
    if len(steps):
        inset.plot(steps[:, 4] ** 2 / G * 1e3, 1e3 * steps[:, 1], "s", color="tab:red", mfc="white", ms=4)
    if "alpha" in lines:
        al = lines["alpha"]
        xx = np.linspace(0, (vs ** 2 / G).max() * 1.05, 50)
        inset.plot(xx * 1e3, 1e3 * al * xx, "k-", lw=0.8, label=rf"$\alpha$ = {al:.2f} (fit to $u_* > 4 u_t$)")
        inset.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), fontsize=8, frameon=False)
    inset.set_ylim(ax.get_ylim())
    inset.set_xlabel(r"$V_s^2/g$ [mm]")
    inset.set_ylabel(r"$L_s$ [mm]")
    inset.set_title(r"$L_s = \alpha V_s^2/g$ (Fig. 2 inset)", fontsize=9)
    ax.set_title(f"'above the bed' = {fits['selection']}", fontsize=9)
    for ext in ("png", "pdf"):
        fig.savefig(folder / f"{name}.{ext}", dpi=150)
    plt.close(fig)

# fig_profiles (issue 12 §2): the saturated vertical profiles, where the saltation layer starts.
PROFILE_SHEAR_VELOCITIES = (0.5, 0.8, 1.2, 1.8)  # [m/s] drawn when the sweep has them
# Below this density [kg/m^3] a bin holds a grain centre in well under 1 % of the plateau's
# profiles (one grain in a 0.5 d bin of the paper's box is ~1 kg/m^3): <v_x> there is noise.
PROFILE_MIN_DENSITY = 1e-2
PROFILE_ZOOM_DIAMETERS = 15.0  # [d] the lower row: the dense layer is 2-3 d thick (model.md §8.1)
PROFILE_TOP_MASS_FRACTION = 0.005  # the upper row ends where all but 0.5 % of the mass above h is
PROFILE_DEFINITION_STYLES = ("--", ":", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 3)), (0, (8, 3)))


def _profile_mean_diameter(fits):
    for line in fits["config"].splitlines():
        key, _, value = line.partition("=")
        if key.strip() == "mean_diameter":
            return float(value)
    raise KeyError("fits.json config has no grains.mean_diameter")


def _profile_definition_heights(f, begin_time):
    """Plateau means of every bed-height series the file holds: {definition: h [m]}."""
    t = f["/timeseries/time"][()]
    late = t >= begin_time
    out = {}
    for name in sorted(f["/timeseries"]):
        if not name.startswith("bed_height_"):
            continue
        ds = f["/timeseries/" + name]
        units = ds.attrs.get("units", b"")
        units = units.decode() if isinstance(units, bytes) else str(units)
        if units != "m":  # e.g. the round-off flag of the wind-based height
            continue
        out[name[len("bed_height_"):]] = float(np.mean(ds[()][late]))
    return out


def figure_profiles(folder, fits):
    """fig_profiles.png/pdf: saturated rho (log), <v_x>, rho<v_x> and u against (z - h)/d for
    several u*, with the height of every counting definition the ensemble file records. Top
    row: the whole transport layer; bottom row: the first PROFILE_ZOOM_DIAMETERS above h,
    where the dense layer and the definitions' heights are."""
    d = _profile_mean_diameter(fits)
    points = sorted(fits["points"], key=lambda p: p["shear_velocity"])
    wanted = [p for p in points if any(abs(p["shear_velocity"] - u) < 1e-9 for u in PROFILE_SHEAR_VELOCITIES)]
    if len(wanted) < 2:  # e.g. the quick preset: draw what it ran, at most four
        wanted = points[:: max(1, int(np.ceil(len(points) / 4)))]
    curves = []
    for p in wanted:
        with h5py.File(folder / p["ensemble_file"], "r") as f:
            if "profiles_saturated" not in f:
                print(f"fig_profiles: {p['ensemble_file']} has no saturated profile (reduced before "
                      "issue 12, or no profile in the plateau window); u* = "
                      f"{p['shear_velocity']:.2f} m/s left out")
                continue
            g = f["/profiles_saturated"]
            n = int(f.attrs["samples"])
            h = float(g.attrs["bed_height"])
            c = {"u": p["shear_velocity"], "n": n, "zeta": (f["/profiles/z"][()] - h) / d,
                 "window": (float(g.attrs["first_profile_time"]), float(g.attrs["last_profile_time"]),
                            int(g.attrs["profiles"])),
                 "heights": {k: (v - h) / d for k, v in
                             _profile_definition_heights(f, float(g.attrs["begin_time"])).items()}}
            for q in ("density", "momentum", "wind"):
                c[q] = g[q][()]
                # The band is the standard error of the sample mean.
                c[q + "_se"] = f["/profiles_saturated_std/" + q][()] / np.sqrt(n)
        curves.append(c)
    if not curves:
        print("fig_profiles: no ensemble file has a saturated profile: not drawn")
        return False

    fig, axes = plt.subplots(2, 4, figsize=(11.0, 8.0), sharey="row", sharex="col")
    colors = plt.cm.viridis(np.linspace(0.0, 0.85, len(curves)))
    definitions = sorted({k for c in curves for k in c["heights"]})
    styles = {name: PROFILE_DEFINITION_STYLES[k % len(PROFILE_DEFINITION_STYLES)] for k, name in enumerate(definitions)}
    top = PROFILE_ZOOM_DIAMETERS
    for c, color in zip(curves, colors):
        zeta, rho = c["zeta"], c["density"]
        occupied = rho > PROFILE_MIN_DENSITY
        # Empty bins break the lines (on the log axis they would be spikes to zero).
        rho_drawn = np.where(occupied, rho, np.nan)
        vx = np.where(occupied, c["momentum"] / np.where(occupied, rho, 1.0), np.nan)
        label = rf"$u_*$ = {c['u']:.2f} m/s"
        # The top of the transport layer: where all but PROFILE_TOP_MASS_FRACTION of the mass above h is.
        above = zeta > 0
        mass = np.cumsum(np.where(above, rho, 0.0))
        if mass[-1] > 0:
            top = max(top, zeta[np.searchsorted(mass, (1.0 - PROFILE_TOP_MASS_FRACTION) * mass[-1])])
        for row in axes:
            for ax, y, se in ((row[0], rho_drawn, c["density_se"]), (row[2], c["momentum"], c["momentum_se"]),
                              (row[3], c["wind"], c["wind_se"])):
                ax.plot(y, zeta, color=color, lw=1.0, label=label if ax is axes[0][0] else None)
                ax.fill_betweenx(zeta, y - se, y + se, color=color, alpha=0.2, lw=0)
            row[1].plot(vx, zeta, color=color, lw=1.0)
            for name, height in c["heights"].items():
                for ax in row:
                    ax.axhline(height, color=color, lw=0.8, ls=styles[name])
    for row in axes:
        row[0].set_xscale("log")
        row[0].set_xlim(PROFILE_MIN_DENSITY, None)
        for ax in row:
            ax.axhline(0.0, color="0.6", lw=0.6)
            ax.grid(alpha=0.3, lw=0.5)
        row[0].set_ylabel(r"$(z - h)/d$  ($h$: the dynamics' bed height)")
    axes[0][0].set_ylim(-5.0, 1.05 * top)
    axes[1][0].set_ylim(-5.0, PROFILE_ZOOM_DIAMETERS)
    axes[1][0].set_xlabel(r"$\rho$ [kg/m$^3$]")
    axes[1][1].set_xlabel(r"$\langle v_x \rangle = \rho\langle v_x\rangle/\rho$ [m/s]")
    axes[1][2].set_xlabel(r"$\rho \langle v_x \rangle$ [kg/(m$^2$ s)]")
    axes[1][3].set_xlabel(r"wind $u$ [m/s]")
    handles, labels = axes[0][0].get_legend_handles_labels()
    for name in definitions:
        handles.append(plt.Line2D([], [], color="k", lw=0.8, ls=styles[name]))
        labels.append(f"h: {name}")
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 5), fontsize=8, frameon=False)
    c0 = curves[0]
    fig.suptitle(f"Saturated profiles: each sample averaged over the plateau window (profiles at "
                 f"t = {c0['window'][0]:.3g}..{c0['window'][1]:.3g} s, {c0['window'][2]} per sample), then over "
                 f"{c0['n']} samples; bands ±1 s.e.; bottom: the first {PROFILE_ZOOM_DIAMETERS:g} d", fontsize=9)
    fig.tight_layout(rect=(0, 0.05, 1, 0.97))
    for ext in ("png", "pdf"):
        fig.savefig(folder / f"fig_profiles.{ext}", dpi=150)
    plt.close(fig)
    return True


def offset_of(selection):
    """k of an 'above_<k>d' selection of the counting family, else None."""
    if selection.startswith("above_") and selection.endswith("d"):
        try:
            return float(selection[len("above_"):-1])
        except ValueError:
            return None
    return None


def nearest_point(table, u):
    pts = [p for p in table["points"] if abs(p["shear_velocity"] - u) < 1e-9]
    return pts[0] if pts else None


def figure_counting(folder, fits, shear_velocities=(1.2, 1.8)):
    """fig_counting: M_s, V_s, L_s at two u* and mu, alpha, u_t against the counting offset
    Delta (model.md §8.1), with 95 % intervals; the transport base of each u* marked."""
    family = sorted(((offset_of(t["selection"]), t) for t in fits["tables"] if offset_of(t["selection"]) is not None),
                    key=lambda x: x[0])
    if len(family) < 2:
        return False
    # The quick preset may lack 1.2 and 1.8 m/s: then its two strongest winds.
    available = sorted({p["shear_velocity"] for p in family[0][1]["points"]})
    us = [u for u in shear_velocities if u in available] or available[-2:]
    k = np.array([x for x, _ in family])
    fig, axes = plt.subplots(2, 3, figsize=(11.0, 6.4))
    colours = ["tab:blue", "tab:red", "tab:green", "tab:purple"]

    def est(e, scale=1.0):
        if not e or not isinstance(e.get("value"), (int, float)):
            return np.nan, np.nan, np.nan
        lo = e.get("ci_low") if isinstance(e.get("ci_low"), (int, float)) else np.nan
        hi = e.get("ci_high") if isinstance(e.get("ci_high"), (int, float)) else np.nan
        return scale * e["value"], scale * lo, scale * hi

    def draw(ax, values, colour, label, offset=0.0):
        v = np.array(values, dtype=float)
        ok = np.isfinite(v[:, 0])
        if not ok.any():
            return
        err = np.vstack([v[ok, 0] - v[ok, 1], v[ok, 2] - v[ok, 0]])
        err = np.where(np.isfinite(err), err, 0.0)
        ax.errorbar(k[ok] + offset, v[ok, 0], yerr=err, fmt="o-", color=colour, ms=4, capsize=2, label=label)

    for i, u in enumerate(us):
        c = colours[i % len(colours)]
        pts = [nearest_point(t, u) for _, t in family]
        draw(axes[0, 0], [est(p["M_s"]) if p else (np.nan,) * 3 for p in pts], c, f"u* = {u:.2f} m/s")
        draw(axes[0, 1], [est(p["V_s"]) if p else (np.nan,) * 3 for p in pts], c, f"u* = {u:.2f} m/s")
        ls = []
        for p in pts:
            f = p["saturation_fit"] if p else {}
            b = f.get("bootstrap", {})
            if f.get("status") == "converged" and b.get("status") == "ok":
                ls.append((1e3 * f["L_s"]["value"], 1e3 * b["low"], 1e3 * b["high"]))
            elif f.get("status") == "converged":
                ls.append(est(f["L_s"], 1e3))
            else:
                ls.append((np.nan,) * 3)
        draw(axes[0, 2], ls, c, f"u* = {u:.2f} m/s")
        tb = [t for t in fits["tables"] if t["selection"] == "transport_base"]
        p = nearest_point(tb[0], u) if tb else None
        if p and p.get("transport_base"):
            for ax in axes[0]:
                ax.axvline(p["transport_base"]["height"], color=c, ls=":", lw=1)
    draw(axes[1, 0], [est(t["sweep"].get("mu")) for _, t in family], "k", r"$\mu$")
    draw(axes[1, 1], [est(t["sweep"].get("alpha")) for _, t in family], "k", r"$\alpha$")
    draw(axes[1, 2], [est(t["sweep"].get("u_t")) for _, t in family], "k", r"$u_t$")
    labels = [r"$M_s$ [kg/m$^2$]", r"$V_s$ [m/s]", r"$L_s$ [mm] (bootstrap 95 %)", r"$\mu$ [-]",
              r"$\alpha$ [-] ($u_* > 4u_t$)", r"$u_t$ [m/s]"]
    for ax, lab in zip(axes.flat, labels):
        ax.set_xlabel(r"counting offset $\Delta$ above $h$ [d]")
        ax.set_ylabel(lab)
    axes[0, 0].legend(fontsize=8)
    fig.suptitle("Counting only grains above h + Δ (h: the dynamics' bed height); dotted: the transport base "
                 "per u*; bars: 95 % intervals", fontsize=9)
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(folder / f"fig_counting.{ext}", dpi=150)
    plt.close(fig)
    return True


# fits.json's format_version (lib/reproduction/analysis_plan.hpp, kFitsFormatVersion). 2 named
# a relaxation rate's intervals fit_ci_* (the fit's) and bootstrap_* (over samples); 1 (no
# format_version, e.g. the committed results of before issue 29) differs only there, and no
# figure reads those, so both are drawn. A newer file is refused by name.
FITS_FORMAT_VERSIONS = (1, 2)


def main():
    folder = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "results/paper-reproduction")
    fits = json.loads((folder / "fits.json").read_text())
    version = fits.get("format_version", 1)
    if version not in FITS_FORMAT_VERSIONS:
        sys.exit(f"plot_figures.py: {folder / 'fits.json'} has format_version {version}; this script reads "
                 f"{', '.join(map(str, FITS_FORMAT_VERSIONS))} (update the checkout, or rerun "
                 f"`saltation reproduce --analysis-only` with this one)")
    written = []
    # Fig. 1 and 2 for the default "above the bed" (fig1, fig2) and for each of
    # figure_selections (fig1_<sel>, fig2_<sel>), model.md §10 and issue 12 §6.
    tables = {t["selection"]: t for t in fits.get("tables", [])}
    jobs = [(fits, "")] + [(dict(tables[s], samples=fits["samples"]), "_" + s)
                           for s in fits.get("figure_selections", []) if s in tables]
    for table, suffix in jobs:
        target = fits.get("figure1_shear_velocity", 1.2)
        fig1 = [p for p in table["points"] if abs(p["shear_velocity"] - target) < 1e-9]
        if not fig1:  # the quick preset may not have u* = 1.2: use the strongest wind it ran
            fig1 = [max(table["points"], key=lambda p: p["shear_velocity"])]
        figure1(folder, table, fig1[0], "fig1" + suffix)
        figure2(folder, table, "fig2" + suffix)
        written += [f"fig1{suffix}", f"fig2{suffix}"]
    # Figure 2 under the descent's u_t (issue 27 §5), beside the Q_s law's.
    descent_lines = (fits.get("threshold") or {}).get("lines_under_descent_u_t")
    if descent_lines:
        figure2(folder, fits, "fig2_descent_u_t", descent_lines)
        written.append("fig2_descent_u_t")
    if figure_counting(folder, fits):
        written.append("fig_counting")
    if figure_profiles(folder, fits):
        written.append("fig_profiles")
    if fits.get("threshold"):
        from threshold_figure import figure_threshold  # scripts/threshold_figure.py, beside this file
        figure_threshold(folder, fits["threshold"])
        written.append("fig_threshold")
    print(f"wrote {folder}/" + ", ".join(f"{w}.png/pdf" for w in written))


if __name__ == "__main__":
    main()
