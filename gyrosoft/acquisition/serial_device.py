"""A measuring channel on a serial port (docs/protocol.md), opened from any pyserial URL.

Commands mode when the device answers ``*IDN?`` within 0.5 s (then CONF, START, STOP as the
contract says); listen-only otherwise (whatever it sends is parsed). Binary frames or ASCII
lines, as chosen per device. Faults never crash and never produce a wrong sample: corrupt
bytes are dropped and counted by the parsers, lost samples become gaps of exact length, a
device restart starts a new segment, and a vanished port either ends the run with a message or,
with ``reconnect``, is reopened as soon as it returns.
"""

from __future__ import annotations

import contextlib
import re
import sys
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import serial
import serial.tools.list_ports

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.acquisition.ascii_lines import AsciiLineParser
from gyrosoft.acquisition.device import Block, DeviceError, DeviceInfo, StreamFormat
from gyrosoft.acquisition.protocol import FrameParser, LinkCounters, SequenceTracker
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message
from gyrosoft.settings import AcquisitionSettings

IDN_TIMEOUT_S = 0.5  # the contract: no answer within 0.5 s means a listen-only source
ANSWER_TIMEOUT_S = 2.0
RECONNECT_EVERY_S = 0.5
OFF_GRID_LSB = 0.25  # ASCII volts further than this from an ADC code are counted
# Windows gives a port a 4 KiB receive buffer unless asked: 44 ms of a 921600-baud stream, which a
# busy machine can overrun. Asked for more where pyserial can ask (its Windows ports only).
RX_BUFFER_BYTES = 1 << 20
# What Windows says when another program holds a port open (ERROR_ACCESS_DENIED, WinError 5),
# as pyserial words it: "could not open port 'COM4': PermissionError(13, 'Access is denied.',
# None, 5)" — the middle text is in the system's language, the numbers are not.
WINDOWS_ACCESS_DENIED = re.compile(r"PermissionError\(13,.*,\s*5\)")
PLATFORM = sys.platform  # read when a port fails to open (tests set it)


@dataclass(frozen=True)
class SerialOptions:
    url: str
    baud: int = 921600
    format: str = "binary"  # "binary" frames or "ascii" lines
    values: str = "codes"  # ascii only: the numbers are ADC "codes" or "volts"
    bits: int = 12  # ADC resolution (binary frames must say the same)
    # DTR and RTS are on unless turned off: pyserial asserts both whenever it opens a port (on
    # Windows it writes them into the port's DCB, elsewhere it sets them by ioctl), so there is
    # no "leave them as the driver has them" to offer.
    dtr: bool = True
    rts: bool = True
    reconnect: bool = False
    oversample: int = 1
    silence_s: float = 5.0  # no data for this long ends the run with a message

    def validate(self) -> list[Message]:
        problems: list[Message] = []

        def say(text: str, value: object) -> None:
            problems.append(Message("Device", text, {"value": value}))

        if not self.url:
            problems.append(Message("Device", QT_TRANSLATE_NOOP("Device", "no port given")))
        if self.format not in ("binary", "ascii"):
            say(QT_TRANSLATE_NOOP("Device", "format must be binary or ascii (got {value!r})"), self.format)
        if self.values not in ("codes", "volts"):
            say(QT_TRANSLATE_NOOP("Device", "values must be codes or volts (got {value!r})"), self.values)
        if not 1 <= self.bits <= 16:
            say(QT_TRANSLATE_NOOP("Device", "bits must be 1…16 (got {value})"), self.bits)
        if not 50 <= self.baud <= 100_000_000:
            say(QT_TRANSLATE_NOOP("Device", "baud must be 50…100000000 (got {value})"), self.baud)
        if not 1 <= self.oversample <= 1024:
            say(QT_TRANSLATE_NOOP("Device", "oversample must be 1…1024 (got {value})"), self.oversample)
        if not self.silence_s > 0:
            say(QT_TRANSLATE_NOOP("Device", "silence_s must be positive (got {value})"), self.silence_s)
        return problems


