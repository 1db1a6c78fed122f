"""No memory growth over 1000 repeated calls, measured as the process's resident set."""

import os

import numpy as np
import pytest

import babble

PAGE_BYTES = os.sysconf("SC_PAGE_SIZE")


def resident_bytes() -> int:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * PAGE_BYTES


def growth_bytes(call, repeats: int = 1000) -> int:
    for _ in range(100):  # allocators and caches settle first
        call()
    before = resident_bytes()
    for _ in range(repeats):
        call()
    return resident_bytes() - before


@pytest.fixture(scope="module")
def targets():
    return np.random.default_rng(1).uniform(-0.4, 0.6, size=(1000, 2))


def test_ik_and_fk(position_model, targets):
    # Each call allocates 1000 × 3 doubles (24 kB): a leak of it would be 24 MB.
    assert growth_bytes(lambda: position_model.fk(position_model.ik(targets))) < 4 << 20


def test_refine(ur5_model):
    x = np.tile(ur5_model.region.mean(axis=1), (10, 1))
    assert growth_bytes(lambda: ur5_model.refine(x, max_steps=5)) < 4 << 20


def test_configs_and_runs():
    def call():
        babble.run(babble.Config("fig7-height", epochs=2, eval_every=1), trials=2)

    assert growth_bytes(call) < 4 << 20


def test_bad_input_raises_without_leaking(position_model):
    bad = np.full((100, 2), np.nan)

    def call():
        with pytest.raises(ValueError):
            position_model.ik(bad)
        with pytest.raises(babble.ConfigError):
            babble.Config(no_such_key=1)

    assert growth_bytes(call) < 4 << 20


def test_ask_tell():
    robot = babble.Robot("ur5")
    learner = babble.BatchAskTell(babble.Config("ur5"), limits=robot.limits)

    def call():
        learner.tell(robot.fk(learner.ask()))

    assert growth_bytes(call) < 4 << 20


def test_frames():
    pytest.importorskip("babble._babble").Frame  # built with frames
    learner = babble.Learner(babble.Config("fig7-height"))
    learner.run(5)
    try:
        learner.render(width=48, height=32)
    except RuntimeError as e:
        from conftest import required

        required(f"an adapter to draw with ({e})")
    # Each frame holds 48 × 32 × 4 bytes and its PNG; the renderer is kept between them.
    assert growth_bytes(lambda: learner.render(width=48, height=32).to_png()) < 8 << 20
