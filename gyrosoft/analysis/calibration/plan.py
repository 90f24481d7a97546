"""What a plan of positions can determine of the manual's model (task 15), before or after measuring.

The manual's model (method notes §5) with the bias in g (the manual's Δa/g, so its column is 1
rather than 1/g):

    U = Kz·(a_z(1 + δM) + Δa + μ33·a_x − μ34·a_y),   a_z = cos δ cos h, a_x = −sin δ cos h, a_y = sin h

written U = N·X, X = [Kz, Kz·δM, Kz·Δa, Kz·μ33, Kz·μ34] (+ Kz·k for each IEEE Std 1293 term k
asked for: K2·a_z², K3·a_z³, cross-axis Kzx·a_z·a_x, Kzy·a_z·a_y, Kxx·a_x², Kyy·a_y², Kxy·a_x·a_y).
The first two columns are always identical, so only K = Kz(1 + δM) is estimable and δM exists
only against a nominal Kz; with one tilt h the constant and the −sin h columns are proportional
and Δa, μ34 are confounded. Rather than special-casing those, the plan is analysed as any design:
SVD, numerical rank, and a linear function cᵀX is estimable when c lies in the row space of N
(orthogonal to its null space); what is not estimable is grouped and explained.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from gyrosoft.analysis.calibration.common import CalibrationError, finite_or_none, input_axes, note
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message

RANK_RTOL = 1e-8  # singular values below this fraction of the largest count as zero
ESTIMABLE_TOL = 1e-6  # a function whose null-space share exceeds this is not estimable
ILL_CONDITIONED = 1e4

COLUMNS = ("Kz", "Kz_dM", "Kz_da", "Kz_mu33", "Kz_mu34")
#: IEEE Std 1293 terms in the table's axes (input z, cross axes x and y), as functions of (a_z, a_x, a_y)
TERMS = {
    "K2": lambda z, x, y: z * z,
    "K3": lambda z, x, y: z * z * z,
    "Kzx": lambda z, x, y: z * x,
    "Kzy": lambda z, x, y: z * y,
    "Kxx": lambda z, x, y: x * x,
    "Kyy": lambda z, x, y: y * y,
    "Kxy": lambda z, x, y: x * y,
}
TERM_UNITS = {"K2": "1/g", "K3": "1/g2", "Kzx": "1/g", "Kzy": "1/g", "Kxx": "1/g", "Kyy": "1/g", "Kxy": "1/g"}
BASE = ("K", "dM", "da", "mu33", "mu34")
UNITS = {"K": "V/g", "dM": "1", "da": "g", "mu33": "rad", "mu34": "rad", **TERM_UNITS}
SYMBOLS = {"K": "K", "dM": "δM", "da": "Δa", "mu33": "μ33", "mu34": "μ34"}


def _check_terms(terms: Sequence[str]) -> tuple[str, ...]:
    unknown = [t for t in terms if t not in TERMS]
    if unknown:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP("Calibration", "Unknown model term {term} (known: {known})."),
                term=unknown[0],
                known=", ".join(TERMS),
            )
        )
    return tuple(dict.fromkeys(terms))


def design_matrix(h_deg, delta_deg, terms: Sequence[str] = ()) -> np.ndarray:
    """N: one row per position, columns :data:`COLUMNS` then the *terms*."""
    z, x, y = input_axes(np.atleast_1d(h_deg), np.atleast_1d(delta_deg))
    columns = [z, z, np.ones_like(z), x, -y] + [TERMS[t](z, x, y) for t in _check_terms(terms)]
    return np.column_stack(columns)


def parameter_functions(names: Sequence[str], p: int, terms: Sequence[str]) -> dict[str, np.ndarray]:
    """For each reported parameter, the linear function of X it is the numerator of."""
    out = {}
    for name in names:
        c = np.zeros(p)
        if name in ("K", "dM"):
            c[0] = c[1] = 1.0
        else:
            c[COLUMNS.index("Kz_" + name) if name in BASE else len(COLUMNS) + list(terms).index(name)] = 1.0
        out[name] = c
    return out


@dataclass(frozen=True)
class Svd:
    u: np.ndarray
    s: np.ndarray
    vt: np.ndarray
    rank: int

    @property
    def null(self) -> np.ndarray:
        return self.vt[self.rank :].T

    def null_share(self, c: np.ndarray) -> float:
        """How much of the function cᵀX lies outside the row space (0: estimable)."""
        norm = float(np.linalg.norm(c))
        return float(np.linalg.norm(self.null.T @ c)) / norm if norm else 0.0


def svd_of(n: np.ndarray) -> Svd:
    # No column scaling: every parameter is dimensionless and one unit of any of them moves U by
    # at most K, so N's own singular values say how well the plan separates them (a column
    # scaled up from a tiny sin h would look as good as any other).
    u, s, vt = np.linalg.svd(n, full_matrices=True)
    rank = int(np.sum(s > RANK_RTOL * s[0])) if s.size and s[0] > 0 else 0
    return Svd(u, s, vt, rank)


@dataclass(frozen=True)
class PlanCheck:
    """What a plan of positions can and cannot determine, before or after measuring."""

    n_positions: int
    terms: tuple[str, ...]
    rank: int
    n_columns: int
    condition_number: float | None  # of the estimable part: largest / smallest non-zero singular value
    singular_values: tuple[float, ...]  # of N
    estimable: dict[str, bool]  # K, dM, da, mu33, mu34 and the terms
    confounded: tuple[tuple[str, ...], ...]  # groups of parameters that enter only together
    column_estimable: dict[str, bool]  # the manual's X one by one: Kz, Kz_dM, Kz_da, Kz_mu33, Kz_mu34 …
    column_groups: tuple[tuple[str, ...], ...]  # columns of X that enter only together
    residual_dof: int
    identifiable_terms: tuple[str, ...]  # IEEE terms the plan would also determine if added
    notes: tuple[Message, ...]

    def to_json(self) -> dict[str, Any]:
        return {
            "positions": self.n_positions,
            "terms": list(self.terms),
            "rank": self.rank,
            "columns": self.n_columns,
            "condition_number": finite_or_none(self.condition_number),
            "singular_values": [float(s) for s in self.singular_values],
            "estimable": dict(self.estimable),
            "confounded": [list(g) for g in self.confounded],
            "columns_estimable": dict(self.column_estimable),
            "column_groups": [list(g) for g in self.column_groups],
            "residual_dof": self.residual_dof,
            "identifiable_terms": list(self.identifiable_terms),
            "notes": [m.english for m in self.notes],
            "note_messages": [m.to_json() for m in self.notes],
        }


@dataclass(frozen=True)
class _Analysis:
    n: np.ndarray
    svd: Svd
    estimable: dict[str, bool]
    groups: tuple[tuple[str, ...], ...]
    silent: frozenset[str]
    column_estimable: dict[str, bool]
    column_groups: tuple[tuple[str, ...], ...]


def _groups(svd: Svd, funcs: dict[str, np.ndarray], lost: list[str]) -> tuple[tuple[str, ...], ...]:
    """Functions not estimable on their own, grouped where their null-space parts overlap (the
    projector onto the null space is basis-free, so the grouping does not depend on the SVD)."""
    vecs = {name: svd.null.T @ funcs[name] for name in lost}
    parent = {name: name for name in lost}

    def root(name: str) -> str:
        while parent[name] != name:
            name = parent[name]
        return name

    for i, a in enumerate(lost):
        for b in lost[i + 1 :]:
            if abs(float(vecs[a] @ vecs[b])) > ESTIMABLE_TOL:
                parent[root(b)] = root(a)
    out: dict[str, list[str]] = {}
    for name in lost:
        out.setdefault(root(name), []).append(name)
    return tuple(tuple(g) for g in out.values())


def _analyse(h: np.ndarray, d: np.ndarray, terms: tuple[str, ...], nominal: bool) -> _Analysis:
    n = design_matrix(h, d, terms)
    svd = svd_of(n)
    names = (*BASE, *terms)
    funcs = parameter_functions(names, n.shape[1], terms)
    share = {name: svd.null_share(c) for name, c in funcs.items()}
    k_ok = share["K"] <= ESTIMABLE_TOL
    estimable = {}
    for name in names:
        if name == "K":
            estimable[name] = k_ok
        elif name == "dM":
            estimable[name] = k_ok and nominal
        else:
            estimable[name] = k_ok and share[name] <= ESTIMABLE_TOL
    lost = [name for name in names if name != "dM" and share[name] > ESTIMABLE_TOL]
    silent = frozenset(name for name in lost if not np.any(np.abs(n @ funcs[name]) > 1e-12))
    columns = (*COLUMNS, *(f"Kz_{t}" for t in terms))
    unit = {c: np.eye(len(columns))[j] for j, c in enumerate(columns)}
    column_share = {c: svd.null_share(v) for c, v in unit.items()}
    return _Analysis(
        n=n,
        svd=svd,
        estimable=estimable,
        groups=_groups(svd, funcs, lost),
        silent=silent,
        column_estimable={c: share_c <= ESTIMABLE_TOL for c, share_c in column_share.items()},
        column_groups=_groups(svd, unit, [c for c in columns if column_share[c] > ESTIMABLE_TOL]),
    )


def _notes(h: np.ndarray, n_rows: int, groups, silent: set[str], nominal: bool, dof: int) -> list[Message]:
    notes = [
        note(
            QT_TRANSLATE_NOOP(
                "Calibration",
                "The manual's first two columns are identical (cos δ cos h): Kz and Kz·δM enter only as "
                "K = Kz(1 + δM); no plan can determine them apart, only K.",
            )
        )
    ]
    if nominal:
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration", "δM is given against the nominal scale factor: δM = K/Kz_nom − 1."
                )
            )
        )
    else:
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "δM needs a nominal (passport) scale factor to compare K with; none was given.",
                )
            )
        )
    sin_h = np.unique(np.round(np.sin(np.radians(h)), 9))
    for group in groups:
        symbols = ", ".join(SYMBOLS.get(g, g) for g in group)
        if group == ("mu34",) and sin_h.size == 1 and sin_h[0] == 0:
            notes.append(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration",
                        "All positions are at h = 0°, where the −sin h column is zero: μ34 does not "
                        "affect any reading and stays undetermined (Δa is determined). Add positions at "
                        "a second tilt h.",
                    )
                )
            )
        elif set(group) == {"da", "mu34"} and sin_h.size == 1:
            notes.append(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration",
                        "All positions are at one tilt h = {h:g}°: the constant and −sin h columns are "
                        "proportional, so Δa and μ34 are confounded (only Δa − μ34·sin h is determined). "
                        "Add positions at a second tilt h.",
                    ),
                    h=float(np.degrees(np.arcsin(sin_h[0]))),
                )
            )
        elif len(group) == 1 and group[0] in silent:
            notes.append(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration", "{parameter} does not affect any reading at these positions."
                    ),
                    parameter=symbols,
                )
            )
        else:
            notes.append(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration",
                        "{parameters} cannot be told apart by these positions: they enter only together.",
                    ),
                    parameters=symbols,
                )
            )
    if any("K" in g for g in groups):
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "K is not determined, so neither are Δa, μ33, μ34 and the other terms, which are "
                    "ratios to it.",
                )
            )
        )
    if dof <= 0:
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "No position to spare (positions {n} ≤ rank {rank}): the fit passes through every "
                    "reading and cannot check itself; add positions.",
                ),
                n=n_rows,
                rank=n_rows - dof,
            )
        )
    return notes


def check_plan(
    h_deg, delta_deg, terms: Sequence[str] = (), nominal_k_v_per_g: float | None = None
) -> PlanCheck:
    """What measuring at these positions will determine (the readings do not matter)."""
    h = np.atleast_1d(np.asarray(h_deg, float))
    d = np.atleast_1d(np.asarray(delta_deg, float))
    if h.shape != d.shape or h.size == 0:
        raise CalibrationError(
            note(QT_TRANSLATE_NOOP("Calibration", "A plan needs positions, each with its h and δ."))
        )
    terms = _check_terms(terms)
    nominal = nominal_k_v_per_g is not None
    found = _analyse(h, d, terms, nominal)
    svd, estimable = found.svd, found.estimable
    dof = int(h.size - svd.rank)
    notes = _notes(h, int(h.size), found.groups, found.silent, nominal, dof)
    if {"K2", "Kxx", "Kyy"} <= set(terms):
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "a_z² + a_x² + a_y² = 1 at every position: K2, Kxx, Kyy and Δa can never all be "
                    "separated; leave one of the three terms out.",
                )
            )
        )
    cond = float(svd.s[0] / svd.s[svd.rank - 1]) if svd.rank else None
    if cond is not None and cond > ILL_CONDITIONED:
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "The plan is ill-conditioned (condition number {cond:.3g}): the positions barely "
                    "separate some parameters, whose uncertainties will be large.",
                ),
                cond=cond,
            )
        )
    extra = []
    for term in TERMS:
        if term in terms:
            continue
        with_term = _analyse(h, d, (*terms, term), nominal).estimable
        if with_term[term] and all(with_term[k] for k, ok in estimable.items() if ok):
            extra.append(term)
    return PlanCheck(
        n_positions=int(h.size),
        terms=terms,
        rank=svd.rank,
        n_columns=int(found.n.shape[1]),
        condition_number=cond,
        singular_values=tuple(float(s) for s in svd.s),
        estimable=estimable,
        confounded=found.groups,
        column_estimable=found.column_estimable,
        column_groups=found.column_groups,
        residual_dof=dof,
        identifiable_terms=tuple(extra),
        notes=tuple(notes),
    )
