# SPDX-License-Identifier: LGPL-3.0-or-later
"""ponyx: certified optimal message delivery by robots of different speeds.

The same engine as the ``ponyx`` command line (docs/python.md, docs/cli.md):

>>> import ponyx
>>> r = ponyx.solve("data/instances/example-4-2.json")
>>> r.delivery_time.lower <= r.delivery_time.upper   # Fractions, proved bounds
True

Every certified number is a :class:`CertifiedNumber` whose ``lower`` and
``upper`` are :class:`fractions.Fraction` with ``lower <= x <= upper`` proved;
``value`` is a float for display only.

Exact input: ints, Fractions, Decimals and strings (a decimal ``"0.1"`` or a
fraction ``"1/3"``) are taken at their exact value. A float is taken as the
exact binary number it holds (``0.1`` is 3602879701896397/36028797018963968,
not 1/10): pass ``"0.1"`` or ``Fraction(1, 10)`` to mean a tenth.
"""
from __future__ import annotations

import json
import operator
import os
import re
from dataclasses import dataclass, field
from decimal import Decimal
from enum import Enum
from fractions import Fraction
from numbers import Integral as _Integral, Rational as _Rational, Real as _Real
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union

from . import _ponyx

__all__ = [
    "__version__", "InputError", "UnsupportedError", "BudgetError", "DeadlineError", "InternalError",
    "Method", "Case", "Robot", "Instance", "CertifiedNumber", "Algebraic", "Handover",
    "Waypoint", "Trajectory", "Result", "Failure", "RatioResult", "WorstCase", "GraphDelivery",
    "GraphResult", "solve", "online", "batch", "batch_values", "ratio", "worst_case", "relay_family", "RelayFamily", "fast_delivery",
    "graph", "plot",
    "dependency_versions",
]

__version__: str = _ponyx.version()

#: Bad input or options; the message names the field as the command line does
#: (``robots[1].speed: ...``, ``--bits: ...``). A ``ValueError``.
InputError = _ponyx.InputError
#: A method that cannot take the instance (``two-robot`` on three robots).
UnsupportedError = _ponyx.UnsupportedError
#: A search budget ran out (``max_nodes``).
BudgetError = _ponyx.BudgetError
#: The ``timeout`` passed before the solve finished.
DeadlineError = _ponyx.DeadlineError
#: A proof step failed: a bug, please report it. A ``RuntimeError``.
InternalError = _ponyx.InternalError

InputError.__module__ = UnsupportedError.__module__ = BudgetError.__module__ = "ponyx"
DeadlineError.__module__ = InternalError.__module__ = "ponyx"


def dependency_versions() -> str:
    """The libraries that compute the answers (CGAL, GMP, MPFR, MPFI, Boost)."""
    return _ponyx.dependency_versions()


class Method(str, Enum):
    """The methods of docs/cli.md; a result names the one actually used."""
    AUTO = "auto"
    TWO_ROBOT = "two-robot"
    SINGLE_ROBOT = "single-robot"
    EXACT = "exact"
    GRID = "grid"
    ONLINE = "online"

    def __str__(self) -> str:
        return self.value


class Case(str, Enum):
    """The ``case`` of a result (docs/cli.md "case")."""
    SOURCE_IS_DESTINATION = "source-is-destination"
    FAST_SOLO = "fast-solo"
    SLOW_SOLO = "slow-solo"
    STRAIGHT = "straight"
    TANGENT = "tangent"
    SINGLE_ROBOT = "single-robot"
    SOLO = "solo"
    RELAY_CHAIN = "relay-chain"
    ONLINE = "online"
    GRID_4 = "grid-4"
    GRID_8 = "grid-8"

    def __str__(self) -> str:
        return self.value


# ---------------------------------------------------------------- numbers --

Exact = Union[int, Fraction, Decimal, str, float]

#: The parser's limits on an input number (docs/cli.md "Exact numbers").
_MAX_CHARS, _MAX_EXPONENT = 1000, 1000
_DECIMAL = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")
_FRACTION = re.compile(r"[+-]?\d+/\d+")


def _big_int(digits: str) -> int:
    """int(digits) for any length (Python's int(str) stops at 4300 digits)."""
    if len(digits) <= 4000:
        return int(digits)
    half = len(digits) // 2
    return _big_int(digits[:-half]) * 10 ** half + _big_int(digits[-half:])


