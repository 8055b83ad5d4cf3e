"""Steps per second of kicklab's Gymnasium environments and what the Python layer costs.

    python scripts/bench_python.py [--steps 60] [--envs 4]

Prints KickEnv steps/s (one env, one kick per step, in this process); KickVectorEnv steps/s with
--envs envs at jobs 1 and 2 (wall clock: the kicks run in worker processes), and its kicks/s
(a sub-env that ended resets on the next step without a kick); the C++ kick rate
for the same kicks (the ones the single env made, replayed in one call of the C++ MDP); and the
Python layer's share of a KickEnv step: the CPU time of the steps outside the C++ step calls
(measured in the same run, so a shared machine's load falls on both alike), and, as a cross-check,
1 - (the replay's CPU time / the steps' CPU time).
"""
from __future__ import annotations

import argparse
import time

import numpy as np

import kicklab.gym as kg

SCENARIO = dict(goalie="diving", start_points=[(12.0, 2.0)], max_kicks=10)


def clocks() -> tuple[float, float]:
    return time.perf_counter(), time.process_time()


class TimedMdp:
    """The C++ MDP with the CPU time spent inside its step calls added up."""

    def __init__(self, mdp):
        self.mdp, self.cpu = mdp, 0.0

    def step(self, kicks, jobs):
        c0 = time.process_time()
        out = self.mdp.step(kicks, jobs)
        self.cpu += time.process_time() - c0
        return out


def single(steps: int, seed: int) -> tuple[tuple[float, float], list[tuple[float, float, float, int]]]:
    env = kg.KickEnv(**SCENARIO)
    env._mdp = TimedMdp(env._mdp)
    rng = np.random.default_rng(seed)
    kicks = []
    env.reset(seed=seed)
    w0, c0 = clocks()
    for _ in range(steps):
        _, _, term, trunc, _ = env.step(int(rng.integers(150, 211)))
        kicks.append(env._last_kick)
        if term or trunc:
            env.reset()
    w1, c1 = clocks()
    single.inside_cpu = env._mdp.cpu
    return (w1 - w0, c1 - c0), kicks


def vector(envs: int, jobs: int, steps: int, seed: int) -> tuple[float, int]:
    """Wall time of `steps` vector steps and the kicks they made (a sub-env that ended resets
    on the next step without a kick, Gymnasium's next-step autoreset)."""
    vec = kg.KickVectorEnv(envs, jobs=jobs, **SCENARIO)
    rng = np.random.default_rng(seed)
    vec.reset(seed=seed)
    kicks = 0
    t0 = time.perf_counter()
    for _ in range(steps):
        kicks += int(envs - vec._autoreset.sum())
        vec.step(rng.integers(150, 211, size=envs))
    return time.perf_counter() - t0, kicks


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=60, help="steps per measurement (default 60)")
    p.add_argument("--envs", type=int, default=4, help="envs of the vector env (default 4)")
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()

    (w_env, c_env), kicks = single(a.steps, a.seed)
    mdp = kg.KickEnv(**SCENARIO)._mdp
    w0, c0 = clocks()
    mdp.step(kicks, 1)
    w1, c1 = clocks()
    w_cpp, c_cpp = w1 - w0, c1 - c0
    print(f"KickEnv:                 {a.steps / w_env:8.2f} steps/s ({a.steps} steps; "
          f"{a.steps / c_env:.2f} per CPU second)")
    for jobs in (1, 2):
        t, kicked = vector(a.envs, jobs, a.steps // a.envs or 1, a.seed)
        n = a.envs * (a.steps // a.envs or 1)
        print(f"KickVectorEnv {a.envs} envs, jobs {jobs}: {n / t:8.2f} env steps/s, "
              f"{kicked / t:.2f} kicks/s ({n} steps)")
    print(f"C++ kick rate:           {len(kicks) / w_cpp:8.2f} kicks/s (the same {len(kicks)} kicks; "
          f"{len(kicks) / c_cpp:.2f} per CPU second)")
    print(f"Python layer:            {100 * (1 - single.inside_cpu / c_env):8.2f} % of KickEnv's CPU "
          f"time outside the C++ step calls (the replay: {100 * (1 - c_cpp / c_env):.2f} %)")


if __name__ == "__main__":
    main()
