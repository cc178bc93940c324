"""DMP fit and rollout times (graspviz.dmp), beside ``movement_primitives`` in the same run.

Run ``python benchmarks/bench_dmp.py``. Printed:

1. the same 1-D minimum-jerk demonstration (101 steps over 1 s, 50 weights) fitted and
   rolled out by :class:`graspviz.dmp.DMP` and by ``movement_primitives.dmp.DMP``
   (``pip install movement_primitives pytransform3d``, the ``bench`` extra; its default
   RK4 step function, ``int_dt = 0.001``): median times, reproduction RMS errors, and the
   ratio of times at equal reproduction error (the fewest graspviz basis functions whose
   error is at or below ``movement_primitives``' with 50 weights, and the ratio at 50
   weights each);
2. the default latent DMP (:class:`graspviz.dmp.LatentDMP` of the tripod space on the
   Allegro hand, 30 basis functions per dimension: 5 latent, 3 position, 3 orientation):
   fit on its 72 synthetic demonstrations (already generated and cached) and one rollout;
3. one :func:`graspviz.dmp.reach_and_grasp` on Panda + Allegro (60 reach samples, 30 lift).
"""

from __future__ import annotations

import statistics
import time

import numpy as np


def median_time(fn, repeat: int = 30) -> float:
    fn()
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def demonstration() -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0.0, 1.0, 101)
    return t, (0.1 + 0.3 * (10 * t**3 - 15 * t**4 + 6 * t**5))[:, None]


def graspviz_dmp(n_basis: int):
    from graspviz.dmp import DMP

    t, y = demonstration()

    def run():
        return DMP(1, n_basis=n_basis).fit(t, y).rollout().y

    err = float(np.sqrt(np.mean((run() - y) ** 2)))
    return median_time(run), err


def movement_primitives_dmp(n_weights: int):
    from movement_primitives.dmp import DMP

    t, y = demonstration()

    def run():
        dmp = DMP(n_dims=1, execution_time=1.0, dt=0.01, n_weights_per_dim=n_weights)
        dmp.imitate(t, y)
        dmp.configure(start_y=y[0], goal_y=y[-1])
        return dmp.open_loop()[1]

    out = run()
    err = float(np.sqrt(np.mean((out[: len(y)] - y) ** 2)))
    return median_time(run), err, len(out)


def main() -> None:
    amplitude = 0.3
    print("1-D minimum jerk, 101 steps over 1 s, amplitude 0.3")
    t_gv, e_gv = graspviz_dmp(50)
    print(f"  graspviz.dmp.DMP, 50 basis functions: fit + rollout {1e3 * t_gv:7.3f} ms, "
          f"RMS error {e_gv:.2e} ({100 * e_gv / amplitude:.4f} % of the amplitude)")
    try:
        t_mp, e_mp, n_mp = movement_primitives_dmp(50)
    except ImportError as exc:
        print(f"  movement_primitives not available ({exc}); install the bench extra")
        t_mp = None
    if t_mp is not None:
        import movement_primitives
        print(f"  movement_primitives {movement_primitives.__version__} DMP, 50 weights: "
              f"fit + rollout {1e3 * t_mp:7.3f} ms, RMS error {e_mp:.2e} "
              f"({100 * e_mp / amplitude:.4f} %), {n_mp} samples")
        print(f"  ratio at 50 weights each: movement_primitives / graspviz = "
              f"{t_mp / t_gv:.1f}")
        for n in range(2, 51):
            t_n, e_n = graspviz_dmp(n)
            if e_n <= e_mp:
                print(f"  equal error: graspviz needs {n} basis functions for RMS {e_n:.2e} "
                      f"<= {e_mp:.2e}: {1e3 * t_n:.3f} ms, ratio movement_primitives / "
                      f"graspviz = {t_mp / t_n:.1f}")
                break
        else:
            print("  graspviz does not reach movement_primitives' error with up to 50 basis "
                  "functions")

    from graspviz.dmp import LatentDMP, reach_and_grasp, reach_demonstrations
    from graspviz.robots import load_robot
    from graspviz.synergies import grasp_space

    space = grasp_space("tripod", "allegro")
    demos = reach_demonstrations("tripod")
    fit = median_time(lambda: LatentDMP(space).fit(demos), repeat=10)
    ldmp = LatentDMP(space).fit(demos)
    roll = median_time(lambda: ldmp.rollout(), repeat=30)
    print(f"\ndefault latent DMP (tripod, Allegro, 30 basis x 11 dimensions, "
          f"{len(demos)} demonstrations of {demos.t.shape[1]} samples)")
    print(f"  fit {1e3 * fit:.2f} ms, rollout ({ldmp.latent.n_steps} samples) "
          f"{1e3 * roll:.2f} ms, together {1e3 * (fit + roll):.2f} ms")

    robot = load_robot("panda", "allegro")
    T_base = np.eye(4)
    T_base[:3, 3] = [-0.45, 0.0, 0.0]
    T_goal = np.eye(4)
    T_goal[:3, :3] = np.diag([1.0, -1.0, -1.0])
    T_goal[:3, 3] = [0.0, 0.05, 0.15]
    from graspviz.controller import hand_pose_facing_down
    T_goal[:3, :3] = hand_pose_facing_down(robot.hand)[:3, :3]
    res = reach_and_grasp(robot, ldmp, T_goal, ldmp.g_goal, T_base_to_world=T_base)
    run = median_time(lambda: reach_and_grasp(robot, ldmp, T_goal, ldmp.g_goal,
                                              T_base_to_world=T_base), repeat=5)
    print(f"\nreach_and_grasp on Panda + Allegro ({len(res.t)} samples): {1e3 * run:.1f} ms; "
          f"wrist error at the grasp {1e3 * res.position_error:.3f} mm, "
          f"{np.degrees(res.rotation_error):.3f} deg; largest tracking error "
          f"{1e3 * res.max_tracking_error:.3f} mm")


if __name__ == "__main__":
    main()
