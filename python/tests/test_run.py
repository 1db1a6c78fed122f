"""babble.run: trials in parallel, numpy curves, models, online learning, the GIL released and
Ctrl-C stopping it."""

import _thread
import threading
import time

import numpy as np
import pytest

import babble


def test_curves_are_numpy_columns(position_config):
    result = babble.run(position_config, trials=3, seed=1)
    curves = result.curves
    assert set(curves) == {"trial", "epoch", "samples", "error_mean_m", "error_rms_m", "elapsed_s"}
    # Epoch 0, 250, 500, 750 and 1000 of each of 3 trials.
    assert curves["epoch"].shape == (15,)
    assert curves["error_mean_m"].dtype == np.float64
    assert list(np.unique(curves["trial"])) == [0, 1, 2]
    assert len(result) == 3 and len(result.models) == 3
    assert all(isinstance(m, babble.Model) for m in result.models)
    assert result.final_error_m.shape == (3,)
    assert result.diverged_at == [None, None, None]
    assert result.summary["trials"] == 3
    first = curves["error_mean_m"][curves["epoch"] == 0]
    last = curves["error_mean_m"][curves["epoch"] == 1000]
    assert np.all(last < first)


def test_the_same_seed_gives_the_same_numbers(position_config):
    a = babble.run(position_config, trials=2, seed=5).curves["error_mean_m"]
    b = babble.run(position_config, trials=2, seed=5).curves["error_mean_m"]
    assert np.array_equal(a, b)


def test_to_pandas(position_config):
    pandas = pytest.importorskip("pandas")
    frame = babble.run(position_config, trials=2).to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns)[:3] == ["trial", "epoch", "samples"]


def test_online_learning_runs_through_run():
    config = babble.Config("fig8-position", learning="online", samples=2000, eval_every_samples=500)
    result = babble.run(config, trials=2)
    assert result.curves["samples"].max() == 2000
    assert result.models[0].kind == "llm"


def test_bad_run_keys_are_config_errors(position_config):
    with pytest.raises(babble.ConfigError) as error:
        babble.run(position_config, trials=0)
    assert error.value.key == "trials"


def test_the_gil_is_released_while_trials_run():
    config = babble.Config("ur5", epochs=10_000)
    count = 0
    stop = threading.Event()

    def counter():
        nonlocal count
        while not stop.is_set():
            count += 1

    thread = threading.Thread(target=counter)
    thread.start()
    start = time.perf_counter()
    babble.run(config, trials=2)
    seconds = time.perf_counter() - start
    counted = count
    stop.set()
    thread.join()
    assert seconds > 0.2, "the run was too short to tell"
    # Pure Python counting reaches millions a second; with the GIL held it would stay near 0.
    assert counted > 10_000 * seconds, f"{counted} counts in {seconds:.2f} s"


def test_ctrl_c_stops_a_run_cleanly():
    config = babble.Config("ur5", epochs=1_000_000, eval_every=10)
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        babble.run(config, trials=2)
    assert time.perf_counter() - start < 20
    # The interpreter and the package go on as before.
    assert len(babble.run(babble.Config("fig7-height", epochs=10), trials=1)) == 1
