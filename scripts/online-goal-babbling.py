#!/usr/bin/env python3
"""Online goal babbling (Rolf, Steil, Gienger, ICDL 2011) in plain numpy: the loop of
babble's online learner, written as a researcher would, for timing beside it.

Planar arm f(q) = sum_i l_i (cos, sin)(q_1 + ... + q_i); movements of S steps from the current
target to a goal of X*, q = g(x*) + A x* + b with A, b on a random walk of spread sigma;
weights w = w_dir * w_eff against the previous sample; returns home with probability p on a
joint-space line, learned with w_eff alone; a local linear map with normalised Gaussian
responsibilities of radius r, truncated below e^-8 of the nearest prototype's (as babble's),
growing a prototype where a sample is farther than r from all, learning by a gradient step of
rate eta * w * b_k for every prototype with b_k >= 1e-3 of the largest.

The setup (segments, limits, home, X*) comes as JSON from `babble bench --online`; the
random numbers are numpy's, so the figures agree with babble's in kind, not digit for digit.

    python3 scripts/online-goal-babbling.py --setup setup.json --samples 20000
"""

import argparse
import json
import time

import numpy as np

NOTICEABLE = 1e-3
FAR_EXPONENT = -8.0


class LocalLinearMap:
    def __init__(self, centre, offset, radius_m):
        self.r2 = radius_m * radius_m
        self.c = centre[None, :].copy()
        self.o = offset[None, :].copy()
        self.w = np.zeros((1, offset.size, centre.size))

    def responsibilities(self, x):
        d2 = ((x - self.c) ** 2).sum(axis=1)
        exponent = -(d2 - d2.min()) / (2.0 * self.r2)
        a = np.where(exponent > FAR_EXPONENT, np.exp(exponent), 0.0)
        return a / a.sum(), d2

    def blend(self, x, b):
        local = self.o + np.einsum("kij,kj->ki", self.w, x - self.c)
        return b @ local

    def eval(self, x):
        b, _ = self.responsibilities(x)
        return self.blend(x, b)

    def grow(self, x):
        b, d2 = self.responsibilities(x)
        if d2.min() <= self.r2:
            return
        nearest = int(np.argmin(d2))
        offset = self.blend(x, b)
        self.c = np.vstack([self.c, x[None, :]])
        self.o = np.vstack([self.o, offset[None, :]])
        self.w = np.concatenate([self.w, self.w[nearest][None]], axis=0)

    def learn(self, x, q, rate):
        b, _ = self.responsibilities(x)
        error = q - self.blend(x, b)
        k = b >= NOTICEABLE * b.max()
        step = rate * b[k]
        self.o[k] += step[:, None] * error[None, :]
        dx = x - self.c[k]
        self.w[k] += step[:, None, None] * error[None, :, None] * dx[:, None, :]


class Arm:
    def __init__(self, segments_m, limits):
        self.l = np.asarray(segments_m, dtype=float)
        self.limits = limits

    def clamp(self, q):
        if self.limits is None:
            return q
        return np.clip(q, self.limits[0], self.limits[1])

    def effector(self, q):
        angles = np.cumsum(q)
        return np.array([(self.l * np.cos(angles)).sum(), (self.l * np.sin(angles)).sum()])


def mean_error_m(arm, model, goals):
    return float(np.mean([np.linalg.norm(arm.effector(arm.clamp(model.eval(g))) - g) for g in goals]))


def run(setup, samples, seed):
    rng = np.random.default_rng(seed)
    arm = Arm(setup["segments_m"], setup.get("limits_rad"))
    goals = np.asarray(setup["goals"], dtype=float)
    home = np.asarray(setup["home"], dtype=float)
    sigma, steps = setup["exploration_sigma"], setup["movement_steps"]
    sigma_delta = setup["sigma_delta"] * sigma
    nu = np.sqrt(sigma**2 / (sigma**2 + sigma_delta**2))
    eta, p_home = setup["learning_rate"], setup["home_probability"]
    m, n = home.size, goals.shape[1]

    home_x = arm.effector(home)
    model = LocalLinearMap(home_x, home, setup["radius_m"])
    a = sigma * rng.standard_normal((m, n))
    bias = sigma * rng.standard_normal(m)
    start_error = mean_error_m(arm, model, goals)

    last_target, last_x, last_q = home_x.copy(), home_x.copy(), home.copy()
    going_home, start, goal, done = False, home_x.copy(), goals[rng.integers(len(goals))], 0
    clock = time.perf_counter()
    for _ in range(samples):
        done += 1
        share = done / steps
        if going_home:
            q = start + share * (home - start)
            target = None
        else:
            target = start + share * (goal - start)
            q = model.eval(target) + a @ target + bias
        q = arm.clamp(q)
        x = arm.effector(q)

        moved = np.linalg.norm(x - last_x)
        joints_moved = np.linalg.norm(q - last_q)
        weight = min(1.0, moved / joints_moved) if joints_moved > 0 else 0.0
        if not going_home:
            intended = np.linalg.norm(target - last_target)
            if moved > 0 and intended > 0:
                weight *= 0.5 * (1.0 + (x - last_x) @ (target - last_target) / (moved * intended))
            else:
                weight = 0.0

        model.grow(x)
        model.learn(x, q, eta * weight)
        if going_home:
            last_target = x
        else:
            a = nu * (a + sigma_delta * rng.standard_normal((m, n)))
            bias = nu * (bias + sigma_delta * rng.standard_normal(m))
            last_target = target
        last_x, last_q = x, q

        if done == steps:
            done = 0
            if not going_home and rng.random() < p_home:
                going_home, start = True, last_q
            else:
                going_home, start = False, last_target
                while True:
                    goal = goals[rng.integers(len(goals))]
                    if len(goals) == 1 or not np.array_equal(goal, last_target):
                        break
    seconds = time.perf_counter() - clock
    return {
        "samples": samples,
        "seconds": seconds,
        "samples_per_sec": samples / seconds,
        "start_error_m": start_error,
        "final_error_m": mean_error_m(arm, model, goals),
        "prototypes": int(model.c.shape[0]),
        "numpy": np.__version__,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--setup", required=True, help="JSON from `babble bench --online`")
    parser.add_argument("--samples", type=int, default=20000)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    with open(args.setup) as f:
        setup = json.load(f)
    print(json.dumps(run(setup, args.samples, args.seed)))


if __name__ == "__main__":
    main()
