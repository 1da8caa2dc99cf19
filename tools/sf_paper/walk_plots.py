"""The walking figures' panels (matplotlib), shared by tests/hil/test_fig1*.py and `make run`:
F_perp against F_par of all stance samples with the quartile lines of F_par / F_perp
(paper Figs. 14-16), and a foot's normal and tangential force over time (Fig. 13)."""
import numpy as np

from .results import LEGS

COLORS = {"standard": "tab:blue", "terrain_aware": "tab:red"}


def label(mode):
    return mode.replace("_", "-")


def scatter_panel(ax, forces, stats, mode, title=None):
    """F_perp (x) against F_par (y) of every stance sample of all feet, with the lines
    F_par = q F_perp of the ratio's quartiles (dashed) and median (solid)."""
    par = np.concatenate([forces[l]["par_n"] for l in LEGS])
    perp = np.concatenate([forces[l]["perp_n"] for l in LEGS])
    ax.scatter(perp, par, s=1, alpha=0.25, color=COLORS[mode], rasterized=True)
    top = float(np.percentile(perp, 99.5)) if perp.size else 1.0
    xs = np.array([0.0, top])
    for key, style in (("p25", "--"), ("median", "-"), ("p75", "--")):
        if stats[key] is not None:
            ax.plot(xs, stats[key] * xs, "k" + style, lw=1,
                    label=f"{key} {stats[key]:.3f}")
    ax.set_xlabel("F_perp [N]")
    ax.set_ylabel("F_par [N]")
    ax.set_title(title or label(mode), fontsize=9)
    ax.legend(fontsize=7, loc="upper left")


def force_time_panel(ax, forces, leg, mode, fell_at_s=None):
    """One foot's normal and absolute tangential force over time."""
    f = forces[leg]
    ax.plot(f["t_s"], f["perp_n"], ".", ms=1.5, color="tab:gray", label="F_perp")
    ax.plot(f["t_s"], f["par_n"], ".", ms=1.5, color=COLORS[mode], label="|F_par|")
    if fell_at_s is not None:
        ax.axvline(fell_at_s, color="k", ls=":", lw=1, label=f"fell {fell_at_s:.1f} s")
    ax.set_ylabel(f"{leg} force [N]")
    ax.set_title(label(mode), fontsize=9)
    ax.legend(fontsize=7, loc="upper right", markerscale=5)