def _exact(text: str) -> Fraction:
    """An exact number as ponyx writes it (decimal, exponent form or p/q)."""
    if "/" in text:
        p, q = text.split("/")
        return Fraction(_big_int(p.lstrip("-")) * (-1 if p.startswith("-") else 1), _big_int(q))
    sign = -1 if text.startswith("-") else 1
    t = text.lstrip("+-")
    mantissa, _, exponent = t.replace("E", "e").partition("e")
    whole, _, frac = mantissa.partition(".")
    e = (int(exponent) if exponent else 0) - len(frac)
    n = _big_int((whole + frac) or "0")
    return sign * (Fraction(n * 10 ** e) if e >= 0 else Fraction(n, 10 ** -e))


def _fraction(x: Any, name: str) -> Fraction:
    """The exact value of an input number (a float: its binary value)."""
    if isinstance(x, bool):
        raise InputError(f"{name}: expected a number, got a boolean")
    if isinstance(x, _Integral):
        x = operator.index(x)
        if x.bit_length() > 3 * _MAX_CHARS:
            raise InputError(f"{name}: more than {_MAX_CHARS} digits")
        return Fraction(x)
    if isinstance(x, Fraction):
        return x
    if isinstance(x, _Rational):
        return Fraction(x.numerator, x.denominator)
    if isinstance(x, Decimal):
        if not x.is_finite():
            raise InputError(f"{name}: must be finite, got {x!r}")
        t = x.as_tuple()
        if len(t.digits) > _MAX_CHARS or abs(t.exponent + len(t.digits)) > _MAX_EXPONENT:
            raise InputError(f"{name}: exponent beyond +-{_MAX_EXPONENT} or more than {_MAX_CHARS} digits")
        return Fraction(x)
    if isinstance(x, _Real):  # float, NumPy floats: the exact binary value
        f = float(x)
        if f != f or f in (float("inf"), float("-inf")):
            raise InputError(f"{name}: must be finite, got {x!r}")
        return Fraction(f)
    if isinstance(x, str):
        t = x.strip()
        if len(t) > _MAX_CHARS:
            raise InputError(f"{name}: more than {_MAX_CHARS} characters")
        if _FRACTION.fullmatch(t):
            p, q = t.split("/")
            if int(q) == 0:
                raise InputError(f"{name}: zero denominator in {x!r}")
            return Fraction(int(p), int(q))
        m = _DECIMAL.fullmatch(t)
        if not m:
            raise InputError(f"{name}: expected a decimal or p/q, got {x!r}")
        if m.group(2) and abs(int(m.group(2)[1:])) > _MAX_EXPONENT:
            raise InputError(f"{name}: exponent beyond +-{_MAX_EXPONENT}")
        return _exact(t)
    raise InputError(f"{name}: expected a number, got {type(x).__name__}")


def _exact_string(q: Fraction) -> str:
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def _point(p: Any, name: str) -> Tuple[Fraction, Fraction]:
    if hasattr(p, "tolist"):  # a NumPy array
        p = p.tolist()
    if isinstance(p, (str, bytes, dict)) or not isinstance(p, (Sequence, tuple)) or len(p) != 2:
        raise InputError(f"{name}: expected a point [x, y]")
    return (_fraction(p[0], name + "[0]"), _fraction(p[1], name + "[1]"))


def _jsonable(v: Any, path: str = "") -> Any:
    """A dict instance as exact JSON: numbers by their exact value (floats by
    their binary value), named by their field when they cannot be."""
    if hasattr(v, "tolist") and not isinstance(v, (str, bytes)):  # NumPy arrays and scalars
        v = v.tolist()
    if isinstance(v, dict):
        out = {}
        for k, x in v.items():
            field_path = f"{path}.{k}" if path else str(k)
            if k == "id" and not isinstance(x, str):  # never made a string here
                if isinstance(x, (bool, type(None), list, dict, int)):
                    out[k] = x  # the parser names it
                    continue
                raise InputError(f"{field_path}: expected a string")
            out[k] = _jsonable(x, field_path)
        return out
    if isinstance(v, (list, tuple)):
        return [_jsonable(x, f"{path}[{i}]") for i, x in enumerate(v)]
    if isinstance(v, bool) or v is None or isinstance(v, str):
        return v
    if isinstance(v, float):
        if v != v or v in (float("inf"), float("-inf")):
            return repr(v)  # the parser names the field and refuses it
        return _exact_string(Fraction(v))
    if isinstance(v, (int, Fraction, Decimal, _Rational)):
        if isinstance(v, Decimal) and not v.is_finite():
            return str(v)
        return _exact_string(_fraction(v, path or "input"))
    return v  # left for the parser to name


@dataclass
class Robot:
    """A robot: an id, a start position and a speed > 0 (exact)."""
    id: str
    position: Tuple[Fraction, Fraction]
    speed: Fraction

    def __post_init__(self) -> None:
        self.position = _point(self.position, f"robot {self.id!r}: position")
        self.speed = _fraction(self.speed, f"robot {self.id!r}: speed")


