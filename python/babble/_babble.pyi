"""Types of babble's compiled module; `babble` re-exports every name here."""

from os import PathLike
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = Union[npt.NDArray[np.float64], Sequence[float], Sequence[Sequence[float]]]
Path = Union[str, "PathLike[str]"]

class ConfigError(ValueError):
    """A config is not valid (unknown key, wrong type, out of range, unknown preset); the
    message is the command line's."""

    key: Optional[str]
    """The key at fault, or None when no one key is."""

class ModelError(ValueError):
    """A model file can't be read or used."""

class RobotError(ValueError):
    """A robot can't be loaded."""

def keys() -> dict[str, dict[str, Optional[str]]]:
    """Every config key: name -> {"type", "allowed", "unit", "default", "meaning"}, as
    `babble keys` lists them."""

def presets() -> dict[str, str]:
    """The built-in presets: name -> description."""

class Config:
    """A checked config. `preset` (see `presets()`) or `file` (a TOML config) gives the keys
    to start from, then each keyword sets one key (see `keys()`) as `--set KEY=VALUE` does.
    Raises ConfigError for an unknown key or a value the command line would refuse."""

    def __init__(
        self, preset: Optional[str] = None, *, file: Optional[Path] = None, **keys: Any
    ) -> None: ...
    def replace(self, **keys: Any) -> Config:
        """A copy with `keys` changed, checked again."""
    def to_toml(self) -> str:
        """Every key as TOML, as `babble run --config FILE` reads it."""
    def to_dict(self) -> dict[str, Any]:
        """Every key and its resolved value."""
    def __getitem__(self, key: str) -> Any: ...
    @property
    def learning(self) -> str:
        """"batch" or "online"."""
    @property
    def epochs(self) -> int: ...
    @property
    def trials(self) -> int: ...
    @property
    def seed(self) -> int: ...
    @property
    def robot(self) -> str: ...

class Model:
    """A learned inverse kinematics g(x*): joint values (radians, metres for prismatic
    joints) for targets x* (metres). Inputs are float64 arrays; another dtype, a wrong shape
    or a non-finite value raises ValueError."""

    @staticmethod
    def load(path: Path, *, robot_file: Optional[Path] = None) -> Model:
        """Reads and checks a model file (`babble-ik/1`)."""
    def save(self, path: Path) -> None:
        """Writes the model file, as `babble ik` reads it."""
    def to_json(self) -> str: ...
    def ik(self, x: ArrayLike) -> npt.NDArray[np.float64]:
        """g(x*) for (N, n) targets: (N, m) postures, clamped to the joint limits; (n,) gives
        (m,)."""
    def fk(self, q: ArrayLike) -> npt.NDArray[np.float64]:
        """Where the effector arrives at (N, m) postures: (N, n) observed coordinates."""
    def refine(
        self,
        x: ArrayLike,
        q: Optional[ArrayLike] = None,
        *,
        max_steps: int = 100,
        tolerance_m: float = 1e-4,
        damping_m: float = 1e-2,
    ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.bool_]]:
        """Damped least squares from `q` (default g(x)) towards `x` within the joint limits:
        (q, error_m, converged)."""
    def in_region(self, x: ArrayLike) -> npt.NDArray[np.bool_]:
        """Whether each target lies in the box of X* the model was trained on."""
    @property
    def joints(self) -> list[str]: ...
    @property
    def axes(self) -> list[str]: ...
    @property
    def n_inputs(self) -> int: ...
    @property
    def n_joints(self) -> int: ...
    @property
    def limits(self) -> npt.NDArray[np.float64]:
        """(m, 2) [lower, upper], NaN where a joint has none."""
    @property
    def home(self) -> npt.NDArray[np.float64]: ...
    @property
    def region(self) -> npt.NDArray[np.float64]:
        """(n, 2) box of X*, metres."""
    @property
    def kind(self) -> str:
        """"polynomial" or "llm"."""
    @property
    def learned_for(self) -> int: ...
    @property
    def error_m(self) -> float: ...

