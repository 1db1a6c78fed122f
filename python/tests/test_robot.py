"""babble.Robot: built-ins and URDF files, joints, limits and forward kinematics."""

import numpy as np
import pytest

import babble


def test_a_built_in_robot():
    robot = babble.Robot("ur5")
    assert robot.n_joints == 6 and len(robot.joints) == 6
    assert robot.limits.shape == (6, 2)
    x = robot.fk(np.zeros((4, 6)))
    assert x.shape == (4, 3)
    assert robot.fk(np.zeros(6)).shape == (3,)


def test_fk_agrees_with_a_model_of_the_robot(ur5_model, rng):
    robot = babble.Robot("ur5")
    low, high = robot.limits.T
    q = rng.uniform(low / 4, high / 4, size=(10, 6))
    np.testing.assert_allclose(robot.fk(q), ur5_model.fk(q), atol=1e-12)


def test_a_urdf_file_with_its_effector(tmp_path):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(
        """<robot name="arm">
  <link name="base"/><link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="tip"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>"""
    )
    robot = babble.Robot(str(urdf), effector_link="tip", effector_point=[0.2, 0, 0])
    assert robot.joints == ["j1"] and robot.effector_link == "tip"
    np.testing.assert_allclose(robot.fk([[np.pi / 2]]), [[0.0, 0.2, 0.5]], atol=1e-12)


@pytest.mark.parametrize(
    "args, kwargs, words",
    [
        (("no-such-robot",), {}, "no built-in robot or file"),
        (("planar",), {}, "planar arm"),
        (("ur5",), {"effector_link": "nowhere"}, "nowhere"),
        (("ur5",), {"effector_point": [0, float("nan"), 0]}, "finite"),
    ],
)
def test_bad_robots_raise_robot_error(args, kwargs, words):
    with pytest.raises(babble.RobotError, match=words):
        babble.Robot(*args, **kwargs)


def test_bad_postures_raise_value_error():
    robot = babble.Robot("ur5")
    with pytest.raises(ValueError, match=r"shape \(2, 5\)"):
        robot.fk(np.zeros((2, 5)))
    with pytest.raises(ValueError, match="NaN"):
        robot.fk(np.full((1, 6), np.nan))
    with pytest.raises(ValueError, match="dtype"):
        robot.fk(np.zeros((1, 6), dtype=np.int32))
