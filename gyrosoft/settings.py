"""Typed acquisition settings, their validation, and the file they persist in.

The old Gyrosoft described a run by Step (the duration of one measurement block, 500 ms by
default), Points (samples taken within one step), Channels and Gain. The sample period follows
as Step/Points; it is derived, never stored, so that the two can never disagree.

Validation returns every problem at once, each naming its field, so that a dialog can mark all
offending fields and a command line can name the argument.
"""

from __future__ import annotations

import json
import math
import os
import secrets
import sys
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path
from typing import Any

from gyrosoft.files import in_use
from gyrosoft.files.folders import documents_folder
from gyrosoft.files.in_use import FileInUseError
from gyrosoft.files.names import name_problem
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message, MessageError

CONTEXT = "Settings"

MAX_CHANNELS = 8
MIN_SAMPLE_PERIOD_S = 10e-6  # 100 kS/s per channel: beyond what a USB serial ADC can carry
MAX_STEP_MS = 3_600_000.0
MAX_POINTS = 1_000_000
MIN_GAIN = 1e-3  # below it the volts of one code overflow what a file can hold (a gain of 1e-308)
MAX_GAIN = 10_000.0
MAX_ABS_VOLTS = 100.0
MIN_RANGE_V = 1e-3  # the narrowest ADC input range: narrower ones make codes of nothing but rounding
MAX_LENGTH_S = 7 * 24 * 3600.0

#: ADC input ranges offered in the settings dialog (volts at the ADC input, before the gain).
RANGE_PRESETS: tuple[tuple[float, float], ...] = (
    (-10.0, 10.0),
    (-5.0, 5.0),
    (-2.5, 2.5),
    (-1.0, 1.0),
    (0.0, 10.0),
    (0.0, 5.0),
    (0.0, 3.3),
)


class SettingValueError(MessageError, ValueError):
    """A stored or typed-in value that is not a number at all, naming the field."""

    CONTEXT = "Settings"


NOT_A_NUMBER = QT_TRANSLATE_NOOP("Settings", "{field}: expected a number, got {raw!r}")


@dataclass(frozen=True)
class SettingError:
    """One invalid field: which one, and why, in translatable English."""

    field: str
    text: str
    params: dict[str, Any]

    @property
    def message(self) -> str:
        return self.text.format(**self.params)


