"""wingrock: wing rock (roll limit cycles of slender wings) from Python.

Every function runs one command of the ``wingrock`` CLI on a case and returns what
``wingrock <command> --json`` prints, as Python objects: dicts with the same keys in the same
order, lists, and numpy ``float64`` arrays where the JSON has arrays of numbers (time
histories). A case is a TOML file path (``str`` or ``os.PathLike``), TOML text, or a ``dict`` of
the same schema (README "Case files"). Long calls release the GIL.

Errors raise :class:`CaseError` (bad input; also a ``ValueError``) or :class:`WingrockError`
(no result), with the CLI's one-line message as ``str(e)`` and the case key it names as
``e.key``. Notes on case sections a command does not use are :class:`CaseNote` warnings.

See docs/python.md in the repository.
"""

from typing import Any, Dict, Iterable, List, Optional

__all__ = [
    "predict",
    "simulate",
    "derivatives",
    "aero",
    "sweep",
    "unsteady",
    "identify",
    "columns",
    "WingrockError",
    "CaseError",
    "CaseNote",
    "__version__",
]


class WingrockError(Exception):
    """A wingrock command gave no result: ``str(e)`` is the one-line message, ``key`` the case
    key (``"flight.speed"``) or keyword argument (``"alpha_deg"``) it names, or None."""

    def __init__(self, message: str, key: Optional[str] = None) -> None:
        super().__init__(message)
        self.key = key

    def __reduce__(self):  # keep `key` through pickling (Dask workers send errors back)
        return (type(self), (str(self), self.key))


class CaseError(WingrockError, ValueError):
    """The case (or an argument) is wrong: a missing, unknown or invalid key, or a file that
    cannot be read."""


class CaseNote(UserWarning):
    """A case section or key that the command does not use (the CLI's ``note:`` lines)."""


from ._wingrock import (  # noqa: E402  (the classes above must exist when it raises)
    __version__,
    _predict_timed,
    aero,
    derivatives,
    predict,
    simulate,
    identify,
    sweep,
    unsteady,
)


def _flatten(record: Dict[str, Any], prefix: str, out: Dict[str, Any]) -> None:
    for k, v in record.items():
        name = prefix + k
        if isinstance(v, dict):
            _flatten(v, name + ".", out)
        else:
            out[name] = v


def columns(records: Iterable[Dict[str, Any]]) -> Dict[str, Any]:
    """The per-point dicts of :func:`sweep` (or :func:`predict`, :func:`simulate`) as columns.

    One numpy array per scalar key, nested dicts flattened with dots (``"derivatives.Cl_beta"``),
    keys in first-seen order. Numbers (and None, as NaN) give ``float64`` arrays, bools without
    None ``bool`` arrays, anything else ``object`` arrays; a key missing from a record counts as
    None. Keys whose values are lists (``roots``) are left out.
    """
    import numpy as np

    flat: List[Dict[str, Any]] = []
    keys: Dict[str, None] = {}
    for r in records:
        f: Dict[str, Any] = {}
        _flatten(r, "", f)
        flat.append(f)
        for k in f:
            keys.setdefault(k, None)
    out: Dict[str, Any] = {}
    for k in keys:
        values = [f.get(k) for f in flat]
        present = [v for v in values if v is not None]
        if any(isinstance(v, (list, tuple, np.ndarray)) for v in present):
            continue
        if present and all(isinstance(v, bool) for v in present) and len(present) == len(values):
            out[k] = np.array(values, dtype=bool)
        elif present and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present):
            out[k] = np.array([np.nan if v is None else v for v in values], dtype=np.float64)
        else:
            out[k] = np.array(values, dtype=object)
    return out
