"""Figure files: :func:`rotorcue.plots.save` writes what matplotlib draws, pixel for pixel,
though it makes only the log ticks that lie in the view."""

import matplotlib

matplotlib.use("Agg")  # this test renders to files only

import matplotlib.image
import matplotlib.pyplot as plt
import numpy as np

from rotorcue import plots
from rotorcue.cueing.parameters import load_washout
from rotorcue.omct.run import run_omct


def _by_matplotlib(axes, path):
    """The figure written as matplotlib writes it (its own log locators), with the same layout
    steps as :func:`rotorcue.plots.save`."""
    fig = np.ravel(axes)[0].figure
    fig.tight_layout()
    fig.set_layout_engine(None)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _figures():
    """A Bode figure of three tests (log gains over half a decade to four, a shared log frequency axis)
    and a panel with an inverted log axis spanning eight decades."""
    rows = run_omct(load_washout("srs_reference"), tests=[2, 6, 7], method="analytic")
    yield lambda: plots.draw_bode_rows(rows)

    def inverted():
        fig, ax = plt.subplots()
        ax.loglog([1e-4, 1e4], [3e-3, 7e2], "o-", label="a line")
        ax.set_xlim(2e4, 5e-5)
        ax.grid(True, which="both")
        ax.legend()
        return ax

    yield inverted


def test_the_saved_figure_is_matplotlibs_pixel_for_pixel(tmp_path):
    """Each figure drawn twice, once written by ``save`` and once as matplotlib writes it: the
    same pixels; and ``save`` made fewer ticks (matplotlib's LogLocator also gives a decade
    beyond each end of the view, which the axis makes and then does not draw)."""
    for k, draw in enumerate(_figures()):
        ours, theirs = tmp_path / f"ours{k}.png", tmp_path / f"theirs{k}.png"
        axes = draw()
        plots.save(axes, ours)
        made_by_us = sum(
            len(a.get_minor_ticks()) + len(a.get_major_ticks()) for ax in np.ravel(axes) for a in (ax.xaxis, ax.yaxis)
        )
        axes = draw()
        _by_matplotlib(axes, theirs)
        made_by_matplotlib = sum(
            len(a.get_minor_ticks()) + len(a.get_major_ticks()) for ax in np.ravel(axes) for a in (ax.xaxis, ax.yaxis)
        )
        np.testing.assert_array_equal(matplotlib.image.imread(ours), matplotlib.image.imread(theirs))
        assert made_by_us < made_by_matplotlib
