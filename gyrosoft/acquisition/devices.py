"""Device spec strings, shared by the GUI and the CLI: ``sim`` or ``sim:seed=3,pace=fast``."""

from __future__ import annotations

from dataclasses import fields

from gyrosoft.acquisition.device import Device
from gyrosoft.acquisition.sim_model import SimParams
from gyrosoft.acquisition.simulator import SimulatorDevice

KINDS = ("sim",)


class DeviceSpecError(ValueError):
    """A device spec that cannot be used; the message names the part that is wrong."""


def parse_options(spec: str, text: str) -> dict[str, str]:
    options: dict[str, str] = {}
    for part in filter(None, (p.strip() for p in text.split(","))):
        name, sep, value = part.partition("=")
        if not sep or not name.strip():
            raise DeviceSpecError(f"device spec {spec!r}: expected name=value, got {part!r}")
        options[name.strip()] = value.strip()
    return options


def sim_params(spec: str, options: dict[str, str]) -> SimParams:
    known = {f.name: f for f in fields(SimParams)}
    values: dict[str, object] = {}
    for name, raw in options.items():
        if name not in known:
            raise DeviceSpecError(
                f"device spec {spec!r}: unknown simulator parameter {name!r} "
                f"(known: {', '.join(sorted(known))})"
            )
        kind = known[name].type
        try:
            if kind == "str":
                values[name] = raw
            elif "int" in kind:
                values[name] = int(raw)
            else:
                values[name] = float(raw)
        except ValueError:
            what = "whole number" if "int" in kind else "number"
            raise DeviceSpecError(f"device spec {spec!r}: {name}={raw!r} is not a {what}") from None
    params = SimParams(**values)  # type: ignore[arg-type]
    problems = params.validate()
    if problems:
        raise DeviceSpecError(f"device spec {spec!r}: {problems[0]}")
    return params


def open_device(spec: str) -> Device:
    """A device for *spec*, not yet opened. Raises DeviceSpecError naming what is wrong."""
    kind, _, rest = spec.strip().partition(":")
    if kind == "sim":
        return SimulatorDevice(sim_params(spec, parse_options(spec, rest)))
    raise DeviceSpecError(f"device spec {spec!r}: unknown device kind {kind!r} (known: {', '.join(KINDS)})")
