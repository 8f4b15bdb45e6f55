"""Player commands and their exact rcssserver wire form (protocol 19, degrees on the wire).

Every command is a small frozen dataclass; ``to_wire()`` gives the string the server parses,
e.g. ``(dash 80 0)``, ``(turn 30)``, ``(kick 60 -20)``. Inside the code directions are radians;
the conversion to degrees happens here and nowhere else.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass


def _num(v: float) -> str:
    """A number as the server reads it: integers without a point, others to 0.01."""
    r = round(float(v), 2)
    if r == 0:
        return "0"
    if r == int(r):
        return str(int(r))
    return f"{r:.2f}".rstrip("0").rstrip(".")


def _deg(rad: float) -> str:
    return _num(math.degrees(rad))


class Command:
    """A command sent to the server. Body commands (dash, turn, kick, tackle, move, catch) are
    one per cycle; turn_neck, change_view, say, pointto, attentionto may go with them."""

    body: bool = False

    def to_wire(self) -> str:  # pragma: no cover - overridden
        raise NotImplementedError


@dataclass(frozen=True)
class Dash(Command):
    """``(dash POWER DIR)``: power in [-100, 100], direction radians relative to the body."""

    power: float
    direction: float = 0.0
    body = True

    def to_wire(self) -> str:
        return f"(dash {_num(self.power)} {_deg(self.direction)})"


@dataclass(frozen=True)
class Turn(Command):
    """``(turn MOMENT)``: moment radians (the server divides it by 1 + inertia_moment * speed)."""

    moment: float
    body = True

    def to_wire(self) -> str:
        return f"(turn {_deg(self.moment)})"


@dataclass(frozen=True)
class Kick(Command):
    """``(kick POWER DIR)``: power in [0, 100], direction radians relative to the body."""

    power: float
    direction: float = 0.0
    body = True

    def to_wire(self) -> str:
        return f"(kick {_num(self.power)} {_deg(self.direction)})"


@dataclass(frozen=True)
class Tackle(Command):
    """``(tackle POWER_OR_DIR)``: in v12+ the argument is a direction in degrees; radians here."""

    direction: float
    foul: bool = False
    body = True

    def to_wire(self) -> str:
        return f"(tackle {_deg(self.direction)}{' on' if self.foul else ''})"


@dataclass(frozen=True)
class Move(Command):
    """``(move X Y)``: teleport before kick-off, field frame of the player's own side, metres."""

    x: float
    y: float
    body = True

    def to_wire(self) -> str:
        return f"(move {_num(self.x)} {_num(self.y)})"


@dataclass(frozen=True)
class Catch(Command):
    """``(catch DIR)``: goalie only; direction radians relative to the body."""

    direction: float
    body = True

    def to_wire(self) -> str:
        return f"(catch {_deg(self.direction)})"


@dataclass(frozen=True)
class TurnNeck(Command):
    """``(turn_neck ANGLE)``: neck moment radians, neck angle limited to [-90, 90] deg."""

    angle: float

    def to_wire(self) -> str:
        return f"(turn_neck {_deg(self.angle)})"


@dataclass(frozen=True)
class ChangeView(Command):
    """``(change_view WIDTH high)``: width narrow|normal|wide (synch_see allows only high)."""

    width: str

    def to_wire(self) -> str:
        if self.width not in ("narrow", "normal", "wide"):
            raise ValueError(f"change_view width must be narrow, normal or wide, not {self.width!r}")
        return f"(change_view {self.width} high)"


@dataclass(frozen=True)
class Say(Command):
    """``(say MSG)``: at most say_msg_size (10) characters."""

    message: str

    def to_wire(self) -> str:
        return f"(say {self.message})"


@dataclass(frozen=True)
class Raw(Command):
    """Any other command, already in wire form (``(done)``, ``(bye)``, ``(synch_see)``...)."""

    text: str

    def to_wire(self) -> str:
        return self.text


_WIRE_COMMAND = re.compile(r"\((\w+)((?:\s+[^\s()]+)*)\s*\)")


def parse_commands(text: str) -> list[Command]:
    """The commands of a datagram we sent (``to_wire`` forms, back to radians): dash, turn,
    kick, tackle, move, catch, turn_neck and change_view as their classes, any other (say,
    done, ...) as `Raw`. ``ValueError`` names the command that does not parse."""
    out: list[Command] = []
    for match in _WIRE_COMMAND.finditer(text):
        name, args = match.group(1), match.group(2).split()
        try:
            out.append(_from_wire(name, args, match.group(0)))
        except (ValueError, IndexError):
            raise ValueError(f"parse_commands: cannot read {match.group(0)!r}") from None
    return out


def _from_wire(name: str, args: list[str], text: str) -> Command:
    rad = math.radians
    if name == "dash":
        return Dash(float(args[0]), rad(float(args[1])) if len(args) > 1 else 0.0)
    if name == "turn":
        return Turn(rad(float(args[0])))
    if name == "kick":
        return Kick(float(args[0]), rad(float(args[1])))
    if name == "tackle":
        return Tackle(rad(float(args[0])), len(args) > 1 and args[1] == "on")
    if name == "move":
        return Move(float(args[0]), float(args[1]))
    if name == "catch":
        return Catch(rad(float(args[0])))
    if name == "turn_neck":
        return TurnNeck(rad(float(args[0])))
    if name == "change_view":
        return ChangeView(args[0])
    return Raw(text)