@dataclass
class Instance:
    """Source S, destination D and the robots (docs/cli.md "The instance")."""
    source: Tuple[Fraction, Fraction]
    destination: Tuple[Fraction, Fraction]
    robots: List[Robot] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.source = _point(self.source, "source")
        self.destination = _point(self.destination, "destination")
        self.robots = [r if isinstance(r, Robot) else Robot(**r) for r in self.robots]

    def to_dict(self) -> Dict[str, Any]:
        """The JSON instance, numbers as exact strings."""
        return {
            "source": [_exact_string(c) for c in self.source],
            "destination": [_exact_string(c) for c in self.destination],
            "robots": [{"id": r.id, "position": [_exact_string(c) for c in r.position],
                        "speed": _exact_string(r.speed)} for r in self.robots],
        }

    def to_json(self) -> str:
        return json.dumps(self.to_dict())

    @staticmethod
    def from_dict(d: Dict[str, Any]) -> "Instance":
        return Instance(d["source"], d["destination"],
                        [Robot(r.get("id", f"r{i}"), r["position"], r["speed"]) for i, r in enumerate(d["robots"])])

    @staticmethod
    def load(path: Union[str, os.PathLike]) -> "Instance":
        """Reads a JSON instance file, checked by the library's parser."""
        return Instance.from_dict(json.loads(_ponyx.normalise(_instance_text(os.fspath(path), True))))


InstanceLike = Union[Instance, Dict[str, Any], str, bytes, "os.PathLike[str]"]


def _instance_text(instance: Any, path_only: bool = False) -> Union[str, bytes]:
    """JSON text of an instance given as an Instance, a dict, JSON text or a path."""
    if isinstance(instance, Instance):
        return instance.to_json()
    if isinstance(instance, dict):
        return json.dumps(_jsonable(instance))
    if isinstance(instance, bytes):
        return instance
    if isinstance(instance, str) and not path_only and instance.lstrip()[:1] in ("{", "["):
        return instance
    if isinstance(instance, (str, os.PathLike)):
        path = os.fspath(instance)
        if os.path.isdir(path):
            raise InputError(f"FILE: '{path}' is a directory, not an instance file")
        try:
            with open(path, "rb") as f:
                return f.read()
        except OSError as e:
            raise InputError(f"FILE: cannot open '{path}' ({e.strerror})") from None
    raise TypeError("instance: expected an Instance, a dict, JSON text or a path, "
                    f"got {type(instance).__name__}")


# ---------------------------------------------------------------- results --

@dataclass(frozen=True)
class Algebraic:
    """x is the only root of ``polynomial`` (integer coefficients, constant
    term first) in the closed interval ``isolating_interval``."""
    polynomial: Tuple[int, ...]
    isolating_interval: Tuple[Fraction, Fraction]


@dataclass(frozen=True)
class CertifiedNumber:
    """A real number x with ``lower <= x <= upper`` proved (Fractions);
    ``value`` is a float near x, for display only."""
    lower: Fraction
    upper: Fraction
    value: Optional[float]
    algebraic: Optional[Algebraic] = None

    @staticmethod
    def _from(d: Dict[str, Any]) -> "CertifiedNumber":
        a = d.get("algebraic")
        alg = None
        if a is not None:
            lo, hi = a["isolating_interval"]
            alg = Algebraic(tuple(_big_int(c.lstrip("-")) * (-1 if c.startswith("-") else 1)
                                  for c in a["polynomial"]), (_exact(lo), _exact(hi)))
        return CertifiedNumber(_exact(d["lower"]), _exact(d["upper"]), d.get("value"), alg)

    @property
    def exact(self) -> bool:
        """True when lower == upper: the number is this rational."""
        return self.lower == self.upper

    @property
    def width(self) -> Fraction:
        return self.upper - self.lower

    def __contains__(self, q: Any) -> bool:
        return self.lower <= Fraction(q) <= self.upper

    def __float__(self) -> float:
        return float(self.value) if self.value is not None else float(self.lower)

    def __str__(self) -> str:
        if self.exact:
            return _decimal(self.lower)
        return f"[{_decimal(self.lower)}, {_decimal(self.upper)}]"


