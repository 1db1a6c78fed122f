"""Ask/tell from Python: the robot's forward kinematics is Python code."""

import numpy as np
import pytest

import babble


@pytest.fixture(scope="module")
def ur5():
    return babble.Robot("ur5")


def test_batch_ask_tell_learns_what_babble_learns(ur5):
    # With babble's own f(q) answering, ask/tell is babble's reference epoch, bit for bit.
    config = babble.Config("ur5", engine="reference", epochs=30, eval_every=10)
    learner = babble.BatchAskTell(config, limits=ur5.limits)
    assert learner.n_joints == 6 and learner.n_inputs == 3
    for _ in range(30):
        q = learner.ask()
        assert q.ndim == 2 and q.shape[1] == 6
        learner.tell(ur5.fk(q))
    assert learner.epoch == 30
    direct = babble.run(config, trials=1).models[0]
    x = learner.evaluation_targets
    assert np.array_equal(learner.ik(x), direct.ik(x))
    assert np.array_equal(learner.model.ik(x), direct.ik(x))
    error_m = learner.tell_evaluation(ur5.fk(learner.ask_evaluation()))
    assert error_m == pytest.approx(direct.error_m, abs=1e-12)


def test_online_ask_tell_one_sample_at_a_time(ur5):
    config = babble.Config("ur5", learning="online", samples=500)
    learner = babble.OnlineAskTell(config, limits=ur5.limits)
    home = learner.ask()
    assert home.shape == (6,)
    np.testing.assert_array_equal(home, np.array(config["home_rad"]))
    learner.tell(ur5.fk(home))
    for _ in range(500):
        learner.tell(ur5.fk(learner.ask()))
    assert learner.samples == 500
    assert learner.ik(learner.evaluation_targets).shape == (learner.evaluation_targets.shape[0], 6)
    assert learner.model.kind == "llm"
    assert np.array_equal(
        babble.run(config, trials=1).models[0].ik(learner.evaluation_targets),
        learner.ik(learner.evaluation_targets),
    )


def test_a_robot_of_your_own():
    # Two links of 1 m observed by the height of their tip: Fig. 5's task.
    def height(q):
        return (np.sin(q[:, 0]) + np.sin(q[:, 0] + q[:, 1]))[:, None]

    learner = babble.BatchAskTell(babble.Config("fig7-height"), home=np.zeros(2))
    for _ in range(300):
        learner.tell(height(learner.ask()))
    q = learner.ik([[0.5]])
    assert abs(height(q)[0, 0] - 0.5) < 0.05


def test_refusals_leave_the_learner_as_it_was(ur5):
    learner = babble.BatchAskTell(babble.Config("ur5"), limits=ur5.limits)
    with pytest.raises(babble.AskTellError, match="ask"):
        learner.tell(np.zeros((3, 3)))
    q = learner.ask()
    with pytest.raises(babble.AskTellError):
        learner.ask()
    with pytest.raises(babble.AskTellError):
        learner.tell(np.zeros((len(q) + 1, 3)))
    with pytest.raises(ValueError, match="NaN"):
        learner.tell(np.full((len(q), 3), np.nan))
    with pytest.raises(ValueError, match="shape"):
        learner.tell(np.zeros((len(q), 2)))
    learner.tell(ur5.fk(q))
    assert learner.epoch == 1


def test_bad_joints():
    config = babble.Config("ur5")
    with pytest.raises(ValueError, match=r"limits has shape"):
        babble.BatchAskTell(config, limits=np.zeros((5, 2)))
    with pytest.raises(babble.AskTellError):
        babble.BatchAskTell(config, limits=np.tile([1.0, -1.0], (6, 1)))
