"""Plots for lesson 08 (seed 002, Sec. III-B and IV-A): processing a human recording.

* :func:`speed_profile`: the filtered wrist and fingertip speeds with the 0.1 m/s threshold,
  the movement's start and end, the two 40-frame windows, the end of transport and each
  finger's contact time (how the paper finds the contacts).
* :func:`contact_positions`: the final fingertip positions of one participant's grasps on
  the object (the left column of the paper's Figure 2).
* :func:`finger_trajectories`: the fingertips' paths until contact, seen from above (the
  right column of Figure 2).
* :func:`filter_response`: the Butterworth filter's gain once, zero-phase, and with
  Winter's correction.

Finger colours follow :data:`graspviz.scene.FINGER_COLORS`. Matplotlib without pyplot.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from graspviz.human import FINGERS, HumanGrasp, Recording, butterworth
from graspviz.scene import FINGER_COLORS


def _figure(ax, size):
    if ax is not None:
        return ax.figure, ax
    fig = Figure(figsize=size, layout="constrained")
    return fig, fig.add_subplot()


def speed_profile(grasp: HumanGrasp, ax=None) -> Figure:
    """Speeds (m/s) against time (s) with the paper's thresholds and windows marked."""
    fig, ax = _figure(ax, (7.5, 4.0))
    t = np.arange(len(grasp.wrist_speed)) / grasp.rate
    ax.plot(t, grasp.wrist_speed, color="0.3", linewidth=2, label="wrist")
    for i, f in enumerate(FINGERS):
        ax.plot(t, grasp.finger_speeds[:, i], color=FINGER_COLORS[f], linewidth=1, label=f)
        k = grasp.contact_frames[i]
        ax.plot(t[k], grasp.finger_speeds[k, i], "o", color=FINGER_COLORS[f],
                markeredgecolor="k" if grasp.touching[i] else FINGER_COLORS[f])
    ax.axhline(grasp.threshold, color="tab:red", linestyle="--", linewidth=1,
               label=f"{grasp.threshold:g} m/s")
    w = grasp.window / grasp.rate
    end, eot = grasp.movement_end / grasp.rate, grasp.transport_end / grasp.rate
    ax.axvspan(end, end + w, color="tab:orange", alpha=0.15, label="40 frames after the end")
    ax.axvspan(eot, eot + w, color="tab:blue", alpha=0.12, label="40 frames after transport")
    ax.axvline(grasp.movement_start / grasp.rate, color="tab:red", linewidth=0.8)
    ax.axvline(end, color="tab:red", linewidth=0.8)
    ax.axvline(eot, color="k", linewidth=1.2, linestyle=":", label="end of transport")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("speed (m/s)")
    ax.legend(fontsize=7, ncol=2, loc="upper left")
    ax.set_title("contact time: each finger's slowest sample after the end of transport")
    return fig


def contact_positions(grasps: Sequence[HumanGrasp], obj, axes: tuple[str, str] = ("x", "z"),
                      ax=None) -> Figure:
    """Contacts (mm, object frame) of ``grasps`` on two object axes, per finger; open
    markers for fingers that did not touch."""
    idx = {"x": 0, "y": 1, "z": 2}
    i, j = idx[axes[0]], idx[axes[1]]
    fig, ax = _figure(ax, (4.5, 5.0))
    low, high = (1000 * np.asarray(b) for b in obj.with_pose(np.eye(4)).bounds())
    ax.plot([low[i], high[i], high[i], low[i], low[i]], [low[j], low[j], high[j], high[j],
                                                          low[j]], "k-", linewidth=1)
    for f_i, f in enumerate(FINGERS):
        pts = 1000 * np.array([g.contacts[f_i] for g in grasps])
        touch = np.array([g.touching[f_i] for g in grasps])
        ax.scatter(pts[touch, i], pts[touch, j], color=FINGER_COLORS[f], s=18, label=f)
        if (~touch).any():
            ax.scatter(pts[~touch, i], pts[~touch, j], facecolor="none",
                       edgecolor=FINGER_COLORS[f], s=18)
    ax.axhline(0.0, color="0.7", linewidth=0.8)  # the centre of mass
    ax.set_aspect("equal")
    ax.set_xlabel(f"{axes[0]} (mm)")
    ax.set_ylabel(f"{axes[1]} (mm)")
    who = {g.participant for g in grasps}
    ax.set_title(f"final fingertip positions, participant {sorted(who)}")
    ax.legend(fontsize=7, loc="lower right")
    return fig


def finger_trajectories(recording: Recording, grasp: HumanGrasp, ax=None) -> Figure:
    """The nail markers' paths (mm, recording frame, seen from above) up to their contact
    frames, and the object's outline."""
    fig, ax = _figure(ax, (4.5, 5.0))
    for i, f in enumerate(FINGERS):
        p = 1000 * recording.fingertips[:grasp.contact_frames[i] + 1, i]
        ax.plot(p[:, 0], p[:, 1], color=FINGER_COLORS[f], linewidth=1, label=f)
    w = 1000 * recording.wrist[:grasp.transport_end + 1]
    ax.plot(w[:, 0], w[:, 1], color="0.4", linewidth=1.5, linestyle="--", label="wrist")
    obj = recording.obj
    low, high = (1000 * np.asarray(b) for b in obj.with_pose(np.eye(4)).bounds())
    c = 1000 * recording.T_object_to_world[:3, 3]
    ax.plot(c[0] + np.array([low[0], high[0], high[0], low[0], low[0]]),
            c[1] + np.array([low[1], low[1], high[1], high[1], low[1]]), "k-", linewidth=1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title("fingertip paths until contact (from above)")
    ax.legend(fontsize=7, loc="lower right")
    return fig


def filter_response(rate: float = 240.0, cutoff: float = 15.0, ax=None) -> Figure:
    """Gain against frequency of the filter run once, run zero-phase, and with Winter's
    correction (zero-phase)."""
    from scipy import signal  # on first use, as in graspviz.human.filtering

    fig, ax = _figure(ax, (6.0, 3.8))
    f = np.linspace(0.1, 60.0, 600)
    b, a = butterworth(rate, cutoff)
    _, h = signal.freqz(b, a, worN=f, fs=rate)
    bw, aw = butterworth(rate, cutoff, winter=True)
    _, hw = signal.freqz(bw, aw, worN=f, fs=rate)
    ax.plot(f, np.abs(h), label="once (lfilter)")
    ax.plot(f, np.abs(h) ** 2, label="zero phase (filtfilt): graspviz's default")
    ax.plot(f, np.abs(hw) ** 2, label="zero phase, Winter's correction")
    ax.axhline(1 / np.sqrt(2), color="0.6", linestyle="--", linewidth=0.8)
    ax.axvline(cutoff, color="tab:red", linestyle=":", linewidth=1)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("gain")
    ax.legend(fontsize=8)
    ax.set_title(f"second-order Butterworth, {cutoff:g} Hz at {rate:g} Hz")
    return fig