def _decimal(q: Fraction) -> str:
    """q as the command line writes it: a terminating decimal when there is one, else p/q."""
    d, twos, fives = q.denominator, 0, 0
    while d % 2 == 0:
        d, twos = d // 2, twos + 1
    while d % 5 == 0:
        d, fives = d // 5, fives + 1
    if d != 1:
        return f"{q.numerator}/{q.denominator}"
    k = max(twos, fives)
    digits = str(abs(q.numerator) * 10 ** k // q.denominator).rjust(k + 1, "0")
    text = digits if k == 0 else (digits[:-k] + "." + digits[-k:]).rstrip("0").rstrip(".")
    return ("-" if q < 0 else "") + text


@dataclass(frozen=True)
class Handover:
    """Robot ``from_`` hands the message to ``to`` at (x, y) at ``time``."""
    from_: str
    to: str
    time: CertifiedNumber
    x: CertifiedNumber
    y: CertifiedNumber


@dataclass(frozen=True)
class Waypoint:
    x: Fraction
    y: Fraction
    time: CertifiedNumber


@dataclass(frozen=True)
class Trajectory:
    robot: str
    waypoints: Tuple[Waypoint, ...]


def _exact_point(p: Optional[Dict[str, Any]]) -> Optional[Tuple[Fraction, Fraction]]:
    return None if p is None else (_exact(p["x"]["lower"]), _exact(p["y"]["lower"]))


class Result:
    """A result of docs/cli.md "The result", as Python objects.

    ``to_json()`` is the command line's output for the same instance and
    options, byte for byte (``indent=None``: the compact form of ``batch``
    lines, without ``line``). In a notebook a result draws itself (SVG).
    """

    def __init__(self, data: Dict[str, Any], native: Any = None, instance_text: Any = None):
        self._data = data
        self._native = native
        self._instance = None
        self.method: Method = Method(data["method"])
        self.certified: bool = data["certified"]
        self.case: Case = Case(data["case"])
        self.delivery_time: CertifiedNumber = CertifiedNumber._from(data["delivery_time"])
        self.chain: List[str] = list(data["chain"])
        self.handovers: List[Handover] = [
            Handover(h["from"], h["to"], CertifiedNumber._from(h["time"]),
                     CertifiedNumber._from(h["point"]["x"]), CertifiedNumber._from(h["point"]["y"]))
            for h in data["handovers"]]
        p = data.get("parameter")
        self.parameter_name: Optional[str] = p["name"] if p else None
        self.parameter: Optional[CertifiedNumber] = CertifiedNumber._from(p["value"]) if p else None
        self.relative_gap: Optional[float] = data.get("relative_gap")
        self.guarantee: Optional[str] = data.get("guarantee")
        self.trajectories: List[Trajectory] = [
            Trajectory(t["robot"], tuple(Waypoint(_exact(w["x"]), _exact(w["y"]),
                                                  CertifiedNumber._from(w["time"])) for w in t["waypoints"]))
            for t in data.get("trajectories", [])]
        self.statistics: Dict[str, int] = dict(data.get("statistics", {}))
        self.notes: List[str] = list(data.get("notes", []))
        self.schema_version: int = data["schema_version"]
        # point sets: the index of the point used; regions: the exact point
        self.source_choice: Optional[int] = data.get("source_choice")
        self.destination_choice: Optional[int] = data.get("destination_choice")
        self.source_point: Optional[Tuple[Fraction, Fraction]] = _exact_point(data.get("source_point"))
        self.destination_point: Optional[Tuple[Fraction, Fraction]] = _exact_point(data.get("destination_point"))
        # obstacles, exact with anytime: "optimal" or "budget" (docs/cli.md "The result")
        self.status: Optional[str] = data.get("status")

    @classmethod
    def _of(cls, native: Any) -> "Result":
        return cls(json.loads(native.json(-1)), native)

    @property
    def instance(self) -> Optional[Instance]:
        """The instance solved (exact Fractions), when the result came from a solve
        of a plain instance (None for point sets, regions and obstacles, which
        Instance does not model)."""
        if self._instance is None and self._native is not None:
            d = json.loads(self._native.instance_json())
            if isinstance(d["source"], dict) or isinstance(d["destination"], dict) or "obstacles" in d:
                return None
            self._instance = Instance.from_dict(d)
        return self._instance

    def to_dict(self) -> Dict[str, Any]:
        """The JSON result as parsed by Python's json (exact strings kept)."""
        return json.loads(json.dumps(self._data))

    def to_json(self, indent: Optional[int] = 2) -> str:
        if self._native is not None:
            return self._native.json(-1 if indent is None else indent)
        return json.dumps(self._data, indent=indent, sort_keys=True)

    def svg(self, title: str = "", style: str = "paper") -> str:
        """The picture of `ponyx plot` (drawn in double precision: not a proof);
        style "paper" (pt, 240 wide, 9 pt text) or "screen" (px, 720 wide)."""
        if self._native is None:
            raise ValueError("this result was not produced by a solve here: no picture")
        return self._native.svg(title, style, False)

    def tikz(self, title: str = "", style: str = "paper") -> str:
        """The same picture as a tikzpicture (needs \\usetikzlibrary{arrows.meta})."""
        if self._native is None:
            raise ValueError("this result was not produced by a solve here: no picture")
        return self._native.svg(title, style, True)

    def _repr_svg_(self) -> Optional[str]:
        return self._native.svg("", "screen", False) if self._native is not None else None

    def __repr__(self) -> str:
        return (f"<ponyx.Result {self.method.value} {self.case.value} T={self.delivery_time} "
                f"chain={self.chain}>")


@dataclass(frozen=True)
class Failure:
    """An instance of a batch that gave no result: ``message`` is what the
    command line's batch writes in its error line; ``finished`` is False for
    an instance not finished before the timeout."""
    line: int
    message: str
    finished: bool = True


@dataclass(frozen=True)
class RatioResult:
    """T_online / T_opt, certified (docs/cli.md "ratio")."""
    ratio: CertifiedNumber
    online: Result
    optimum: Result
    _json: Tuple[str, str] = field(repr=False, default=("", ""))

    def to_json(self, indent: Optional[int] = 2) -> str:
        return self._json[0] if indent is None else self._json[1]


@dataclass(frozen=True)
class WorstCase:
    """The worst instance a search found, with its certified ratio."""
    instance: Instance
    ratio: CertifiedNumber
    online: Result
    optimum: Result
    evaluations: int
    _json: Tuple[str, str] = field(repr=False, default=("", ""))
    #: (evaluations so far, best objective value) at each improvement
    convergence: Tuple[Tuple[int, float], ...] = ()

    def to_json(self, indent: Optional[int] = 2) -> str:
        return self._json[0] if indent is None else self._json[1]


@dataclass(frozen=True)
class RelayFamily:
    """The relay family's instance for n robots (docs/math.md §5.1): every
    robot alone needs time 1 (T_online = 1), the backward relay needs
    ``time`` (exact), so ``ratio_lower = 1 / time <= T_online / T_opt``."""
    instance: Instance
    speeds: Tuple[Fraction, ...]
    time: Fraction
    ratio_lower: Fraction
    #: (time, x) of each handover, the point being (x, 0)
    handovers: Tuple[Tuple[Fraction, Fraction], ...]


# ---------------------------------------------------------------- solving --

def _int_option(name: str, v: Any, lo: int, hi: int) -> int:
    if isinstance(v, bool) or not isinstance(v, _Integral):
        raise TypeError(f"{name}: expected an int, got {type(v).__name__}")
    v = operator.index(v)
    if not lo <= v <= hi:
        raise InputError(f"{name}: must be between {lo} and {hi}, got {v}")
    return v


def _real_option(name: str, v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, _Real):
        raise TypeError(f"{name}: expected a number, got {type(v).__name__}")
    v = float(v)
    if v != v or v in (float("inf"), float("-inf")):
        raise InputError(f"{name}: expected a finite number, got {v}")
    return v


def _options(method: Union[str, Method], bits: int, algebraic: str, statistics: bool, gap: float,
             max_nodes: Optional[int], epsilon: Exact, neighbours: int, timeout: Optional[float],
             anytime: bool = False) -> Dict[str, Any]:
    m = method.value if isinstance(method, Method) else method
    if not isinstance(m, str):
        raise TypeError(f"method: expected a str or ponyx.Method, got {type(method).__name__}")
    if m == "single-robot":
        raise InputError("--method: single-robot is what auto does with one robot (pass auto)")
    if not isinstance(statistics, bool):
        raise TypeError(f"statistics: expected a bool, got {type(statistics).__name__}")
    if not isinstance(algebraic, str):
        raise TypeError(f"algebraic: expected a str, got {type(algebraic).__name__}")
    if not isinstance(anytime, bool):
        raise TypeError(f"anytime: expected a bool, got {type(anytime).__name__}")
    try:
        eps = _exact_string(_fraction(epsilon, "--epsilon"))
    except InputError:
        raise InputError(f"--epsilon: expected a positive number, got {str(epsilon)!r}") from None
    t = None if timeout is None else _real_option("timeout", timeout)
    if t is not None and not 0 <= t <= 1e7:
        raise InputError(f"--timeout: expected seconds from 0 to 10^7, got {t}")
    g = _real_option("gap", gap)
    if not 1e-300 <= g <= 0.5:
        raise InputError(f"--gap: expected a number from 1e-300 to 0.5, got {g}")
    return {
        "method": m,
        "bits": _int_option("--bits", bits, 1, 10000),
        "algebraic": algebraic,
        "statistics": statistics,
        "gap": g,
        "max_nodes": None if max_nodes is None else _int_option("--max-nodes", max_nodes, 1, 4000000000),
        "epsilon": eps,
        "neighbours": _int_option("--neighbours", neighbours, 4, 8),
        "timeout": t,
        "anytime": anytime,
    }


def solve(instance: InstanceLike, method: Union[str, Method] = "auto", *, bits: int = 64,
          algebraic: str = "none", statistics: bool = False, gap: float = 1e-9,
          max_nodes: Optional[int] = None, epsilon: Exact = "1/10", neighbours: int = 4,
          timeout: Optional[float] = None, anytime: bool = False) -> Result:
    """Solves one instance (an :class:`Instance`, a dict in the JSON instance
    format, JSON text, or a path) like ``ponyx solve``.

    method: ``auto`` (one robot: the walk; two: ``two-robot``; more:
    ``exact``), ``two-robot``, ``exact``, ``grid``, ``online``.
    bits: every enclosure's relative width <= 2^-bits (1..10000).
    algebraic: ``none`` (the default here), ``parameter`` or ``all``
    (defining polynomials; ``all`` is the command line's default).
    gap, max_nodes: method ``exact``'s target gap and node budget (and the
    grid's vertex budget); epsilon, neighbours: method ``grid``.
    timeout: seconds, then :class:`DeadlineError`. Ctrl-C (KeyboardInterrupt)
    stops a long ``exact`` or ``grid`` solve within milliseconds.
    anytime: method ``exact``: when ``max_nodes`` or ``timeout`` stops the
    search after a first schedule, return the certified interval reached
    (``status == "budget"``) instead of raising.
    Bad input raises :class:`InputError` (a ``ValueError``) naming the field.
    """
    o = _options(method, bits, algebraic, statistics, gap, max_nodes, epsilon, neighbours, timeout, anytime)
    return Result._of(_ponyx.solve(_instance_text(instance), **o))


def online(instance: InstanceLike, *, bits: int = 64, algebraic: str = "none",
           timeout: Optional[float] = None) -> Result:
    """The paper's online Algorithm 4: the certified value of its delivery time."""
    return solve(instance, "online", bits=bits, algebraic=algebraic, timeout=timeout)


def _texts(instances: Iterable[InstanceLike]) -> Tuple[List[Union[str, bytes]], Dict[int, BaseException]]:
    """The texts of a batch; an entry that cannot be made one is kept aside
    (its index -> the error) and solved as an empty line in its place."""
    if isinstance(instances, (str, bytes, dict, Instance, os.PathLike)):
        raise TypeError("instances: expected a list (an iterable) of instances, got one "
                        f"{type(instances).__name__}")
    out: List[Union[str, bytes]] = []
    failed: Dict[int, BaseException] = {}
    for i, x in enumerate(instances):
        try:
            out.append(_instance_text(x))
        except (InputError, TypeError, ValueError) as e:
            failed[i] = e
            out.append("")
    return out, failed


_KINDS = {"input": InputError, "unsupported": UnsupportedError, "budget": BudgetError, "internal": InternalError}


def batch(instances: Iterable[InstanceLike], method: Union[str, Method] = "auto", *, threads: int = 0,
          errors: str = "return", bits: int = 64, algebraic: str = "none", statistics: bool = False,
          gap: float = 1e-9, max_nodes: Optional[int] = None, epsilon: Exact = "1/10",
          neighbours: int = 4, timeout: Optional[float] = None) -> List[Union[Result, Failure]]:
    """Solves many instances on ``threads`` threads (0: all cores), results in
    input order, like ``ponyx batch``. An instance that fails (also one that
    cannot be read or converted here) gives a :class:`Failure`
    (``errors="return"``) or raises its error, named with its 1-based place
    (``errors="raise"``). ``timeout`` bounds the whole run: what is not
    finished is a Failure with ``finished=False``."""
    if errors not in ("return", "raise"):
        raise ValueError("errors: expected 'return' or 'raise'")
    o = _options(method, bits, algebraic, statistics, gap, max_nodes, epsilon, neighbours, timeout)
    texts, failed = _texts(instances)
    out: List[Union[Result, Failure]] = []
    for i, r in enumerate(_ponyx.batch(texts, _threads(threads), **o), start=1):
        if i - 1 in failed:
            e = failed[i - 1]
            if errors == "raise":
                raise type(e)(f"instance {i}: {e}") from e
            out.append(Failure(i, str(e)))
        elif isinstance(r, tuple):
            kind, message = r
            if errors == "raise":
                raise _KINDS[kind](f"instance {i}: {message}")
            out.append(Failure(i, message))
        elif r is None:
            if errors == "raise":
                raise DeadlineError(f"instance {i}: time limit exceeded (--timeout)")
            out.append(Failure(i, "time limit exceeded (--timeout)", finished=False))
        else:
            out.append(Result._of(r))
    return out


def _threads(threads: int) -> int:
    return _int_option("--threads", threads, 0, 1024)


def batch_values(instances: Iterable[InstanceLike], method: Union[str, Method] = "auto", *,
                 threads: int = 0, bits: int = 64, gap: float = 1e-9, max_nodes: Optional[int] = None,
                 epsilon: Exact = "1/10", neighbours: int = 4, timeout: Optional[float] = None):
    """The delivery times of many instances as a NumPy structured array with
    fields ``value``, ``lower``, ``upper`` (float64; lower and upper rounded
    outward from the certified bounds, so ``lower <= T <= upper`` still holds)
    and ``status`` (0 solved, 1 failed, 2 not finished before the timeout;
    NaN values then). No results are kept (the instance texts are)."""
    import numpy as np
    o = _options(method, bits, "none", False, gap, max_nodes, epsilon, neighbours, timeout)
    texts, failed = _texts(instances)
    value, lower, upper, status = _ponyx.batch_values(texts, _threads(threads), **o)
    for i in failed:
        status[i] = 1
    a = np.empty(len(value), dtype=[("value", "f8"), ("lower", "f8"), ("upper", "f8"), ("status", "i1")])
    a["value"], a["lower"], a["upper"], a["status"] = value, lower, upper, status
    return a


def ratio(instance: InstanceLike, *, bits: int = 64, timeout: Optional[float] = None) -> RatioResult:
    """The certified competitive ratio T_online / T_opt (``ponyx ratio``)."""
    o = _options("auto", bits, "none", False, 1e-9, None, "1/10", 4, timeout)
    del o["method"], o["algebraic"]
    _int_option("--bits", bits, 1, 9998)
    compact, indented = _ponyx.ratio(_instance_text(instance), **o)
    d = json.loads(compact)
    return RatioResult(CertifiedNumber._from(d["ratio"]), Result(d["online"]), Result(d["optimum"]),
                       (compact, indented))


def worst_case(robots: int = 2, *, trials: int = 20, seed: int = 1, evaluations: int = 300,
               algorithm: str = "multistart", start: str = "random") -> WorstCase:
    """Searches for instances with a large certified ratio (``ponyx worst-case``);
    ``algorithm``: multistart, crs2, isres or mlsl; ``start``: random or relay-family."""
    if not isinstance(algorithm, str) or not isinstance(start, str):
        raise TypeError("algorithm and start are names (str)")
    compact, indented = _ponyx.worst_case(_int_option("--robots", robots, 2, 8),
                                          _int_option("--trials", trials, 1, 1000000),
                                          _int_option("--seed", seed, 0, 2 ** 64 - 1),
                                          _int_option("--evaluations", evaluations, 1, 1000000),
                                          algorithm, start)
    d = json.loads(compact)
    return WorstCase(Instance.from_dict(d["instance"]), CertifiedNumber._from(d["ratio"]),
                     Result(d["online"]), Result(d["optimum"]), int(d["evaluations"]), (compact, indented),
                     tuple((int(e), float(v)) for e, v in d["convergence"]))


def relay_family(robots: int = 3, *, digits: int = 12) -> RelayFamily:
    """The relay family's instance for ``robots`` robots (``ponyx relay-family``)."""
    text, time, handovers = _ponyx.relay_family(_int_option("--robots", robots, 1, 256),
                                                _int_option("--digits", digits, 4, 17))
    inst = Instance.from_dict(json.loads(text))
    t = Fraction(time)
    return RelayFamily(inst, tuple(r.speed for r in inst.robots), t, 1 / t,
                       tuple((Fraction(a), Fraction(b)) for a, b in handovers))


@dataclass(frozen=True)
class GraphDelivery:
    """Earliest delivery on a graph (Carvalho, Erlebach, Papadopoulos):
    exact times as Fractions; ``chain`` lists agent indices."""
    reachable: bool
    time: Optional[Fraction]  #: None when the target cannot be reached
    chain: Tuple[int, ...]
    handovers: Tuple[Dict[str, Any], ...]
    legs: Tuple[Dict[str, Any], ...]
    settled: int


def fast_delivery(nodes: int, edges: Iterable[Tuple[int, int, Exact]],
                  agents: Iterable[Union[Tuple[str, int, Exact], Tuple[str, int, Exact, Exact]]],
                  source: int, target: int, *, inside_edges: bool = True) -> GraphDelivery:
    """Fast delivery on an undirected graph with exact edge lengths: agents
    ``(id, start node, speed[, release time])`` carry a package from node
    ``source`` to node ``target``, handing it over at nodes or (by default)
    inside edges. Times are exact rationals."""
    big = 2 ** 62
    node = lambda name, v: _int_option(name, v, 0, big)
    es = [(node(f"edges[{i}][0]", u), node(f"edges[{i}][1]", v), _exact_string(_fraction(l, f"edges[{i}].length")))
          for i, (u, v, l) in enumerate(edges)]
    ags = []
    for i, a in enumerate(agents):
        a = tuple(a)
        if not 3 <= len(a) <= 4:
            raise InputError(f"agents[{i}]: expected (id, start, speed[, release])")
        if not isinstance(a[0], str) or not a[0]:
            raise InputError(f"agents[{i}].id: expected a non-empty string")
        release = a[3] if len(a) > 3 else 0
        ags.append((a[0], node(f"agents[{i}].start", a[1]), _exact_string(_fraction(a[2], f"agents[{i}].speed")),
                    _exact_string(_fraction(release, f"agents[{i}].release"))))
    d = _ponyx.fast_delivery(_int_option("nodes", nodes, 1, 10 ** 8), es, ags, node("source", source),
                             node("target", target), bool(inside_edges))
    conv = ("offset", "time", "length", "enter_offset", "exit_offset", "depart", "arrive")
    fix = lambda e: {k: (_exact(v) if k in conv else v) for k, v in e.items()}
    return GraphDelivery(d["reachable"], _exact(d["time"]) if d["reachable"] else None, tuple(d["chain"]),
                         tuple(fix(h) for h in d["handovers"]), tuple(fix(l) for l in d["legs"]), d["settled"])


@dataclass(frozen=True)
class GraphResult:
    """The result of ``ponyx graph`` (docs/cli.md "graph"): exact times;
    handovers and route legs as dicts with Fractions; names as in the file."""
    reachable: bool
    delivery_time: Optional[CertifiedNumber]
    chain: Tuple[str, ...]
    handovers: Tuple[Dict[str, Any], ...]
    route: Tuple[Dict[str, Any], ...]
    statistics: Dict[str, int]
    _json: Tuple[str, str] = field(repr=False, default=("", ""))

    def to_json(self, indent: Optional[int] = 2) -> str:
        """The command line's output, byte for byte (indent=None: compact)."""
        return self._json[0] if indent is None else self._json[1]


def graph(path: Union[str, "os.PathLike[str]"], *, agents: Union[None, str, "os.PathLike[str]"] = None,
          format: str = "auto", nodes_only: bool = False) -> GraphResult:
    """Fast delivery on a graph file, like ``ponyx graph``: the JSON graph
    format, or DIMACS ``.gr``, Graphviz DOT (``.dot``, ``.gv``) or GraphML
    (``.graphml``; or ``format=``) with the ``agents`` file."""
    path = os.fspath(path)
    if format not in ("auto", "json", "dimacs", "dot", "graphml"):
        raise InputError(f"--format: expected auto, json, dimacs, dot or graphml, got {format!r}")
    if format == "auto":
        format = ("dimacs" if path.endswith(".gr") else "dot" if path.endswith((".dot", ".gv"))
                  else "graphml" if path.endswith(".graphml") else "json")
    if format == "json":
        if agents is not None:
            raise InputError("--agents, --coordinates: for a DIMACS, DOT or GraphML graph only (a JSON graph holds its agents)")
        compact, indented = _ponyx.graph(_instance_text(path, True), "", "", bool(nodes_only), "json")
    else:
        if agents is None:
            raise InputError("--agents: required with a DIMACS, DOT or GraphML graph")
        text = _instance_text(os.fspath(agents), True)
        compact, indented = _ponyx.graph("", path, text, bool(nodes_only), format)
    d = json.loads(compact)

    def exact(e: Dict[str, Any]) -> Dict[str, Any]:
        out = {}
        for k, v in e.items():
            if isinstance(v, dict) and "lower" in v:
                out[k] = CertifiedNumber._from(v)
            elif isinstance(v, dict):
                out[k] = exact(v)
            elif k in ("length", "enter_offset", "exit_offset", "offset"):
                out[k] = _exact(v)
            else:
                out[k] = v
        return out

    return GraphResult(d["reachable"], CertifiedNumber._from(d["delivery_time"]) if d["reachable"] else None,
                       tuple(d.get("chain", [])), tuple(exact(h) for h in d.get("handovers", [])),
                       tuple(exact(l) for l in d.get("route", [])), dict(d["statistics"]), (compact, indented))


def plot(result: Result, ax: Any = None, *, labels: bool = True, legend: bool = True):
    """Draws a result onto a Matplotlib axes (a new figure when ax is None):
    S, D, the robots, each carrier's way, the handover points. Drawing only
    (double precision). Returns the axes."""
    from .plotting import plot as _plot
    return _plot(result, ax, labels=labels, legend=legend)