def _printable(text: bytes) -> bool:
    return 0 < len(text) <= 200 and all(32 <= b < 127 or b == 13 for b in text)


# Boards a lab plugs in, by USB vendor (and product) ID: Windows' own driver names every CDC port
# "USB Serial Device" and reports no product string, so the IDs are all it says of the board.
USB_PRODUCTS = {(0x2E8A, 0x0005): "Raspberry Pi Pico", (0x2E8A, 0x000A): "Raspberry Pi Pico"}
USB_VENDORS = {
    0x2E8A: "Raspberry Pi",
    0x2341: "Arduino",
    0x2A03: "Arduino",
    0x0403: "FTDI",
    0x10C4: "Silicon Labs",
    0x1A86: "WCH",
    0x303A: "Espressif",
    0x239A: "Adafruit",
}
DRIVER_MAKERS = ("microsoft",)  # Windows' inbox usbser.sys: the driver's maker, not the board's


def list_ports() -> list[tuple[str, str]]:
    """(device, description) of the serial ports present now, in natural order (COM2 before
    COM10), the description one an operator recognises ("Raspberry Pi Pico (2E8A:0005)"), or ''
    when the system knows nothing about the port."""
    return [(p.device, port_description(p)) for p in sorted(serial.tools.list_ports.comports())]


def port_description(port: object) -> str:
    """What a port is, from what pyserial knows of it, with its USB VID:PID when it has one.

    The USB product and manufacturer when the system reports them (Linux, macOS: "Raspberry Pi" +
    "Pico"); else a board known by its IDs (Windows reports no product string); else the port's
    description without the filler pyserial and Windows put there ("n/a", the port's own name, a
    trailing "(COM4)"), led by the board's maker when the IDs name one."""
    vid, pid = getattr(port, "vid", None), getattr(port, "pid", None)
    ids = f"({vid:04X}:{pid:04X})" if isinstance(vid, int) and isinstance(pid, int) else ""
    return " ".join(part for part in (_board_name(port, vid, pid), ids) if part)


def _board_name(port: object, vid: object, pid: object) -> str:
    device = str(getattr(port, "device", "") or "")
    manufacturer = str(getattr(port, "manufacturer", "") or "").strip()
    product = str(getattr(port, "product", "") or "").strip()
    if product:  # the maker once: "Arduino Uno" from "Arduino (www.arduino.cc)" + "Arduino Uno"
        maker = manufacturer.split(" ", 1)[0].lower()
        return product if not maker or maker in product.lower() else f"{manufacturer} {product}"
    if (vid, pid) in USB_PRODUCTS:
        return USB_PRODUCTS[(vid, pid)]  # type: ignore[index]
    if manufacturer.lower() in DRIVER_MAKERS:
        manufacturer = ""
    vendor = USB_VENDORS.get(vid, "") if isinstance(vid, int) else ""
    description = str(getattr(port, "description", "") or "").strip()
    name = device.rsplit("/", 1)[-1]
    description = description.removesuffix(f"({name})").strip()
    if description.lower() in ("", "n/a", device.lower(), name.lower()):
        return manufacturer or vendor
    if vendor and vendor.split(" ", 1)[0].lower() not in description.lower():
        return f"{vendor} {description}"
    return description


def open_failure(url: str, exc: BaseException) -> Message:
    """One sentence saying why *url* did not open: on Windows "in use by another program" for
    the access refusal that means so (a port there is open to one program at a time; on Linux
    the same errno means a missing permission, and pyserial's words say so)."""
    in_use = isinstance(exc, PermissionError) or WINDOWS_ACCESS_DENIED.search(str(exc))
    if PLATFORM == "win32" and in_use:
        text = QT_TRANSLATE_NOOP(
            "Device",
            "{port} is in use by another program (close the Arduino IDE, Thonny, PuTTY, a serial"
            " monitor or another Gyrosoft that has it open).",
        )
        return Message("Device", text, {"port": url})
    text = QT_TRANSLATE_NOOP("Device", "Cannot open {port}: {reason}")
    return Message("Device", text, {"port": url, "reason": exc})


