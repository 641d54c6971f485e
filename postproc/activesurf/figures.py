"""Saving figures so that what was drawn can be checked: every plotting function returns
the data of the lines it drew, by axes and label, as tests and scripts can compare it with
what they passed in."""
import numpy as np


def save_and_report(fig, png, dpi=120):
    """Writes `fig` to `png`, closes it and returns {(axes index, label): (x, y)} of its lines."""
    import matplotlib.pyplot as plt

    drawn = {}
    for k, ax in enumerate(fig.axes):
        for line in ax.get_lines():
            drawn[(k, line.get_label())] = (np.asarray(line.get_xdata(), dtype=float),
                                           np.asarray(line.get_ydata(), dtype=float))
    fig.savefig(png, dpi=dpi)
    plt.close(fig)
    return drawn