@dataclass(frozen=True)
class AcquisitionSettings:
    """What the operator sets before pressing Start.

    The ADC input range is in volts at the ADC input; the amplifier gain sits before it, so a
    sensor voltage U reaches the ADC as U·gain.
    """

    step_ms: float = 500.0
    points: int = 50
    channels: int = 2
    gain: float = 1.0
    vmin: float = -5.0
    vmax: float = 5.0
    length_s: float = 0.0  # 0 = record until Stop

    @property
    def sample_rate_hz(self) -> float:
        """Samples per second per channel."""
        return self.points / (self.step_ms / 1000.0)

    @property
    def sample_period_s(self) -> float:
        return (self.step_ms / 1000.0) / self.points

    @property
    def target_samples(self) -> int | None:
        """Samples per channel to record, or None to record until Stop."""
        if self.length_s <= 0:
            return None
        return max(1, round(self.length_s * self.sample_rate_hz))

    def validate(self) -> list[SettingError]:
        """Every problem with these settings; an empty list means they can be used."""
        errors: list[SettingError] = []

        def bad(name: str, text: str, **params: Any) -> None:
            errors.append(SettingError(name, text, params))

        if not _finite(self.step_ms) or not 1.0 <= self.step_ms <= MAX_STEP_MS:
            bad(
                "step_ms",
                QT_TRANSLATE_NOOP("Settings", "Step must be from 1 to {max:g} ms (got {value})."),
                max=MAX_STEP_MS,
                value=self.step_ms,
            )
        if not isinstance(self.points, int) or not 1 <= self.points <= MAX_POINTS:
            bad(
                "points",
                QT_TRANSLATE_NOOP("Settings", "Points must be a whole number from 1 to {max} (got {value})."),
                max=MAX_POINTS,
                value=self.points,
            )
        # The checks of Step/Points together need both valid on their own, not every field valid:
        # a wrong gain must not hide a too-fast rate.
        timing_valid = not any(e.field in ("step_ms", "points") for e in errors)
        if timing_valid and self.sample_period_s < MIN_SAMPLE_PERIOD_S:
            bad(
                "points",
                QT_TRANSLATE_NOOP(
                    "Settings",
                    "Step/Points gives a sample period of {period:.3g} µs; the shortest is "
                    "{min:g} µs ({rate:g} samples/s per channel).",
                ),
                period=self.sample_period_s * 1e6,
                min=MIN_SAMPLE_PERIOD_S * 1e6,
                rate=1.0 / MIN_SAMPLE_PERIOD_S,
            )
        if not isinstance(self.channels, int) or not 1 <= self.channels <= MAX_CHANNELS:
            bad(
                "channels",
                QT_TRANSLATE_NOOP("Settings", "Channels must be from 1 to {max} (got {value})."),
                max=MAX_CHANNELS,
                value=self.channels,
            )
        if not _finite(self.gain) or not MIN_GAIN <= self.gain <= MAX_GAIN:
            bad(
                "gain",
                QT_TRANSLATE_NOOP("Settings", "Gain must be from {min:g} to {max:g} (got {value})."),
                min=MIN_GAIN,
                max=MAX_GAIN,
                value=self.gain,
            )
        for name in ("vmin", "vmax"):
            value = getattr(self, name)
            if not _finite(value) or abs(value) > MAX_ABS_VOLTS:
                bad(
                    name,
                    QT_TRANSLATE_NOOP(
                        "Settings", "Input range ends must be within ±{max:g} V (got {value})."
                    ),
                    max=MAX_ABS_VOLTS,
                    value=value,
                )
        if _finite(self.vmin) and _finite(self.vmax) and self.vmax <= self.vmin:
            bad(
                "vmax",
                QT_TRANSLATE_NOOP(
                    "Settings",
                    "The input range's upper end ({vmax} V) must be above its lower end ({vmin} V).",
                ),
                vmin=self.vmin,
                vmax=self.vmax,
            )
        elif _finite(self.vmin) and _finite(self.vmax) and self.vmax - self.vmin < MIN_RANGE_V:
            bad(
                "vmax",
                QT_TRANSLATE_NOOP(
                    "Settings", "The input range ({vmin} V to {vmax} V) must be at least {min:g} V wide."
                ),
                vmin=self.vmin,
                vmax=self.vmax,
                min=MIN_RANGE_V,
            )
        if not _finite(self.length_s) or not 0.0 <= self.length_s <= MAX_LENGTH_S:
            bad(
                "length_s",
                QT_TRANSLATE_NOOP(
                    "Settings", "Recording length must be from 0 (until Stop) to {max:g} s (got {value})."
                ),
                max=MAX_LENGTH_S,
                value=self.length_s,
            )
        elif timing_valid and 0.0 < self.length_s < self.sample_period_s:
            bad(
                "length_s",
                QT_TRANSLATE_NOOP(
                    "Settings",
                    "Recording length {value:g} s is shorter than one sample period ({period:g} s).",
                ),
                value=self.length_s,
                period=self.sample_period_s,
            )
        return errors

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> AcquisitionSettings:
        """Build settings from stored or typed-in values, converting numbers as needed.

        Raises ValueError naming the field when a value is not a number at all; range problems
        are left to :meth:`validate` so that they are reported all together.
        """
        values: dict[str, Any] = {}
        for f in fields(cls):
            if f.name not in data:
                continue
            raw = data[f.name]
            if isinstance(raw, bool):
                raise SettingValueError(NOT_A_NUMBER, field=f.name, raw=raw)
            try:
                values[f.name] = _as_int(raw) if f.type in ("int", int) else float(raw)
            except (TypeError, ValueError):
                raise SettingValueError(NOT_A_NUMBER, field=f.name, raw=raw) from None
        return replace(cls(), **values)


def _as_int(raw: Any) -> int:
    number = float(raw)
    if not number.is_integer():
        raise ValueError(raw)
    return int(number)


