"""Device spec strings, shared by the GUI and the CLI.

- ``sim`` or ``sim:seed=3,pace=fast``: the simulated bench, with any of its parameters;
- ``serial:<pyserial URL>[?baud=921600&format=binary…]``: a measuring channel on a serial port.
  The options this program knows (see :class:`SerialOptions`) are taken from the URL's query;
  any others stay in the URL for pyserial (``socket://host:7000?logging=debug``);
- ``replay:<file>``: a recorded .txt/.xlsx file played back at its recorded rate.
"""

from __future__ import annotations

from dataclasses import fields
from pathlib import Path
from urllib.parse import parse_qsl, urlencode

from gyrosoft.acquisition.device import Device
from gyrosoft.acquisition.serial_device import SerialDevice, SerialOptions
from gyrosoft.acquisition.sim_model import SimParams
from gyrosoft.acquisition.simulator import SimulatorDevice
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message, MessageError
from gyrosoft.storage.replay import ReplayDevice

KINDS = ("sim", "serial", "replay")
_TRUE, _FALSE = ("1", "true", "yes", "on"), ("0", "false", "no", "off")


class DeviceSpecError(MessageError, ValueError):
    """A device spec that cannot be used; the message names the part that is wrong.

    *detail* is the reason without the spec (a Message: *text* marked in the Device context with
    its fields), for a dialog that shows it beside the field it concerns rather than as spec
    syntax."""

    CONTEXT = "Device"

    def __init__(self, spec: str, text: str | Message, /, **params: object) -> None:
        self.spec = spec
        self.detail = text if isinstance(text, Message) else Message(self.CONTEXT, text, params)
        super().__init__(
            QT_TRANSLATE_NOOP("Device", "device spec {spec!r}: {detail}"), spec=spec, detail=self.detail
        )


def parse_options(spec: str, text: str) -> dict[str, str]:
    options: dict[str, str] = {}
    for part in filter(None, (p.strip() for p in text.split(","))):
        name, sep, value = part.partition("=")
        if not sep or not name.strip():
            raise DeviceSpecError(
                spec, QT_TRANSLATE_NOOP("Device", "expected name=value, got {part!r}"), part=part
            )
        options[name.strip()] = value.strip()
    return options


def _typed(spec: str, name: str, raw: str, kind: str) -> object:
    """*raw* as the field type named *kind* ("int", "float | None", "bool | None", "str" …)."""
    try:
        if "bool" in kind:
            if raw.lower() in _TRUE:
                return True
            if raw.lower() in _FALSE:
                return False
            raise ValueError
        if "int" in kind:
            return int(raw)
        if "float" in kind:
            return float(raw)
        return raw
    except ValueError:
        if "bool" in kind:
            text = QT_TRANSLATE_NOOP("Device", "{name}={raw!r} is not a yes/no value (1/0)")
        elif "int" in kind:
            text = QT_TRANSLATE_NOOP("Device", "{name}={raw!r} is not a whole number")
        else:
            text = QT_TRANSLATE_NOOP("Device", "{name}={raw!r} is not a number")
        raise DeviceSpecError(spec, text, name=name, raw=raw) from None


def sim_params(spec: str, options: dict[str, str]) -> SimParams:
    known = {f.name: f for f in fields(SimParams)}
    values: dict[str, object] = {}
    for name, raw in options.items():
        if name not in known:
            raise DeviceSpecError(
                spec,
                QT_TRANSLATE_NOOP("Device", "unknown simulator parameter {name!r} (known: {known})"),
                name=name,
                known=", ".join(sorted(known)),
            )
        values[name] = _typed(spec, name, raw, str(known[name].type))
    params = SimParams(**values)  # type: ignore[arg-type]
    problems = params.validate()
    if problems:
        raise DeviceSpecError(spec, problems[0])
    return params


def serial_options(spec: str, text: str) -> SerialOptions:
    url, _, query = text.partition("?")
    known = {f.name: f for f in fields(SerialOptions) if f.name != "url"}
    ours: dict[str, object] = {}
    theirs: list[tuple[str, str]] = []
    for name, raw in parse_qsl(query, keep_blank_values=True):
        if name in known:
            ours[name] = _typed(spec, name, raw, str(known[name].type))
        else:
            theirs.append((name, raw))
    if theirs:
        url = f"{url}?{urlencode(theirs)}"
    options = SerialOptions(url=url, **ours)  # type: ignore[arg-type]
    problems = options.validate()
    if problems:
        raise DeviceSpecError(spec, problems[0])
    return options


def open_device(spec: str) -> Device:
    """A device for *spec*, not yet opened. Raises DeviceSpecError naming what is wrong."""
    kind, _, rest = spec.strip().partition(":")
    if kind == "sim":
        return SimulatorDevice(sim_params(spec, parse_options(spec, rest)))
    if kind == "serial":
        return SerialDevice(serial_options(spec, rest))
    if kind == "replay":
        if not rest:
            raise DeviceSpecError(
                spec, QT_TRANSLATE_NOOP("Device", "name the file to replay, e.g. replay:run.txt")
            )
        return ReplayDevice(Path(rest).expanduser())
    raise DeviceSpecError(
        spec,
        QT_TRANSLATE_NOOP("Device", "unknown device kind {kind!r} (known: {known})"),
        kind=kind,
        known=", ".join(KINDS),
    )


def serial_spec(options: SerialOptions) -> str:
    """The spec string for *options* (the inverse of :func:`serial_options`), defaults left out."""
    defaults = SerialOptions(url=options.url)
    query = []
    for f in fields(SerialOptions):
        value = getattr(options, f.name)
        if f.name == "url" or value == getattr(defaults, f.name):
            continue
        query.append(
            (
                f.name,
                ("1" if value else "0")
                if isinstance(value, bool)
                else f"{value:g}"
                if isinstance(value, float)
                else str(value),
            )
        )
    url, _, theirs = options.url.partition("?")
    params = "&".join(p for p in (theirs, urlencode(query)) if p)
    return f"serial:{url}" + (f"?{params}" if params else "")
