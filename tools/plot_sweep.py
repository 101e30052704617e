#!/usr/bin/env python3
"""Plots of a `regolith sweep` folder from its curves.csv and sweep.json (python3-matplotlib, Debian).

usage: plot_sweep.py OUT

Writes into OUT, per grid axis (LABEL = the last part of the axis key):
  recall_vs_LABEL.png     loop recall against the axis value, one curve per modality (3D, KF,
                          3D+KF): the mean over the points with that value (seeds, other axes),
                          error bars one standard error of it; the count of points under each value
  precision_vs_LABEL.png  loop precision on the same axis (it should stay at 1)
"""
import csv
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"3d": "tab:blue", "kf": "tab:purple", "both": "tab:green"}
STYLES = {"3d": ("-", "s", -1), "kf": ("--", "^", 0), "both": (":", "o", 1)}  # line, marker, x nudge
LABELS = {"3d": "3D", "kf": "KF", "both": "3D+KF"}
NAMES = {
    "sun_azimuth_delta_deg": "sun azimuth change vs. first pass [deg]",
    "sun_elevation_deg": "sun elevation of the revisit [deg]",
    "heading_delta_deg": "revisit heading change (crossing angle) [deg]",
    "lateral_offset_m": "revisit lateral offset [m]",
}


def label_of(key):
    return re.sub(r"[^A-Za-z0-9_]", "-", key.split(".")[-1])


def as_number(text):
    try:
        return float(text)
    except ValueError:
        return None


def plot_axis(rows, key, values, out, what):
    numeric = all(as_number(v) is not None for v in values)
    xs = [as_number(v) if numeric else i for i, v in enumerate(values)]
    fig, ax = plt.subplots(figsize=(8, 5))
    span = (max(xs) - min(xs)) if len(xs) > 1 else 1.0
    drawn = False
    for strategy in ("3d", "kf", "both"):
        by_value = {r["value"]: r for r in rows if r["strategy"] == strategy}
        px, mean, err = [], [], []
        for x, v in zip(xs, values):
            r = by_value.get(v)
            if r is None or r[what + "_mean"] == "":
                continue
            px.append(x + STYLES[strategy][2] * 0.008 * span)  # equal curves stay visible
            mean.append(float(r[what + "_mean"]))
            err.append(float(r.get(what + "_stderr") or 0.0))
        if not px:
            continue
        drawn = True
        colour = COLOURS[strategy]
        line, marker, _ = STYLES[strategy]
        ax.errorbar(px, mean, yerr=err, linestyle=line, marker=marker, color=colour, label=LABELS[strategy],
                    linewidth=2, capsize=4)
    if not drawn:
        plt.close(fig)
        return False
    counts = {}
    for r in rows:
        counts[r["value"]] = max(counts.get(r["value"], 0), int(r[what + "_points"] or 0))
    for x, v in zip(xs, values):
        ax.annotate("n=%d" % counts.get(v, 0), (x, -0.08), ha="center", fontsize=8, color="grey")
    ax.set_ylim(-0.12, 1.05)
    ax.set_xticks(xs)
    ax.set_xticklabels(values)
    ax.set_xlabel(NAMES.get(label_of(key), key))
    ax.set_ylabel("loop " + what)
    ax.set_title("loop %s vs. %s (mean over seeds, bars: 1 standard error)" % (what, label_of(key)))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "%s_vs_%s.png" % (what, label_of(key))), dpi=110)
    plt.close(fig)
    return True


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = sys.argv[1]
    with open(os.path.join(out, "sweep.json")) as f:
        sweep = json.load(f)
    with open(os.path.join(out, "curves.csv")) as f:
        curves = list(csv.DictReader(f))
    for axis in sweep["axes"]:
        rows = [r for r in curves if r["axis"] == axis["key"]]
        for what in ("recall", "precision"):
            plot_axis(rows, axis["key"], axis["values"], out, what)
    return 0


if __name__ == "__main__":
    sys.exit(main())
