"""Figure set-up and saving shared by every plot: Agg backend (no display),
each figure written as NAME.png and NAME.svg."""
import os
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FORMATS = ("png", "svg")


def new(rows=1, cols=1, title=None):
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.3 * rows), squeeze=False,
                             constrained_layout=True)
    if title:
        fig.suptitle(textwrap.fill(title, 40 * cols), fontsize=8)
    return fig, axes


def save(fig, out_dir, name):
    """Writes out_dir/name.png and .svg; returns the paths."""
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for ext in FORMATS:
        path = os.path.join(out_dir, f"{name}.{ext}")
        fig.savefig(path, dpi=110)
        paths.append(path)
    plt.close(fig)
    return paths
