"""Steps per second of kicklab's Gymnasium environments and what the Python layer costs.

    python scripts/bench_python.py [--steps 60] [--envs 4]

Prints KickEnv steps/s (one env, one kick per step, in this process); KickVectorEnv steps/s with
--envs envs at jobs 1 and 2 (wall clock: the kicks run in worker processes); the C++ kick rate
for the same kicks (the ones the single env made, replayed in one call of the C++ MDP); and the
Python layer's share of a KickEnv step, 1 - (C++ time / step time). The single-env and C++ figures
are CPU time of this process (robust on a shared machine); everything runs in one process there.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

import kicklab.gym as kg

SCENARIO = dict(goalie="diving", start_points=[(12.0, 2.0)], max_kicks=10)


def single(steps: int, seed: int) -> tuple[float, list[tuple[float, float, float, int]]]:
    env = kg.KickEnv(**SCENARIO)
    rng = np.random.default_rng(seed)
    kicks = []
    env.reset(seed=seed)
    t0 = time.process_time()
    for _ in range(steps):
        _, _, term, trunc, _ = env.step(int(rng.integers(150, 211)))
        kicks.append(env._last_kick)
        if term or trunc:
            env.reset()
    return time.process_time() - t0, kicks


def vector(envs: int, jobs: int, steps: int, seed: int) -> float:
    vec = kg.KickVectorEnv(envs, jobs=jobs, **SCENARIO)
    rng = np.random.default_rng(seed)
    vec.reset(seed=seed)
    t0 = time.perf_counter()
    for _ in range(steps):
        vec.step(rng.integers(150, 211, size=envs))
    return time.perf_counter() - t0


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=60, help="steps per measurement (default 60)")
    p.add_argument("--envs", type=int, default=4, help="envs of the vector env (default 4)")
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()

    t_env, kicks = single(a.steps, a.seed)
    mdp = kg.KickEnv(**SCENARIO)._mdp
    t0 = time.process_time()
    mdp.step(kicks, 1)
    t_cpp = time.process_time() - t0
    print(f"KickEnv:                 {a.steps / t_env:8.2f} steps/s ({a.steps} steps)")
    for jobs in (1, 2):
        t = vector(a.envs, jobs, a.steps // a.envs or 1, a.seed)
        n = a.envs * (a.steps // a.envs or 1)
        print(f"KickVectorEnv {a.envs} envs, jobs {jobs}: {n / t:8.2f} steps/s ({n} steps)")
    print(f"C++ kick rate:           {len(kicks) / t_cpp:8.2f} kicks/s (the same {len(kicks)} kicks)")
    print(f"Python layer:            {100 * (1 - t_cpp / t_env):8.2f} % of a KickEnv step")


if __name__ == "__main__":
    main()