class Robot:
    """A built-in robot (`ur5`, `panda`, `humanoid15`) or a URDF file: the chain from its
    root to the effector point."""

    def __init__(
        self,
        robot: Path,
        *,
        effector_link: Optional[str] = None,
        effector_point: Optional[Sequence[float]] = None,
    ) -> None: ...
    def fk(self, q: ArrayLike) -> npt.NDArray[np.float64]:
        """Effector positions (N, 3), metres, for (N, m) postures."""
    @property
    def joints(self) -> list[str]: ...
    @property
    def joint_kinds(self) -> list[str]: ...
    @property
    def limits(self) -> npt.NDArray[np.float64]: ...
    @property
    def n_joints(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def effector_link(self) -> str: ...
    @property
    def effector_point(self) -> npt.NDArray[np.float64]: ...

class RunResult:
    """What `run` returns."""

    @property
    def curves(self) -> dict[str, npt.NDArray[Any]]:
        """Columns trial, epoch, samples, error_mean_m, error_rms_m, elapsed_s: one row per
        evaluation of each trial."""
    def to_pandas(self) -> Any:
        """The curves as a pandas DataFrame."""
    @property
    def models(self) -> list[Optional[Model]]: ...
    @property
    def final_error_m(self) -> npt.NDArray[np.float64]: ...
    @property
    def diverged_at(self) -> list[Optional[int]]: ...
    @property
    def summary(self) -> dict[str, Any]: ...
    def __len__(self) -> int: ...

def run(
    config: Config,
    *,
    trials: Optional[int] = None,
    epochs: Optional[int] = None,
    samples: Optional[int] = None,
    seed: Optional[int] = None,
) -> RunResult:
    """Every trial of `config` in parallel with the GIL released (batch or online learning);
    the keywords set those keys first. Ctrl-C stops it and raises KeyboardInterrupt."""

class Frame:
    """A drawn frame; Jupyter shows it as PNG."""

    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def array(self) -> npt.NDArray[np.uint8]:
        """(height, width, 4) RGBA."""
    def __array__(self, dtype: Any = None, copy: Optional[bool] = None) -> npt.NDArray[Any]: ...
    def to_png(self) -> bytes: ...
    def _repr_png_(self) -> bytes: ...
    def save(self, path: Path) -> None: ...

class Learner:
    """One trial stepped from Python: a step is an epoch, or one sample of online learning."""

    def __init__(self, config: Config, *, trial: int = 0) -> None: ...
    def run(self, epochs: int) -> None:
        """Runs more epochs (samples, online) with the GIL released; Ctrl-C stops it."""
    @property
    def epoch(self) -> int: ...
    @property
    def error_m(self) -> float: ...
    @property
    def diverged_at(self) -> Optional[int]: ...
    @property
    def model(self) -> Model: ...
    def render(
        self,
        *,
        width: int = 960,
        height: int = 540,
        view: str = "frame",
        legend: bool = False,
        reach: Optional[Sequence[float]] = None,
    ) -> Frame:
        """The views now, drawn with no display."""

class AskTellError(ValueError):
    """An ask/tell learner refused a call; the learner is as it was before it."""

class BatchAskTell:
    """Batch goal babbling with the robot in Python: `ask()` gives an epoch's postures (K, m)
    to execute open-loop, `tell(x)` takes where the effector went (K, n). `limits` (m, 2)
    uses NaN or ±inf for no limit; `home` defaults to the config's home posture; `normalised`
    to the config's `normalise_joints` when every limit is finite."""

    def __init__(
        self,
        config: Config,
        *,
        limits: Optional[ArrayLike] = None,
        home: Optional[ArrayLike] = None,
        normalised: Optional[bool] = None,
        seed: Optional[int] = None,
        trial: int = 0,
    ) -> None: ...
    def ask(self) -> npt.NDArray[np.float64]: ...
    def tell(self, x: ArrayLike) -> None: ...
    def ask_evaluation(self) -> npt.NDArray[np.float64]: ...
    def tell_evaluation(self, x: ArrayLike) -> float: ...
    def ik(self, x: ArrayLike) -> npt.NDArray[np.float64]: ...
    @property
    def evaluation_targets(self) -> npt.NDArray[np.float64]: ...
    @property
    def epoch(self) -> int: ...
    @property
    def diverged_at(self) -> Optional[int]: ...
    @property
    def n_joints(self) -> int: ...
    @property
    def n_inputs(self) -> int: ...
    @property
    def model(self) -> Model:
        """The model so far, as a model file of the config's robot holds it."""

class OnlineAskTell:
    """Online goal babbling with the robot in Python: `ask()` gives one posture (m,),
    `tell(x)` where it went (n,); the first ask is the home posture."""

    def __init__(
        self,
        config: Config,
        *,
        limits: Optional[ArrayLike] = None,
        home: Optional[ArrayLike] = None,
        normalised: Optional[bool] = None,
        seed: Optional[int] = None,
        trial: int = 0,
    ) -> None: ...
    def ask(self) -> npt.NDArray[np.float64]: ...
    def tell(self, x: ArrayLike) -> None: ...
    def ask_evaluation(self) -> npt.NDArray[np.float64]: ...
    def tell_evaluation(self, x: ArrayLike) -> float: ...
    def ik(self, x: ArrayLike) -> npt.NDArray[np.float64]: ...
    @property
    def evaluation_targets(self) -> npt.NDArray[np.float64]: ...
    @property
    def samples(self) -> int: ...
    @property
    def n_joints(self) -> int: ...
    @property
    def n_inputs(self) -> int: ...
    @property
    def model(self) -> Optional[Model]: ...
