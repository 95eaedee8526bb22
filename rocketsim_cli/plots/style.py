"""Common figure set-up: Agg backend, a corner note with the program version."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from rocketsim_cli import __version__  # noqa: E402


def new_figure(*args, **kwargs):
    fig, ax = plt.subplots(*args, **kwargs)
    return fig, ax


def finish(fig, path, label: str = ""):
    from rocketsim_cli.io.atomic import atomic_path

    fig.text(0.995, 0.005, f"{label}  rocketsim {__version__}".strip(), ha="right", va="bottom", fontsize=7,
             color="0.4")
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120, format=str(path).rsplit(".", 1)[-1])
    plt.close(fig)
