"""babble from Python: goal babbling (Rolf, Steil, Gienger 2010) with numpy arrays in and out.

>>> import babble
>>> config = babble.Config("fig8-position", epochs=200)
>>> result = babble.run(config, trials=4, seed=1)      # trials in parallel, GIL released
>>> result.curves["error_mean_m"].shape                 # one row per evaluation of each trial
(8,)
>>> model = result.models[0]
>>> model.ik([[0.3, 0.5]]).shape                        # (N, n) targets -> (N, m) postures
(1, 3)

Configs take the command line's keys (``babble.keys()``) and presets (``babble.presets()``).
A robot of your own, simulated or real, learns through ask/tell: ``babble.BatchAskTell`` asks
for an epoch's postures at a time, ``babble.OnlineAskTell`` for one.
"""

from ._babble import (
    AskTellError,
    BatchAskTell,
    Config,
    ConfigError,
    Learner,
    Model,
    ModelError,
    OnlineAskTell,
    Robot,
    RobotError,
    RunResult,
    __version__,
    keys,
    presets,
    run,
)

try:
    from ._babble import Frame
except ImportError:  # built without the `render` feature
    pass

__all__ = [
    "AskTellError",
    "BatchAskTell",
    "Config",
    "ConfigError",
    "Frame",
    "Learner",
    "Model",
    "ModelError",
    "OnlineAskTell",
    "Robot",
    "RobotError",
    "RunResult",
    "__version__",
    "keys",
    "presets",
    "run",
]
