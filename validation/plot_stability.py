#!/usr/bin/python3
"""Draws the GZ curve written by `bhydro stability`: plot_stability.py FILE.json FILE.png"""
import json
import math
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # say so: the caller reports the failure
    sys.exit("plot_stability.py: matplotlib is not available (%s)" % e)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        r = json.load(f)
    heel, gz = r["heel_deg"], r["gz"]
    fig, ax = plt.subplots(figsize=(7.5, 4.4))
    ax.plot(heel, gz, "-", lw=1.6, color="C0", label="GZ (free sinkage and trim)")
    ax.axhline(0.0, color="k", lw=0.6)
    gm = r.get("gm")
    if gm is not None:
        x = [0.0, 57.2958]  # GM at one radian
        ax.plot(x, [0.0, gm], ":", color="C2", lw=1.0, label="GM = %.3f m (slope at 1 rad)" % gm)
    eq = r["equilibrium"]
    ax.plot([eq["heel_deg"]], [0.0], "o", color="C3", label="equilibrium %.2f deg, sinkage %.3f m" % (eq["heel_deg"], eq["sinkage"]))
    df = r.get("downflooding_angle_deg")
    if df is not None:
        ax.axvline(df, color="C1", ls="--", lw=1.0, label="downflooding %.1f deg (%s)" % (df, r.get("downflooding_opening", "")))
    lines = []
    for c in r.get("criteria", []):
        v = c["value"]
        lines.append("%s %s: %s (>= %g)" % ("pass" if c["pass"] else "FAIL", c["name"], "-" if v is None else "%.3f" % v, c["required"]))
    ax.text(0.99, 0.02, "\n".join(lines), transform=ax.transAxes, ha="right", va="bottom", fontsize=7,
            family="monospace", bbox=dict(facecolor="white", alpha=0.8, lw=0.3))
    ax.set_ylim(min(min(gz), 0.0) * 1.1 - 0.01, max(max(gz), 0.0) * 1.15 + 0.01)
    ax.set_xlim(min(heel), max(heel))
    cond = r.get("method", "intact")
    flooded = ", ".join(r.get("flooded", []))
    ax.set_title("%s: %s%s" % (r.get("body", ""), cond, (" (" + flooded + ")") if flooded else ""), fontsize=10)
    ax.set_xlabel("heel (deg)")
    ax.set_ylabel("GZ (m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=90)
    plt.close(fig)


if __name__ == "__main__":
    main()
