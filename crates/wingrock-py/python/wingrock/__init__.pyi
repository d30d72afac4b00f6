"""Type stubs of the wingrock package (docs/python.md)."""

import os
from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

#: A TOML file path, TOML text, or a dict of the case schema (README "Case files").
Case = Union[str, "os.PathLike[str]", Dict[str, Any]]

#: One per-point result: the keys of the CLI's ``--json`` objects.
Record = Dict[str, Any]

class WingrockError(Exception):
    """A command gave no result; ``key`` is the case key or keyword argument it names."""

    key: Optional[str]
    def __init__(self, message: str, key: Optional[str] = ...) -> None: ...

class CaseError(WingrockError, ValueError):
    """The case or an argument is wrong."""

class CaseNote(UserWarning):
    """A case section or key that the command does not use."""

def predict(case: Case, *, strict: bool = ...) -> List[Record]:
    """Wing rock at every angle of attack of the case: the objects of ``wingrock predict --json``
    (``alpha_deg``, ``dof``, ``method``, ``status``, ``amplitude_deg``, ``amplitude_rad``,
    ``omega_rad_s``, ``period_s``, ``stable``, 3-DOF ``G``, ``H``, ``reason``, ``roots``,
    ``origin_stable``, ``uncertainty``)."""

def simulate(
    case: Case,
    *,
    alpha_deg: Optional[float] = ...,
    phi0_deg: float = ...,
    cycles: Optional[int] = ...,
    max_steps: Optional[int] = ...,
    max_seconds: Optional[float] = ...,
    max_total_steps: Optional[int] = ...,
    strict: bool = ...,
) -> List[Record]:
    """The case integrated in time to a settled state: the objects of ``wingrock simulate --json``."""

def derivatives(
    case: Optional[Case] = ...,
    *,
    avl: Optional[Union[str, "os.PathLike[str]"]] = ...,
    alpha_deg: Optional[Union[float, Sequence[float]]] = ...,
    beta_deg: float = ...,
    potential: bool = ...,
) -> List[Record]:
    """Stability derivatives of a planform (case with ``[geometry]``, or ``avl=`` an AVL file):
    the objects of ``wingrock derivatives --json``."""

def aero(
    case: Case,
    *,
    alpha_deg: float,
    beta_deg: float = ...,
    pbar: float = ...,
    rbar: float = ...,
    potential: bool = ...,
) -> Dict[str, float]:
    """Coefficients ``CL``, ``CD``, ``CY``, ``Cl``, ``Cm``, ``Cn`` at one state: ``wingrock aero --json``."""

def sweep(
    case: Case,
    *,
    progress: Optional[Callable[[int, int], Any]] = ...,
    strict: bool = ...,
) -> List[Record]:
    """The outer aero-dynamics iteration at every point of the case: the objects of
    ``wingrock sweep --json``; ``progress(done, total)`` is called while it runs."""

def unsteady(
    case: Case,
    *,
    motion: Optional[str] = ...,
    alpha_deg: Optional[float] = ...,
) -> Dict[str, Any]:
    """The unsteady vortex lattice: ``wingrock unsteady --json``, the time histories as
    ``float64`` arrays. Ctrl-C stops the run within one time step and raises
    ``KeyboardInterrupt``."""

def identify(
    case: Union[str, "os.PathLike[str]"],
    *,
    alpha_deg: Union[float, Sequence[float], None] = ...,
    reduced_frequency: Optional[float] = ...,
    out: Union[str, "os.PathLike[str]", None] = ...,
    at_iterate: Union[bool, float, None] = ...,
    spread: Optional[float] = ...,
) -> List[Record]:
    """Eqs. 2-3, the polynomial and the lag candidates identified from forced-roll cycles of the
    unsteady lattice: ``wingrock identify --json``, one dict per angle of attack. ``at_iterate``
    (True, or a start amplitude in deg) adds ``average_conditions``: the paper's outer iteration
    with the derivatives re-identified at each iterate (``identify --at-iterate``); ``spread``
    (with it) is the local design's relative spread (``--spread``, default 0.2). Ctrl-C stops
    the forced roll that is running within one time step and raises ``KeyboardInterrupt``; the
    cancelled angle is not cached."""

def columns(records: Iterable[Record]) -> Dict[str, npt.NDArray[Any]]:
    """Per-point dicts as numpy columns, nested keys flattened with dots."""

def _predict_timed(case: Case, *, strict: bool = ...) -> Tuple[List[Record], float]: ...
