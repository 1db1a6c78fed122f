"""babble.Model: load, save (readable by `babble ik`), ik, fk, refine, and bad input."""

import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import babble


def test_ik_gives_n_by_m(position_model, rng):
    x = rng.uniform([-0.3, 0.35], [0.3, 0.65], size=(50, 2))
    q = position_model.ik(x)
    assert q.shape == (50, 3) and q.dtype == np.float64
    reached = position_model.fk(q)
    assert reached.shape == (50, 2)
    assert np.mean(np.linalg.norm(reached - x, axis=1)) < 0.1


def test_one_target_gives_one_posture(position_model):
    q = position_model.ik(np.array([0.1, 0.5]))
    assert q.shape == (3,)
    assert np.array_equal(q, position_model.ik(np.array([[0.1, 0.5]]))[0])


def test_lists_and_non_contiguous_arrays(position_model):
    x = np.array([[0.1, 0.0, 0.5], [0.2, 0.0, 0.6]])[:, ::2]
    assert not x.flags["C_CONTIGUOUS"]
    assert np.array_equal(position_model.ik(x), position_model.ik([[0.1, 0.5], [0.2, 0.6]]))


def test_an_empty_batch(position_model):
    assert position_model.ik(np.zeros((0, 2))).shape == (0, 3)


@pytest.mark.parametrize(
    "x, words",
    [
        (np.array([[0.1, np.nan]]), r"x\[0, 1\] is NaN"),
        (np.array([[0.1, np.inf]]), "finite"),
        (np.zeros((4, 3)), r"shape \(4, 3\); expected \(N, 2\)"),
        (np.zeros((2, 2, 2)), "shape"),
        (np.zeros(5), r"shape \(5,\)"),
        (np.zeros((2, 2), dtype=np.int64), "dtype int64; expected float64"),
        (np.zeros((2, 2), dtype=np.float32), "dtype float32"),
        ([["a", "b"]], "not an array of numbers"),
        ([[0.1], [0.2, 0.3]], "not an array of numbers"),
    ],
)
def test_bad_targets_raise_value_error(position_model, x, words):
    with pytest.raises(ValueError, match=words):
        position_model.ik(x)


def test_save_and_load_give_the_same_answers(position_model, tmp_path, rng):
    path = tmp_path / "model.json"
    position_model.save(path)
    loaded = babble.Model.load(path)
    x = rng.uniform(-0.5, 0.5, size=(20, 2))
    assert np.array_equal(loaded.ik(x), position_model.ik(x))
    assert json.loads(path.read_text())["format"] == "babble-ik/1"
    assert loaded.joints == ["q1", "q2", "q3"] and loaded.axes == ["x", "y"]
    assert loaded.limits.shape == (3, 2) and loaded.region.shape == (2, 2)
    assert loaded.home.shape == (3,)


def test_babble_ik_reads_a_saved_model(position_model, tmp_path):
    program = os.environ.get("BABBLE_BIN") or shutil.which("babble")
    if program is None:
        from conftest import required

        required("the babble program (BABBLE_BIN or babble on PATH)")
    path = tmp_path / "model.json"
    position_model.save(path)
    out = subprocess.run(
        [program, "ik", str(path), "--target", "0.1,0.5", "--json"],
        capture_output=True, text=True, check=True,
    ).stdout
    answer = json.loads(out)
    expected = position_model.ik(np.array([0.1, 0.5]))
    found = np.array(answer["answers"][0]["q"])
    np.testing.assert_allclose(found, expected, rtol=0, atol=1e-12)


def test_loading_what_is_not_a_model(tmp_path):
    with pytest.raises(FileNotFoundError):
        babble.Model.load(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{}")
    with pytest.raises(babble.ModelError, match="not a model file"):
        babble.Model.load(bad)


def test_refine_gets_closer(ur5_model, rng):
    low, high = ur5_model.region.T
    x = rng.uniform(low, high, size=(20, 3))
    q0 = ur5_model.ik(x)
    before = np.linalg.norm(ur5_model.fk(q0) - x, axis=1)
    q, error_m, converged = ur5_model.refine(x, max_steps=50)
    assert q.shape == (20, 3 * 2) and error_m.shape == (20,) and converged.dtype == bool
    np.testing.assert_allclose(error_m, np.linalg.norm(ur5_model.fk(q) - x, axis=1), atol=1e-12)
    assert np.all(error_m <= before + 1e-12)
    assert converged.mean() > 0.5
    q1, e1, c1 = ur5_model.refine(x[0], q0[0])
    assert q1.shape == (6,) and isinstance(e1, float) and isinstance(c1, bool)


def test_refine_refuses_mismatched_starts(ur5_model):
    with pytest.raises(ValueError, match="one posture per target"):
        ur5_model.refine(np.zeros((3, 3)), np.zeros((2, 6)))
    with pytest.raises(ValueError, match="tolerance_m"):
        ur5_model.refine(np.zeros((1, 3)), tolerance_m=0.0)
