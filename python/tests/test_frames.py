"""babble.Learner and its frames: stepped from Python, drawn with no display."""

import numpy as np
import pytest

import babble
from conftest import required


@pytest.fixture(scope="module")
def learner():
    learner = babble.Learner(babble.Config("fig7-height"))
    learner.run(400)
    return learner


def frame_of(learner, **options):
    try:
        return learner.render(**options)
    except RuntimeError as e:
        if "no GPU or software adapter" in str(e):
            required("a GPU or Mesa's software rasterizers (mesa-vulkan-drivers)")
        raise


def test_a_learner_steps_and_learns(learner):
    assert learner.epoch == 400
    assert learner.error_m < 0.05
    assert learner.diverged_at is None
    model = learner.model
    assert model.learned_for == 400 and model.n_inputs == 1


def test_a_frame_is_an_rgba_array_and_a_png(learner):
    frame = frame_of(learner, width=320, height=180)
    pixels = frame.array
    assert pixels.shape == (180, 320, 4) and pixels.dtype == np.uint8
    assert np.array_equal(np.asarray(frame), pixels)
    assert len(np.unique(pixels.reshape(-1, 4), axis=0)) > 10, "the frame is drawn, not blank"
    png = frame._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_one_view_and_a_target(learner, tmp_path):
    frame = frame_of(learner, width=200, height=200, view="learning-curve", legend=True)
    assert frame.width == 200
    frame_of(learner, width=200, height=120, reach=[0.5]).save(tmp_path / "f.png")
    assert (tmp_path / "f.png").read_bytes()[:4] == b"\x89PNG"


def test_bad_frame_options(learner):
    with pytest.raises(ValueError, match="view"):
        learner.render(view="sideways")
    with pytest.raises(ValueError, match="size"):
        learner.render(width=4)
    with pytest.raises(ValueError, match="reach"):
        learner.render(reach=[0.1, 0.2])


def test_an_online_learner_steps_samples_and_draws_its_map():
    learner = babble.Learner(babble.Config("fig8-position", learning="online", learning_rate=0.5))
    start = learner.error_m
    learner.run(3000)
    assert learner.epoch == 3000
    assert learner.error_m < start
    assert learner.model.kind == "llm"
    frame = learner.render(width=320, height=200)
    assert frame.array.shape == (200, 320, 4)
