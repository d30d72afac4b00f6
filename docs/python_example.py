# %% [markdown]
# # Wing rock amplitude against angle of attack, from Python
#
# A notebook-style script (cells are `# %%`; VS Code, Jupytext and Spyder run them one by one).
# It sweeps the representative derivative table of the 80-deg delta
# (`fixtures/delta80_table_sweep.toml`) with `wingrock.sweep` and plots A(alpha) with
# matplotlib. Install the package first (README "Python package"); matplotlib is needed only
# for the last cell.

# %%
import pathlib

import numpy as np

import wingrock

HERE = pathlib.Path(__file__).resolve().parent if "__file__" in globals() else pathlib.Path.cwd()
CASE = HERE.parent / "fixtures" / "delta80_table_sweep.toml"

# %% [markdown]
# `sweep` returns one dict per point with the keys of `wingrock sweep --json`;
# `wingrock.columns` turns them into numpy arrays (None becomes NaN: no cycle at that alpha).

# %%
done_total = []
points = wingrock.sweep(CASE, progress=lambda done, total: done_total.append((done, total)))
cols = wingrock.columns(points)
alpha = cols["alpha_deg"]
amplitude = cols["amplitude_deg"]
stable = np.array([r["stable"] is True for r in points])
onset = alpha[np.isfinite(amplitude)].min() if np.isfinite(amplitude).any() else None
print(f"{len(points)} points, {done_total[-1][0]} work units; wing rock from alpha = {onset} deg")
for a, amp, s in zip(alpha, amplitude, stable):
    print(f"  alpha {a:5.1f} deg  A = {amp:6.2f} deg  {'stable' if s else ''}")

# %% [markdown]
# The plot: the amplitude of the stable limit cycle against alpha.

# %%
def plot(alpha, amplitude, stable, path=None):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(alpha[stable], amplitude[stable], "o-", label="stable limit cycle")
    ax.set_xlabel("angle of attack alpha, deg")
    ax.set_ylabel("wing rock amplitude A, deg")
    ax.set_title(points[0]["configuration"])
    ax.grid(True)
    ax.legend()
    if path is not None:
        fig.savefig(path)
    return fig


if __name__ == "__main__" or "get_ipython" in globals():
    plot(alpha, amplitude, stable)
    import matplotlib.pyplot as plt

    plt.show()
