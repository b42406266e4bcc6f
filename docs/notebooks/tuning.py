# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     name: python3
# ---

# %% [markdown]
# # Tuning the sliding-mode law of Case 2, in a notebook
#
# The paper's Case 2 (Section V-B): the five-link exoskeleton under sliding mode
# control with a boundary layer, `tau = tau_eq - k sat(s / phi)` (eq. 48), under the
# sinusoidal disturbance of eq. (50). A thin layer tracks well and chatters; a thick
# one is smooth and lags. We map the layer's thickness phi, tune it with the gain k,
# and run the tuned law. Every number is the `gaitlab` command line's: `pygaitlab`
# calls the same Rust code.
#
# Run it as a notebook (`jupytext --to notebook tuning.py`) or as a script
# (`python tuning.py`); it saves its figure to `tuning.png`, or to the folder in
# `GAITLAB_NOTEBOOK_OUT`.

# %%
import os

import matplotlib

if "GAITLAB_NOTEBOOK_OUT" in os.environ:
    matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import pygaitlab

out_dir = os.environ.get("GAITLAB_NOTEBOOK_OUT", ".")

# %% [markdown]
# ## The paper's Case 2, two steps
#
# `run.columns` holds every column of `gaitlab run --csv`; `run.t`, `run.e` and
# `run.tau` are views of them; `run.summary` is `--summary`'s JSON as a dict.

# %%
base = pygaitlab.run(preset="case2-smc", steps=2)
print(base)
rms_deg = np.degrees(base.summary["metrics"]["rms_error_rad"])
print("RMS error per joint (deg):", np.round(rms_deg, 4))

# %% [markdown]
# ## A map of the boundary layer
#
# One run per value of phi (every joint's), each two steps: `sweep` writes the CSV
# `gaitlab sweep` writes, and `grid` gives a metric as an array. With
# `client=dask.distributed.Client(...)` the same map runs on a cluster.

# %%
phi_map = pygaitlab.sweep(preset="case2-smc", steps=2, x="controller.phi=0.02:2:24")
phi = phi_map.x
rms_e = phi_map.grid("rms_e")[0]
chatter = phi_map.grid("chatter")[0]
print(phi_map)

# %% [markdown]
# ## Tuned: phi and k together
#
# A particle swarm over phi and k for the lowest RMS error plus a price on
# chattering (`gaitlab tune`'s objective), then the tuned preset run.

# %%
objective = "rms_e=1,chatter=0.00001"
tuned = pygaitlab.tune(
    preset="case2-smc",
    steps=2,
    params=["controller.phi", "controller.k"],
    bounds=["controller.phi=0.02:2", "controller.k=1:60"],
    objective=objective,
    budget=48,
    seed=1,
)
print(tuned)
assert tuned.preset_text is not None, "no tuned gains were feasible"
best = pygaitlab.run(tuned.preset_text, steps=2)

# %%
fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
ax = axes[0]
ax.plot(phi, np.degrees(rms_e), "o-", label="rms_e")
ax.set_xscale("log")
ax.set_xlabel("boundary layer phi (rad/s)")
ax.set_ylabel("sum of the RMS errors (deg)")
ax2 = ax.twinx()
ax2.plot(phi, chatter, "s--", color="tab:red", label="chattering")
ax2.set_ylabel("chattering (N m/s)", color="tab:red")
ax.set_title("the map of phi (Case 2, SMC)")
tuned_phi = tuned.best["values"]["controller.phi"]
ax.axvline(tuned_phi, color="k", lw=0.8, ls=":")

ax = axes[1]
for j, name in enumerate(["ankle", "knee", "hip"]):
    ax.plot(base.t, np.degrees(base.e[:, j]), lw=1, label=f"paper, {name}")
for j, name in enumerate(["ankle", "knee", "hip"]):
    ax.plot(best.t, np.degrees(best.e[:, j]), lw=1, ls="--", label=f"tuned, {name}")
ax.set_xlabel("t (s)")
ax.set_ylabel("tracking error (deg)")
ax.set_title("error, paper's gains and tuned")
ax.legend(fontsize=7, ncol=2)

ax = axes[2]
ax.plot(base.t, base.tau[:, 0], lw=0.8, label="paper")
ax.plot(best.t, best.tau[:, 0], lw=0.8, label="tuned")
ax.set_xlabel("t (s)")
ax.set_ylabel("ankle torque (N m)")
ax.set_title("the ankle's torque")
ax.legend(fontsize=8)
fig.tight_layout()
path = os.path.join(out_dir, "tuning.png")
fig.savefig(path, dpi=110)
print("saved", path)


def rms_e(run):
    """The map's rms_e: the sum over the joints of the RMS tracking error (rad)."""
    return sum(run.summary["metrics"]["rms_error_rad"])


def chattering(run):
    """The map's chatter: the torque's total variation per second (N m/s)."""
    return run.summary["metrics"]["effort"]["chattering_total_nm_per_s"]


print(
    "tuned phi = %.4g, k = %.4g: rms_e %.5f rad, chatter %.0f N m/s "
    "(the paper's phi = %.4g, k = %.4g: %.5f rad, %.0f N m/s)"
    % (
        tuned_phi,
        tuned.best["values"]["controller.k"],
        rms_e(best),
        chattering(best),
        base.summary["config"]["controller"]["phi"][0],
        base.summary["config"]["controller"]["k"][0],
        rms_e(base),
        chattering(base),
    )
)
