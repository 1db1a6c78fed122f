"""babble.keys(), babble.presets() and babble.Config: the command line's rules and messages."""

import pytest

import babble


def test_keys_lists_every_key_with_its_meaning():
    keys = babble.keys()
    assert "range_rad" in keys and "epochs" in keys and "learning" in keys
    for name, spec in keys.items():
        assert set(spec) == {"type", "allowed", "unit", "default", "meaning"}, name
        assert spec["meaning"], name


def test_presets_are_the_command_lines():
    presets = babble.presets()
    assert {"fig7-height", "fig8-position", "ur5"} <= set(presets)


def test_a_preset_with_keys():
    config = babble.Config("fig8-position", range_rad=0.3, epochs=50)
    assert config["range_rad"] == 0.3
    assert config.epochs == 50
    assert config.learning == "batch"
    assert "range_rad = 0.3" in config.to_toml()


def test_keys_without_a_preset_and_replace():
    config = babble.Config(joints=4, epochs=10)
    assert config["joints"] == 4
    other = config.replace(epochs=20)
    assert other.epochs == 20 and config.epochs == 10


def test_a_config_file(tmp_path):
    config = babble.Config("fig7-height", epochs=33)
    path = tmp_path / "c.toml"
    path.write_text(config.to_toml())
    assert babble.Config(file=path) == config


def test_an_unknown_key_names_it_and_the_closest():
    with pytest.raises(babble.ConfigError) as error:
        babble.Config("fig8-position", range_radd=0.3)
    assert error.value.key == "range_radd"
    assert "did you mean `range_rad`" in str(error.value)
    assert isinstance(error.value, ValueError)


@pytest.mark.parametrize(
    "keys, key, words",
    [
        ({"range_rad": "wide"}, "range_rad", "expected a number"),
        ({"epochs": -1}, "epochs", "epochs"),
        ({"strategy": "random"}, "strategy", "strategy"),
        ({"range_rad": float("nan")}, "range_rad", "range_rad"),
        ({"joints": 0}, "joints", "joints"),
    ],
)
def test_bad_values_raise_config_error_naming_the_key(keys, key, words):
    with pytest.raises(babble.ConfigError) as error:
        babble.Config("fig8-position", **keys)
    assert error.value.key == key
    assert words in str(error.value)


def test_an_unknown_preset():
    with pytest.raises(babble.ConfigError, match="did you mean `fig8-position`") as error:
        babble.Config("fig8-positon")
    assert error.value.key is None


def test_a_value_python_cannot_give_as_toml():
    with pytest.raises(TypeError, match="epochs"):
        babble.Config(epochs=object())
    with pytest.raises(TypeError, match="too large"):
        babble.Config(epochs=2**70)


def test_numpy_values_are_config_values():
    import numpy as np

    config = babble.Config("fig8-position", range_rad=np.float64(0.25), home_rad=np.zeros(3))
    assert config["range_rad"] == 0.25
    assert config["home_rad"] == [0.0, 0.0, 0.0]
