"""Shared fixtures: small learned models, and what a test needs that this machine may lack."""

import os

import numpy as np
import pytest

import babble


def required(what: str) -> None:
    """Skips a test for lack of `what`, or fails it under CI=true, where nothing may be skipped."""
    if os.environ.get("CI") == "true":
        pytest.fail(f"{what} is missing, and CI=true allows no skip")
    pytest.skip(f"{what} is missing")


@pytest.fixture(scope="session")
def position_config() -> babble.Config:
    """The planar arm's position task of Fig. 8, short."""
    return babble.Config("fig8-position", epochs=1000, eval_every=250)


@pytest.fixture(scope="session")
def position_model(position_config) -> babble.Model:
    return babble.run(position_config, trials=1, seed=3).models[0]


@pytest.fixture(scope="session")
def ur5_model() -> babble.Model:
    return babble.run(babble.Config("ur5", epochs=100), trials=1).models[0]


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(7)
