"""The PNG plots of one run's analyses (``cfdDemAnalyse``)."""
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_voidage_pdf(ax, pdf, label=None, **style):
    ax.plot(pdf.bin_centres, pdf.density, label=label, **style)
    for voidage, name in ((pdf.emulsion_peak, "emulsion"), (pdf.bubble_peak, "bubble")):
        if voidage is not None:
            ax.axvline(voidage, ls=":", color=style.get("color", "k"))
            ax.annotate(f"{name} {voidage:.2f}", (voidage, ax.get_ylim()[1] * 0.9),
                        rotation=90, va="top", ha="right", fontsize=8)
    ax.set_xlabel("voidage [-]")
    ax.set_ylabel("probability density [-]")


def plot_velocity_field(ax, velocity, title=""):
    xx, zz = np.meshgrid(velocity.grid.x, velocity.grid.z)
    ok = velocity.has_particles
    if ok.any():
        ax.quiver(100 * xx[ok], 100 * zz[ok], velocity.ux[ok], velocity.uz[ok], angles="xy")
    ax.set_xlim(100 * velocity.grid.x_edges[0], 100 * velocity.grid.x_edges[-1])
    rows = np.nonzero(ok.any(axis=1))[0]
    top = velocity.grid.z_edges[rows[-1] + 2] if len(rows) and rows[-1] + 2 < len(velocity.grid.z_edges) \
        else velocity.grid.z_edges[-1]
    ax.set_ylim(0, 100 * top)
    ax.set_aspect("equal")
    ax.set_xlabel("x [cm]")
    ax.set_ylabel("height above distributor [cm]")
    ax.set_title(title, fontsize=9)


def plot_bands(ax, bands, scale=1.0, label=None, offset=0.0, **style):
    centres = [100 * b["centre"] + offset for b in bands if b["mean"] is not None]
    means = [scale * b["mean"] for b in bands if b["mean"] is not None]
    errors = [scale * (b["ci95"] or 0.0) for b in bands if b["mean"] is not None]
    ax.errorbar(centres, means, yerr=errors, fmt="o", capsize=4, label=label, **style)
    ax.set_xlabel("band centre, height above distributor [cm]")


def analysis_plots(analysis, out_dir):
    """Write the plots of an :class:`cfddem.analyse.Analysis`; returns the paths."""
    paths = []
    fig, ax = plt.subplots(figsize=(5, 3.5))
    plot_voidage_pdf(ax, analysis.pdf, color="C0")
    ax.set_title("A1 probe voidage PDF")
    paths.append(_save(fig, os.path.join(out_dir, "voidage_pdf.png")))

    fig, ax = plt.subplots(figsize=(4, 7))
    speed = analysis.velocity.mean_particle_speed
    plot_velocity_field(ax, analysis.velocity, "A2 solid velocity, mean particle speed "
                        + ("-" if speed is None else f"{speed:.3g} m/s"))
    paths.append(_save(fig, os.path.join(out_dir, "solid_velocity.png")))

    fig, ax = plt.subplots(figsize=(5, 3.5))
    plot_bands(ax, analysis.diameter_bands, scale=100.0)
    ax.set_ylabel("bubble diameter [cm]")
    ax.set_title("A3 mean bubble diameter (95 % CI)")
    paths.append(_save(fig, os.path.join(out_dir, "bubble_diameter.png")))

    fig, ax = plt.subplots(figsize=(5, 3.5))
    plot_bands(ax, analysis.rise_bands)
    ax.set_ylabel("bubble rise velocity [m/s]")
    ax.set_title("A4 bubble rise velocity (95 % CI)")
    paths.append(_save(fig, os.path.join(out_dir, "bubble_rise_velocity.png")))

    fig, ax = plt.subplots(figsize=(6, 3.5))
    t = analysis.tables
    ends = t.interval_end
    ax.step(ends, np.cumsum(t.coalescences), where="post", label="coalescences")
    ax.step(ends, np.cumsum(t.breakups), where="post", label="break-ups")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("cumulative events")
    ratio = analysis.events["frequency_ratio"]
    ax.set_title("A5 bubble events, ratio " + ("-" if ratio is None else f"{ratio:.3g}"))
    ax.legend()
    paths.append(_save(fig, os.path.join(out_dir, "bubble_events.png")))

    fig, ax = plt.subplots(figsize=(5, 3.5))
    s = analysis.spectrum
    if len(s.frequency):
        ax.semilogy(s.frequency[1:], s.power[1:])
        if s.dominant_frequency is not None:
            ax.axvline(s.dominant_frequency, ls=":", color="k")
            ax.set_title(f"A6 pressure-drop spectrum, peak {s.dominant_frequency:.2f} Hz")
        ax.set_xlim(0, min(50.0, s.frequency[-1]))
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("PSD [Pa^2/Hz]")
    paths.append(_save(fig, os.path.join(out_dir, "pressure_spectrum.png")))

    frames = analysis.frames
    if frames:
        chosen = np.unique(np.linspace(0, len(frames) - 1, min(4, len(frames))).round().astype(int))
        fig, axes = plt.subplots(1, len(chosen), figsize=(2.2 * len(chosen) + 1, 6), squeeze=False)
        grid = analysis.run.grid
        k0 = len(analysis.run.snapshot_time) - len(frames)
        extent = [100 * grid.x_edges[0], 100 * grid.x_edges[-1], 100 * grid.z_edges[0], 100 * grid.z_edges[-1]]
        for ax, i in zip(axes[0], chosen):
            image = ax.imshow(analysis.run.voidage[k0 + i], origin="lower", extent=extent,
                              vmin=0.3, vmax=1.0, cmap="viridis", aspect="equal")
            if frames[i].labels.any():
                ax.contour(100 * grid.x, 100 * grid.z, (frames[i].labels > 0).astype(float),
                           levels=[0.5], colors="r", linewidths=0.8)
            ax.set_title(f"t = {frames[i].time:.3g} s\n{len(frames[i].bubbles)} bubbles", fontsize=8)
            ax.set_xlabel("x [cm]")
        axes[0][0].set_ylabel("height above distributor [cm]")
        fig.colorbar(image, ax=axes[0].tolist(), label="voidage", shrink=0.6)
        fig.savefig(os.path.join(out_dir, "bubble_snapshots.png"), dpi=110)
        plt.close(fig)
        paths.append(os.path.join(out_dir, "bubble_snapshots.png"))
    return paths
