"""The UR5 of `example-robot-data`, learned through ask/tell with pinocchio as the forward model,
then the same robot learned by babble from the same URDF directly; both IKs' errors on a grid
of targets, which agree up to the rounding of the two forward kinematics.

    pip install ./python pin example-robot-data
    python python/examples/ur5_pinocchio.py [--epochs 1000]
"""

import argparse
import os
import sys
import sysconfig

import numpy as np
import pinocchio

import babble

EFFECTOR_LINK = "tool0"


def ur5_urdf() -> str:
    """The UR5's URDF as `example-robot-data` installs it (under its cmeel prefix)."""
    relative = "share/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"
    roots = [sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"], *sys.path]
    for root in roots:
        path = os.path.join(root, "cmeel.prefix", relative)
        if os.path.isfile(path):
            return path
    raise FileNotFoundError("ur5_robot.urdf of example-robot-data (pip install example-robot-data)")


class PinocchioArm:
    """f(q) by pinocchio: the effector link's origin for postures in babble's joint order."""

    def __init__(self, urdf: str, joints: list):
        self.model = pinocchio.buildModelFromUrdf(urdf)
        self.data = self.model.createData()
        self.frame = self.model.getFrameId(EFFECTOR_LINK)
        # babble's joint order, as indices into pinocchio's configuration vector.
        self.index = [self.model.joints[self.model.getJointId(name)].idx_q for name in joints]

    def fk(self, postures: np.ndarray) -> np.ndarray:
        reached = np.empty((len(postures), 3))
        q = pinocchio.neutral(self.model)
        for i, posture in enumerate(postures):
            q[self.index] = posture
            pinocchio.forwardKinematics(self.model, self.data, q)
            pinocchio.updateFramePlacement(self.model, self.data, self.frame)
            reached[i] = self.data.oMf[self.frame].translation
        return reached


def target_grid(region: np.ndarray, points: int) -> np.ndarray:
    """`points`³ targets spanning the box of X* the learners trained on."""
    axes = [np.linspace(lo, hi, points) for lo, hi in region]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(axes))


def learn(epochs: int, seed: int = 1, grid_points: int = 5) -> dict:
    urdf = ur5_urdf()
    config = babble.Config(
        robot=urdf, effector_link=EFFECTOR_LINK, engine="reference", epochs=epochs, seed=seed
    )
    robot = babble.Robot(urdf, effector_link=EFFECTOR_LINK)
    arm = PinocchioArm(urdf, robot.joints)

    # Ask/tell: babble asks for an epoch's postures, pinocchio says where the flange went.
    learner = babble.BatchAskTell(config, limits=robot.limits)
    for _ in range(epochs):
        learner.tell(arm.fk(learner.ask()))

    # babble alone, from the URDF: the same learning with its own forward kinematics.
    direct = babble.run(config, trials=1).models[0]

    grid = target_grid(direct.region, grid_points)
    asked_q = learner.ik(grid)
    direct_q = direct.ik(grid)
    asked_error_m = np.linalg.norm(arm.fk(asked_q) - grid, axis=1)
    home_error_m = np.linalg.norm(arm.fk(direct.home[None, :]) - grid, axis=1)
    direct_error_m = np.linalg.norm(direct.fk(direct_q) - grid, axis=1)
    return {
        "targets": len(grid),
        "home_error_m": home_error_m,
        "asked_error_m": asked_error_m,
        "direct_error_m": direct_error_m,
        "posture_difference_rad": float(np.max(np.abs(asked_q - direct_q))),
        "fk_difference_m": float(np.max(np.abs(arm.fk(direct_q) - direct.fk(direct_q)))),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--epochs", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    r = learn(args.epochs, args.seed)
    print(f"{r['targets']} targets on a grid over X*, after {args.epochs} epochs")
    for name, errors in [("ask/tell with pinocchio", r["asked_error_m"]),
                         ("babble from the URDF", r["direct_error_m"])]:
        print(f"  {name:<24} mean {1000 * errors.mean():8.3f} mm   max {1000 * errors.max():8.3f} mm")
    print(f"  largest posture difference {r['posture_difference_rad']:.2e} rad; "
          f"the two FKs differ by at most {r['fk_difference_m']:.2e} m")


if __name__ == "__main__":
    main()
