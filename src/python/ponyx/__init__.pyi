# SPDX-License-Identifier: LGPL-3.0-or-later
# Type stubs of the Python module ponyx (docs/python.md).
import os
from dataclasses import dataclass
from decimal import Decimal
from enum import Enum
from fractions import Fraction
from typing import Any, Dict, Iterable, List, Optional, Tuple, Union

import numpy

__version__: str

class InputError(ValueError): ...
class UnsupportedError(InputError): ...
class BudgetError(UnsupportedError): ...
class DeadlineError(BudgetError): ...
class InternalError(RuntimeError): ...

def dependency_versions() -> str: ...

class Method(str, Enum):
    AUTO = "auto"
    TWO_ROBOT = "two-robot"
    SINGLE_ROBOT = "single-robot"
    EXACT = "exact"
    GRID = "grid"
    ONLINE = "online"

class Case(str, Enum):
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

Exact = Union[int, Fraction, Decimal, str, float]

@dataclass
class Robot:
    id: str
    position: Tuple[Fraction, Fraction]
    speed: Fraction
    def __init__(self, id: str, position: Tuple[Exact, Exact], speed: Exact) -> None: ...

@dataclass
class Instance:
    source: Tuple[Fraction, Fraction]
    destination: Tuple[Fraction, Fraction]
    robots: List[Robot]
    def __init__(self, source: Tuple[Exact, Exact], destination: Tuple[Exact, Exact],
                 robots: Iterable[Union[Robot, Dict[str, Any]]] = ...) -> None: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_json(self) -> str: ...
    @staticmethod
    def from_dict(d: Dict[str, Any]) -> Instance: ...
    @staticmethod
    def load(path: Union[str, os.PathLike[str]]) -> Instance: ...

InstanceLike = Union[Instance, Dict[str, Any], str, bytes, os.PathLike[str]]

@dataclass(frozen=True)
class Algebraic:
    polynomial: Tuple[int, ...]
    isolating_interval: Tuple[Fraction, Fraction]

@dataclass(frozen=True)
class CertifiedNumber:
    lower: Fraction
    upper: Fraction
    value: Optional[float]
    algebraic: Optional[Algebraic]
    @property
    def exact(self) -> bool: ...
    @property
    def width(self) -> Fraction: ...
    def __contains__(self, q: Any) -> bool: ...
    def __float__(self) -> float: ...

@dataclass(frozen=True)
class Handover:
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

class Result:
    method: Method
    certified: bool
    case: Case
    delivery_time: CertifiedNumber
    chain: List[str]
    handovers: List[Handover]
    parameter_name: Optional[str]
    parameter: Optional[CertifiedNumber]
    relative_gap: Optional[float]
    guarantee: Optional[str]
    trajectories: List[Trajectory]
    statistics: Dict[str, int]
    notes: List[str]
    schema_version: int
    source_choice: Optional[int]
    destination_choice: Optional[int]
    source_point: Optional[Tuple[Fraction, Fraction]]
    destination_point: Optional[Tuple[Fraction, Fraction]]
    status: Optional[str]
    @property
    def instance(self) -> Optional[Instance]: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_json(self, indent: Optional[int] = ...) -> str: ...
    def svg(self, title: str = ..., style: str = ...) -> str: ...
    def tikz(self, title: str = ..., style: str = ...) -> str: ...
    def _repr_svg_(self) -> Optional[str]: ...

@dataclass(frozen=True)
class Failure:
    line: int
    message: str
    finished: bool

@dataclass(frozen=True)
class RatioResult:
    ratio: CertifiedNumber
    online: Result
    optimum: Result
    def to_json(self, indent: Optional[int] = ...) -> str: ...

@dataclass(frozen=True)
class WorstCase:
    instance: Instance
    ratio: CertifiedNumber
    online: Result
    optimum: Result
    evaluations: int
    convergence: Tuple[Tuple[int, float], ...]
    def to_json(self, indent: Optional[int] = ...) -> str: ...

@dataclass(frozen=True)
class RelayFamily:
    instance: Instance
    speeds: Tuple[Fraction, ...]
    time: Fraction
    ratio_lower: Fraction
    handovers: Tuple[Tuple[Fraction, Fraction], ...]

@dataclass(frozen=True)
class GraphDelivery:
    reachable: bool
    time: Optional[Fraction]
    chain: Tuple[int, ...]
    handovers: Tuple[Dict[str, Any], ...]
    legs: Tuple[Dict[str, Any], ...]
    settled: int

def solve(instance: InstanceLike, method: Union[str, Method] = ..., *, bits: int = ..., algebraic: str = ...,
          statistics: bool = ..., gap: float = ..., max_nodes: Optional[int] = ..., epsilon: Exact = ...,
          neighbours: int = ..., timeout: Optional[float] = ..., anytime: bool = ...) -> Result: ...
def online(instance: InstanceLike, *, bits: int = ..., algebraic: str = ...,
           timeout: Optional[float] = ...) -> Result: ...
def batch(instances: Iterable[InstanceLike], method: Union[str, Method] = ..., *, threads: int = ...,
          errors: str = ..., bits: int = ..., algebraic: str = ..., statistics: bool = ..., gap: float = ...,
          max_nodes: Optional[int] = ..., epsilon: Exact = ..., neighbours: int = ...,
          timeout: Optional[float] = ...) -> List[Union[Result, Failure]]: ...
def batch_values(instances: Iterable[InstanceLike], method: Union[str, Method] = ..., *, threads: int = ...,
                 bits: int = ..., gap: float = ..., max_nodes: Optional[int] = ..., epsilon: Exact = ...,
                 neighbours: int = ..., timeout: Optional[float] = ...) -> numpy.ndarray: ...
def ratio(instance: InstanceLike, *, bits: int = ..., timeout: Optional[float] = ...) -> RatioResult: ...
def worst_case(robots: int = ..., *, trials: int = ..., seed: int = ..., evaluations: int = ...,
               algorithm: str = ..., start: str = ...) -> WorstCase: ...
def relay_family(robots: int = ..., *, digits: int = ...) -> RelayFamily: ...
def fast_delivery(nodes: int, edges: Iterable[Tuple[int, int, Exact]],
                  agents: Iterable[Union[Tuple[str, int, Exact], Tuple[str, int, Exact, Exact]]],
                  source: int, target: int, *, inside_edges: bool = ...) -> GraphDelivery: ...
@dataclass(frozen=True)
class GraphResult:
    reachable: bool
    delivery_time: Optional[CertifiedNumber]
    chain: Tuple[str, ...]
    handovers: Tuple[Dict[str, Any], ...]
    route: Tuple[Dict[str, Any], ...]
    statistics: Dict[str, int]
    def to_json(self, indent: Optional[int] = ...) -> str: ...

def graph(path: Union[str, os.PathLike[str]], *, agents: Union[None, str, os.PathLike[str]] = ...,
          format: str = ..., nodes_only: bool = ...) -> GraphResult: ...
def plot(result: Result, ax: Any = ..., *, labels: bool = ..., legend: bool = ...) -> Any: ...
