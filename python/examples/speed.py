"""What babble costs from Python: `model.ik` on a million targets against the Rust batch solve
it wraps (timed as `babble bench --ik` times it), and the ask/tell loop's overhead per sample.

    python python/examples/speed.py
"""

import platform
import time

import numpy as np

import babble
from babble import _babble


def best_seconds(call, repeats: int = 5) -> float:
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        best = min(best, time.perf_counter() - start)
    return best


def ik_speed(preset: str, targets: int = 1_000_000) -> None:
    model = babble.run(babble.Config(preset, epochs=200), trials=1).models[0]
    low, high = model.region.T
    x = np.random.default_rng(1).uniform(low, high, size=(targets, model.n_inputs))
    python_s = best_seconds(lambda: model.ik(x))
    rust_s = _babble._rust_ik_seconds_per_target(model, x, 2.0) * targets
    print(
        f"model.ik {preset:<15} {targets} targets ({model.n_inputs} -> {model.n_joints}): "
        f"Python {python_s * 1e3:7.1f} ms, Rust solve_batch {rust_s * 1e3:7.1f} ms, "
        f"ratio {python_s / rust_s:.2f}"
    )


def ask_tell_overhead(samples: int = 20_000) -> None:
    robot = babble.Robot("ur5")
    config = babble.Config("ur5", learning="online", samples=samples, eval_every_samples=samples)
    # Rust alone: the same learner with babble's own f(q), no Python per sample.
    curves = babble.run(config, trials=1).curves
    rust_s = curves["elapsed_s"][-1] / samples
    learner = babble.OnlineAskTell(config, limits=robot.limits)
    learner.tell(robot.fk(learner.ask()))
    start = time.perf_counter()
    for _ in range(samples):
        learner.tell(robot.fk(learner.ask()))
    loop_s = (time.perf_counter() - start) / samples
    q = learner.ask()
    fk_s = best_seconds(lambda: [robot.fk(q) for _ in range(samples)], 3) / samples
    print(
        f"online ask/tell ur5: {loop_s * 1e6:.1f} µs a sample from Python "
        f"(of which the forward model robot.fk {fk_s * 1e6:.1f} µs), "
        f"{rust_s * 1e6:.1f} µs in Rust alone: overhead {(loop_s - fk_s - rust_s) * 1e6:.1f} µs"
    )
    epochs = 200
    config = babble.Config("ur5", engine="reference", epochs=epochs, eval_every=epochs)
    rust_epoch_s = babble.run(config, trials=1).curves["elapsed_s"][-1] / epochs
    batch = babble.BatchAskTell(config, limits=robot.limits)
    start = time.perf_counter()
    for _ in range(epochs):
        batch.tell(robot.fk(batch.ask()))
    epoch_s = (time.perf_counter() - start) / epochs
    rows = len(batch.ask())
    print(
        f"batch ask/tell ur5: {epoch_s * 1e3:.2f} ms an epoch of {rows} postures from Python, "
        f"{rust_epoch_s * 1e3:.2f} ms in Rust alone (reference engine)"
    )


def main() -> None:
    print(f"{platform.processor() or platform.machine()}, Python {platform.python_version()}")
    for preset in ["fig8-position", "ur5", "fig10-humanoid"]:
        ik_speed(preset)
    ask_tell_overhead()


if __name__ == "__main__":
    main()
