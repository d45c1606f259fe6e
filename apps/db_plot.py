#!/usr/bin/python3
"""Plots a bullet-hydro JSON database (what `bhydro db plot` writes first): db_plot.py DB.json DIR

One PNG per body and quantity: the diagonal added mass A_ii(w) and damping B_ii(w), the
excitation magnitude |X_i(w)| per heading and, when present, the RAO magnitude, each a 2 x 3 grid
of the six dofs. The units are those of docs/file-formats.md#json (SI, per unit wave amplitude).
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

DOFS = ["surge", "sway", "heave", "roll", "pitch", "yaw"]


def grid(title, omega, curves_per_dof, ylabel, out_png):
    fig, axes = plt.subplots(2, 3, figsize=(12, 6), squeeze=False)
    for i, dof in enumerate(DOFS):
        ax = axes[i // 3][i % 3]
        for label, values in curves_per_dof[i]:
            ax.plot(omega, values, "-", lw=1.3, label=label)
        ax.set_title(dof, fontsize=10)
        ax.set_xlabel("omega (rad/s)")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        if len(curves_per_dof[i]) > 1:
            ax.legend(fontsize=7)
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    fig.savefig(out_png, dpi=80)
    plt.close(fig)
    print("wrote " + out_png)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: db_plot.py DB.json DIR")
    with open(sys.argv[1]) as f:
        db = json.load(f)
    out = sys.argv[2]
    os.makedirs(out, exist_ok=True)
    omega = db["omega"]
    bodies = db.get("bodies", [{"name": "body1"}])
    headings = db["heading_deg"]
    for b, body in enumerate(bodies):
        name = body.get("name") or "body%d" % (b + 1)
        o = 6 * b

        def diagonal(key):
            return [[(name, [m[o + i][o + i] for m in db[key]])] for i in range(6)]

        grid(name + ": added mass A_ii", omega, diagonal("added_mass"), "kg, kg m^2", os.path.join(out, "%s_added_mass.png" % name))
        grid(name + ": radiation damping B_ii", omega, diagonal("damping"), "kg/s, kg m^2/s", os.path.join(out, "%s_damping.png" % name))
        for key, label, unit in (("excitation", "excitation |X_i|", "N/m, N m/m"), ("rao", "RAO |xi_i|", "m/m, rad/m")):
            if key not in db:
                continue
            re, im = db[key]["re"], db[key]["im"]
            curves = [[("%g deg" % headings[h], [math.hypot(re[h][w][o + i], im[h][w][o + i]) for w in range(len(omega))])
                       for h in range(len(headings))] for i in range(6)]
            grid(name + ": " + label, omega, curves, unit, os.path.join(out, "%s_%s.png" % (name, key)))


if __name__ == "__main__":
    main()