class SerialDevice:
    def __init__(
        self,
        options: SerialOptions,
        open_port: Callable[..., serial.SerialBase] = serial.serial_for_url,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.options = options
        self._open_port_fn = open_port
        self._clock = clock
        self.counters = LinkCounters()
        self.note = ""  # what the link is doing, for the status bar ("reconnecting…")
        self.note_message: Message | None = None  # the same, translatable
        self._port: serial.SerialBase | None = None
        self._commands = False
        self._identification: dict[str, str] = {}
        self._format: StreamFormat | None = None
        self._settings: AcquisitionSettings | None = None
        self._pending = b""  # bytes read while waiting for an answer line, not yet parsed
        self._waited_bytes = 0  # bytes that came during the last answer wait that timed out
        self._queue: deque[Block] = deque()
        self._frames = FrameParser(self.counters)
        self._tracker = SequenceTracker(self.counters)
        self._ascii: AsciiLineParser | None = None
        self._ascii_next = 0
        self._ascii_synced = False
        self._last_data = 0.0  # when samples last came (the watchdog's clock)
        self._bytes_since_valid = 0  # bytes received since then
        self._next_reconnect = 0.0
        self._restarted = False
        self.values_off_grid = 0

    @property
    def name(self) -> str:
        return self.options.url

    # --- the Device interface ------------------------------------------------------------
    def open(self) -> DeviceInfo:
        self._port = self._open()
        with self._as_device_error():
            self._identify()
        ident = self._identification
        if self._commands:
            description = f"{ident.get('vendor', '')} {ident.get('model', '')} on {self.name}".strip()
        else:
            description = f"Serial device on {self.name} (listen-only)"
        return DeviceInfo(
            kind="serial",
            description=description,
            identification={
                **ident,
                "url": self.options.url,
                "baud": self.options.baud,
                "format": self.options.format,
                "values": self.options.values if self.options.format == "ascii" else "codes",
                "mode": "commands" if self._commands else "listen-only",
            },
        )

    def configure(self, settings: AcquisitionSettings) -> StreamFormat:
        self._settings = settings
        conversion = Conversion(self.options.bits, settings.vmin, settings.vmax, settings.gain)
        self._format = StreamFormat(settings.channels, settings.sample_rate_hz, conversion)
        if self._commands:
            with self._as_device_error():
                self._send_conf()
        return self._format

    def start(self) -> None:
        if self._commands:
            with self._as_device_error():
                self._command("START")
        self._reset_stream()

    @contextlib.contextmanager
    def _as_device_error(self):
        """A port failing while we talk to it is a device problem, told as such (not a crash)."""
        try:
            yield
        except (serial.SerialException, OSError) as exc:
            raise DeviceError(
                QT_TRANSLATE_NOOP("Device", "{port}: {reason}"), port=self.name, reason=exc
            ) from exc

    def read_block(self, timeout_s: float) -> Block | None:
        if self._queue:
            return self._queue.popleft()
        if self._port is None:
            self._try_reconnect(timeout_s)
            return None
        try:
            self._set_timeout(timeout_s)
            data = self._pending + self._port.read(max(1, self._port.in_waiting))
            self._pending = b""
            if data and self._port.in_waiting:
                data += self._port.read(self._port.in_waiting)
        except (serial.SerialException, OSError) as exc:
            self._lost(exc)
            return None
        now = self._clock()
        if data:
            self._bytes_since_valid += len(data)
            self._decode(data)
            if self._queue:
                self._last_data, self._bytes_since_valid = now, 0
        # The watchdog counts samples, not bytes: a board at the wrong baud rate sends plenty of
        # bytes, none of them a frame.
        if not self._queue and now - self._last_data > self._silence_s():
            if self._bytes_since_valid:
                raise DeviceError(
                    QT_TRANSLATE_NOOP(
                        "Device",
                        "{port}: bytes arrive but no valid frame in {s:g} s ({n:,} bytes): wrong baud "
                        "rate or format? (baud {baud}, {format} format)",
                    ),
                    port=self.name,
                    s=self._silence_s(),
                    n=self._bytes_since_valid,
                    baud=self.options.baud,
                    format=self.options.format,
                )
            raise DeviceError(
                QT_TRANSLATE_NOOP(
                    "Device",
                    "No data from {port} for {s:g} s: is the device connected and sending? "
                    "(baud {baud}, {format} format)",
                ),
                port=self.name,
                s=self._silence_s(),
                baud=self.options.baud,
                format=self.options.format,
            )
        return self._queue.popleft() if self._queue else None

    def stop(self) -> None:
        if self._port is None or not self._commands:
            return
        try:
            self._port.write(b"STOP\n")
            # Frames still in flight are discarded up to the answer, as the contract says.
            self._read_answer(ANSWER_TIMEOUT_S, discard=True)
        except (serial.SerialException, OSError):
            pass  # the port went away as we stopped: nothing left to stop

    def close(self) -> None:
        if self._port is not None:
            try:
                self._port.close()
            finally:
                self._port = None

    def link_counters(self) -> dict[str, int]:
        return {**self.counters.to_dict(), "values_off_grid": self.values_off_grid}

    # --- opening, identifying, commands --------------------------------------------------
    def _open(self) -> serial.SerialBase:
        o = self.options
        try:
            port = self._open_port_fn(o.url, baudrate=o.baud, timeout=0.05, do_not_open=True)
            port.dtr = o.dtr
            port.rts = o.rts
            port.open()
        except (serial.SerialException, OSError, ValueError) as exc:
            raise DeviceError(open_failure(o.url, exc)) from exc
        set_buffer_size = getattr(port, "set_buffer_size", None)
        if set_buffer_size is not None:
            with contextlib.suppress(serial.SerialException, OSError, ValueError):
                set_buffer_size(rx_size=RX_BUFFER_BYTES)  # a request the driver may refuse
        return port

    def _identify(self) -> None:
        assert self._port is not None
        self._port.reset_input_buffer()
        self._port.write(b"*IDN?\n")
        answer = self._read_answer(IDN_TIMEOUT_S)
        if answer is not None and answer.startswith("ERR"):
            # A board still streaming from an earlier run takes only STOP: stop it, ask again.
            self._port.write(b"STOP\n")
            self._read_answer(ANSWER_TIMEOUT_S, discard=True)
            self._port.reset_input_buffer()
            self._port.write(b"*IDN?\n")
            answer = self._read_answer(IDN_TIMEOUT_S)
        self._commands = answer is not None and answer.startswith("OK")
        if self._commands and answer is not None:
            fields = [f.strip() for f in answer[2:].strip().split(",")]
            names = ("vendor", "model", "serial", "firmware")
            self._identification = dict(zip(names, fields + [""] * (4 - len(fields)), strict=False))

    def _send_conf(self) -> None:
        assert self._settings is not None
        period_us = self._settings.sample_period_s * 1e6
        if abs(period_us - round(period_us)) > 1e-6:
            raise DeviceError(
                QT_TRANSLATE_NOOP(
                    "Device",
                    "{port} takes the sample period in whole microseconds; Step/Points gives {us:.4f} µs. "
                    "Choose Step and Points whose ratio is a whole number of µs.",
                ),
                port=self.name,
                us=period_us,
            )
        self._command(f"CONF {round(period_us)} {self._settings.channels} {self.options.oversample}")

    def _command(self, command: str) -> str:
        assert self._port is not None
        self._port.write(command.encode("ascii") + b"\n")
        answer = self._read_answer(ANSWER_TIMEOUT_S)
        if answer is None:
            name = command.split()[0]
            if self._waited_bytes:
                # Alive but deaf: a board whose sampling leaves no time for its command input.
                raise DeviceError(
                    QT_TRANSLATE_NOOP(
                        "Device",
                        "{port} kept sending ({n:,} bytes) but did not answer {command} within {s:g} s: "
                        "the board is too busy streaming to read commands; choose a longer sample "
                        "period or less oversampling",
                    ),
                    port=self.name,
                    n=self._waited_bytes,
                    command=name,
                    s=ANSWER_TIMEOUT_S,
                )
            raise DeviceError(
                QT_TRANSLATE_NOOP(
                    "Device",
                    "{port} did not answer {command} within {s:g} s and sent nothing: is the board "
                    "connected, running its firmware, and is this its port?",
                ),
                port=self.name,
                command=name,
                s=ANSWER_TIMEOUT_S,
            )
        if answer.startswith("ERR"):
            why = answer[3:].strip()
            if not why:
                raise DeviceError(
                    QT_TRANSLATE_NOOP("Device", "{port} refused {command!r}: no reason given"),
                    port=self.name,
                    command=command,
                )
            # The board's own words follow, untranslated: they are the firmware's.
            raise DeviceError(
                QT_TRANSLATE_NOOP("Device", "{port} refused {command!r}: {reason}"),
                port=self.name,
                command=command,
                reason=why,
            )
        if not answer.startswith("OK"):
            raise DeviceError(
                QT_TRANSLATE_NOOP("Device", "{port} answered {command} with {answer!r}, not OK or ERR"),
                port=self.name,
                command=command.split()[0],
                answer=answer,
            )
        return answer

    def _read_answer(self, timeout_s: float, discard: bool = False) -> str | None:
        """The next line starting OK or ERR, or None after *timeout_s*.

        Bytes before it are kept for the parser (a listen-only device may already be sending
        data), or dropped when *discard* is set. Bytes after it are kept for the parser.
        """
        assert self._port is not None
        deadline = self._clock() + timeout_s
        buffer = b""
        while True:
            if discard and buffer.endswith((b"OK\n", b"OK\r\n")):
                # After STOP the answer may follow the last frame's CRC directly, mid-"line".
                return "OK"
            for marker in (b"OK", b"ERR"):
                at = buffer.find(marker)
                while at >= 0:
                    end = buffer.find(b"\n", at)
                    if end < 0:
                        break
                    # An answer begins a line, or (from a board writing it between binary frames)
                    # follows a binary byte and is printable ASCII up to its line end.
                    before = buffer[at - 1 : at]
                    binary_before = bool(before) and not _printable(before)
                    if at == 0 or before == b"\n" or (binary_before and _printable(buffer[at:end])):
                        if not discard:
                            self._pending += buffer[:at]
                        self._pending += buffer[end + 1 :]
                        return buffer[at:end].decode("ascii", "replace").strip()
                    at = buffer.find(marker, at + 1)
            remaining = deadline - self._clock()
            if remaining <= 0:
                self._waited_bytes = len(buffer)
                if not discard:
                    self._pending += buffer
                return None
            self._set_timeout(min(remaining, 0.05))
            buffer += self._port.read(max(1, self._port.in_waiting))

    def _silence_s(self) -> float:
        """How long without data means the device is silent: never less than 3 sample periods."""
        period = self._settings.sample_period_s if self._settings is not None else 0.0
        return max(self.options.silence_s, 3 * period)

    def _set_timeout(self, seconds: float) -> None:
        # pyserial reconfigures a real port on every change of timeout: change it only when needed.
        assert self._port is not None
        if self._port.timeout != seconds:
            self._port.timeout = seconds

    # --- decoding --------------------------------------------------------------------------
    def _reset_stream(self) -> None:
        self._frames = FrameParser(self.counters)
        self._tracker = SequenceTracker(self.counters)
        assert self._format is not None
        self._ascii = AsciiLineParser(self._format.channels, self.counters)
        self._ascii_next = 0
        # A board that was sending before we opened the port may be mid-line: skip to the first
        # line end. After START (commands mode) the stream begins at a line.
        self._ascii_synced = self._commands
        self._last_data = self._clock()
        self._bytes_since_valid = 0

    def _decode(self, data: bytes) -> None:
        if self.options.format == "ascii":
            self._decode_ascii(data)
            return
        assert self._format is not None
        for frame in self._frames.feed(data):
            channels = frame.codes.shape[1]
            if channels != self._format.channels or frame.bits != self.options.bits:
                raise DeviceError(
                    QT_TRANSLATE_NOOP(
                        "Device",
                        "{port} sends {channels} channels of {bits}-bit codes; the settings say "
                        "{set_channels} channels of {set_bits} bits",
                    ),
                    port=self.name,
                    channels=channels,
                    bits=frame.bits,
                    set_channels=self._format.channels,
                    set_bits=self.options.bits,
                )
            first, new_segment = self._tracker.place(frame)
            self._emit(first, frame.codes, new_segment)

    def _decode_ascii(self, data: bytes) -> None:
        assert self._ascii is not None and self._format is not None
        if not self._ascii_synced:
            cut = data.find(b"\n")
            if cut < 0:
                self.counters.bytes_discarded += len(data)
                return
            self.counters.bytes_discarded += cut + 1
            data, self._ascii_synced = data[cut + 1 :], True
        values = self._ascii.feed(data)
        if not values.size:
            return
        conv = self._format.conversion
        if self.options.values == "codes":
            codes = np.rint(values)
            good = np.all((codes == values) & (codes >= 0) & (codes <= conv.max_code), axis=1)
        else:
            exact = (values * conv.gain - conv.vmin) / ((conv.vmax - conv.vmin) / conv.levels)
            codes = np.rint(exact)
            good = np.all((codes >= 0) & (codes <= conv.max_code), axis=1)
            self.values_off_grid += int(np.count_nonzero(np.abs(exact - codes)[good] > OFF_GRID_LSB))
        self.counters.lines_skipped += int(np.count_nonzero(~good))
        codes = codes[good].astype(np.uint16)
        if codes.shape[0]:
            self._emit(self._ascii_next, codes, False)
            self._ascii_next += codes.shape[0]

    def _emit(self, first: int, codes: np.ndarray, new_segment: bool) -> None:
        """Queue samples, merging those that continue the last queued block."""
        new_segment = new_segment or self._restarted
        self._restarted = False
        last = self._queue[-1] if self._queue else None
        if last is not None and not new_segment and last.first_index + last.n == first:
            self._queue[-1] = Block(last.first_index, np.vstack([last.codes, codes]), last.new_segment)
        else:
            self._queue.append(Block(first, codes, new_segment))

    # --- losing and regaining the port ----------------------------------------------------
    def _lost(self, exc: Exception) -> None:
        self.close()
        if not self.options.reconnect:
            raise DeviceError(
                QT_TRANSLATE_NOOP("Device", "Lost the connection to {port}: {reason}"),
                port=self.name,
                reason=exc,
            ) from exc
        self.note_message = Message(
            "Device",
            QT_TRANSLATE_NOOP("Device", "Connection to {port} lost; reconnecting…"),
            {"port": self.name},
        )
        self.note = self.note_message.english
        self._next_reconnect = self._clock()

    def _try_reconnect(self, timeout_s: float) -> None:
        now = self._clock()
        if now < self._next_reconnect:
            time.sleep(min(timeout_s, self._next_reconnect - now))
            return
        self._next_reconnect = now + RECONNECT_EVERY_S
        was_commands = self._commands
        try:
            self._port = self._open()
            self._identify()
            if was_commands and not self._commands:
                raise DeviceError(
                    QT_TRANSLATE_NOOP("Device", "the board did not answer yet")
                )  # still booting: try again
            if self._commands:
                self._send_conf()
                self._command("START")
        except (DeviceError, serial.SerialException, OSError):
            self._commands = was_commands
            self.close()
            return
        self._reset_stream()
        self._restarted = True  # the first block after this begins a new segment
        self.note, self.note_message = "", None
