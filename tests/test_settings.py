from __future__ import annotations

import json

import pytest

from gyrosoft.settings import AcquisitionSettings, SettingsFile


def fields_of(settings: AcquisitionSettings) -> set[str]:
    return {e.field for e in settings.validate()}


def test_defaults_are_the_old_programs_and_valid():
    s = AcquisitionSettings()
    assert (s.step_ms, s.points, s.channels, s.gain) == (500.0, 50, 2, 1.0)
    assert s.validate() == []
    assert s.sample_rate_hz == pytest.approx(100.0)
    assert s.sample_period_s == pytest.approx(0.010)
    assert s.target_samples is None


def test_task_5_five_seconds_with_a_10_ms_step():
    s = AcquisitionSettings(step_ms=500, points=50, length_s=5)
    assert s.target_samples == 500


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        ({"step_ms": 0}, "step_ms"),
        ({"step_ms": float("nan")}, "step_ms"),
        ({"points": 0}, "points"),
        ({"points": 2_000_000}, "points"),
        ({"step_ms": 1, "points": 1000}, "points"),  # 1 µs period: too fast
        ({"channels": 0}, "channels"),
        ({"channels": 9}, "channels"),
        ({"gain": 0}, "gain"),
        ({"gain": -2}, "gain"),
        ({"vmin": 5, "vmax": -5}, "vmax"),
        ({"vmin": -500}, "vmin"),
        ({"length_s": -1}, "length_s"),
        ({"length_s": 0.001}, "length_s"),  # shorter than the 10 ms sample period
    ],
)
def test_each_bad_value_is_named(changes, field):
    errors = AcquisitionSettings(**changes).validate()
    assert field in {e.field for e in errors}
    assert all(e.message and "{" not in e.message for e in errors)


def test_all_problems_are_reported_at_once():
    s = AcquisitionSettings(step_ms=-1, channels=12, gain=0)
    assert fields_of(s) == {"step_ms", "channels", "gain"}


def test_from_dict_converts_and_names_non_numbers():
    s = AcquisitionSettings.from_dict({"step_ms": "250", "points": "25", "channels": 4.0})
    assert (s.step_ms, s.points, s.channels) == (250.0, 25, 4)
    with pytest.raises(ValueError, match="points"):
        AcquisitionSettings.from_dict({"points": "2.5"})
    with pytest.raises(ValueError, match="gain"):
        AcquisitionSettings.from_dict({"gain": "much"})
    with pytest.raises(ValueError, match="channels"):
        AcquisitionSettings.from_dict({"channels": True})


def test_settings_persist_between_runs(tmp_path):
    file = SettingsFile(tmp_path / "s.json")
    chosen = AcquisitionSettings(step_ms=100, points=1000, channels=4, gain=2, vmin=0, vmax=3.3, length_s=60)
    file.update("acquisition", chosen.to_dict())
    file.update("ui", {"axes": {"x_mode": "follow"}})
    loaded, warning = SettingsFile(tmp_path / "s.json").load_acquisition()
    assert warning is None
    assert loaded == chosen
    assert file.read()[0]["ui"] == {"axes": {"x_mode": "follow"}}


def test_a_damaged_settings_file_falls_back_to_defaults_and_is_kept(tmp_path):
    path = tmp_path / "s.json"
    path.write_text("{not json", encoding="utf-8")
    loaded, warning = SettingsFile(path).load_acquisition()
    assert loaded == AcquisitionSettings()
    assert "damaged" in str(warning) and str(path) in str(warning)
    assert (tmp_path / "s.damaged.json").read_text(encoding="utf-8") == "{not json"


def test_stored_invalid_settings_are_not_used(tmp_path):
    path = tmp_path / "s.json"
    path.write_text(json.dumps({"acquisition": {"channels": 99}}), encoding="utf-8")
    loaded, warning = SettingsFile(path).load_acquisition()
    assert loaded == AcquisitionSettings()
    assert "Channels" in str(warning)


def test_the_default_location_follows_the_environment(config_dir):
    assert SettingsFile().path == config_dir / "settings.json"