def _finite(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _user_dir(override: str, windows: tuple[str, str], xdg: tuple[str, str]) -> Path:
    """A per-user folder: the *override* variable, else the platform's convention
    (Windows: a known folder variable; macOS: Application Support; Linux: an XDG variable)."""
    if os.environ.get(override):
        return Path(os.environ[override])
    if sys.platform == "win32":
        variable, fallback = windows
        return Path(os.environ.get(variable, Path.home() / fallback)) / "Gyrosoft"
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Application Support" / "Gyrosoft"
    variable, fallback = xdg
    return Path(os.environ.get(variable, Path.home() / fallback)) / "gyrosoft"


def config_dir() -> Path:
    """Where Gyrosoft keeps its settings: ``$GYROSOFT_CONFIG_DIR`` or the platform's place."""
    return _user_dir("GYROSOFT_CONFIG_DIR", ("APPDATA", "AppData/Roaming"), ("XDG_CONFIG_HOME", ".config"))


def data_dir() -> Path:
    """Where Gyrosoft keeps its sessions by default: ``$GYROSOFT_DATA_DIR`` or the platform's place
    (on Windows ``Documents\\Gyrosoft``, where the user sees them: see :mod:`gyrosoft.files.folders`)."""
    if sys.platform == "win32" and not os.environ.get("GYROSOFT_DATA_DIR"):
        return documents_folder() / "Gyrosoft"
    return _user_dir(
        "GYROSOFT_DATA_DIR", ("LOCALAPPDATA", "AppData/Local"), ("XDG_DATA_HOME", ".local/share")
    )


class SettingsFile:
    """A JSON file of named sections (``acquisition``, ``ui`` …), written atomically.

    A damaged file never stops the program: :meth:`read` falls back to defaults and says why,
    and the damaged file is kept beside the new one for the user to inspect. Nor does a file
    that cannot be written (another program holding it open, a full disk): :meth:`write` and
    :meth:`update` say why and leave the file as it was.
    """

    def __init__(self, path: Path | None = None) -> None:
        self.path = path or config_dir() / "settings.json"

    def read(self) -> tuple[dict[str, Any], Message | None]:
        """The stored sections, and a warning when the file could not be used."""
        try:
            text = self.path.read_text(encoding="utf-8")
        except FileNotFoundError:
            return {}, None
        except OSError as exc:
            return {}, Message(
                CONTEXT,
                QT_TRANSLATE_NOOP("Settings", "Cannot read settings file {path}: {reason}; using defaults."),
                {"path": self.path, "reason": exc.strerror},
            )
        try:
            data = json.loads(text)
            if not isinstance(data, dict):
                raise ValueError("not a JSON object")
        except ValueError as exc:
            kept = self.path.with_suffix(".damaged.json")
            try:
                in_use.replace(self.path, kept)
            except OSError as why:
                return {}, Message(
                    CONTEXT,
                    QT_TRANSLATE_NOOP(
                        "Settings",
                        "Settings file {path} is damaged ({reason}) and cannot be set aside ({why}); "
                        "using defaults.",
                    ),
                    {"path": self.path, "reason": str(exc), "why": _words(why)},
                )
            return {}, Message(
                CONTEXT,
                QT_TRANSLATE_NOOP(
                    "Settings",
                    "Settings file {path} is damaged ({reason}); kept it as {kept}, using defaults.",
                ),
                {"path": self.path, "reason": str(exc), "kept": kept.name},
            )
        return data, None

    def write(self, sections: dict[str, Any]) -> Message | None:
        """Store *sections*; None, or why they could not be stored (the file is left as it was,
        and no temporary file is left beside it)."""
        problem = self._name_problem()
        if problem is not None:
            return Message(
                CONTEXT,
                QT_TRANSLATE_NOOP("Settings", "Settings not saved to {path}: {reason}."),
                {"path": self.path, "reason": problem},
            )
        tmp = self.path.with_name(f".{self.path.name}.{secrets.token_hex(4)}.tmp")
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            in_use.check_not_in_use(self.path)
            tmp.write_text(json.dumps(sections, indent=2, sort_keys=True), encoding="utf-8")
            in_use.replace(tmp, self.path)
        except OSError as exc:
            return Message(
                CONTEXT,
                QT_TRANSLATE_NOOP("Settings", "Settings not saved to {path}: {reason}."),
                {"path": self.path, "reason": _words(exc)},
            )
        finally:
            in_use.remove(tmp)
        return None

    def _name_problem(self) -> Message | None:
        """What Windows would refuse in the file's path or in a folder still to be made for it
        (a reserved name, a path too long): said before any folder is made."""
        path = Path(os.path.abspath(self.path))
        to_make = [path, *(folder for folder in path.parents if not folder.exists())]
        return next((p for p in map(name_problem, to_make) if p is not None), None)

    def load_acquisition(self) -> tuple[AcquisitionSettings, Message | None]:
        """The stored acquisition settings, or the defaults with a warning if they are unusable."""
        sections, warning = self.read()
        stored = sections.get("acquisition")
        if stored is None:
            return AcquisitionSettings(), warning
        try:
            settings = AcquisitionSettings.from_dict(stored)
        except (ValueError, TypeError, AttributeError) as exc:
            return AcquisitionSettings(), Message(
                CONTEXT,
                QT_TRANSLATE_NOOP(
                    "Settings", "Stored acquisition settings are unusable ({reason}); using defaults."
                ),
                {"reason": getattr(exc, "message", str(exc))},
            )
        errors = settings.validate()
        if errors:
            first = Message(CONTEXT, errors[0].text, errors[0].params)  # translated in its turn
            return AcquisitionSettings(), Message(
                CONTEXT,
                QT_TRANSLATE_NOOP(
                    "Settings", "Stored acquisition settings are invalid ({reason}); using defaults."
                ),
                {"reason": first},
            )
        return settings, warning

    def update(self, section: str, values: dict[str, Any]) -> Message | None:
        """Replace one section, keeping the others; None, or why it could not be done. A file
        that is there but cannot be read is left alone (writing would lose its other sections)."""
        sections, warning = self.read()
        if warning is not None and self.path.exists():
            return warning
        sections[section] = values
        return self.write(sections)


def _words(exc: OSError) -> Message | str:
    """Why a file operation failed: the in-use sentence, or the system's words."""
    if isinstance(exc, FileInUseError):
        return exc.message
    return exc.strerror or str(exc)
