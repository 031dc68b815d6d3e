"""The learner variants: names, aliases, and what each one is made of.

A variant is an agent critic kind (twin soft Q critics, or TQC-style quantile critics) times an
adversary risk head (none, ``cons``, ``msd``, ``cvar``). See ``docs/design.md`` ("Algorithms").
"""
from __future__ import annotations

import dataclasses

VARIANTS = ("sac", "saac-cons", "saac-msd", "saac-cvar", "tqc", "tqc-cvar")
ALIASES = {
    "cons": "saac-cons",
    "msd": "saac-msd",
    "cvar": "saac-cvar",
    "saac": "saac-msd",
}


@dataclasses.dataclass(frozen=True)
class VariantSpec:
    """What a variant is built from.

    critic: 'twin' (two soft Q heads, min for targets and the actor) or 'quantile'
      (``n_critics`` x ``n_quantiles`` atoms, pooled, sorted, top ``drop_per_critic`` x
      ``n_critics`` atoms dropped in the target; actor on the mean of all atoms).
    risk: None (plain agent), 'cons', 'msd' or 'cvar' (the adversary's risk critic Q_psi).
    """

    name: str
    critic: str
    risk: str | None
    n_critics: int
    drop_per_critic: int

    @property
    def adversarial(self) -> bool:
        return self.risk is not None


# TQC: 5 critics x 25 quantiles, top 2 per critic dropped (Kuznetsov et al. 2020).
# TQC-CVaR: 4 per critic dropped (16 % of the atoms; the paper's Sec. 5.2).
# SAAC-CVaR needs a distributional agent critic for its CVaR head; it keeps SAC's two
# critics, as quantile critics with TQC's per-critic truncation of 2.
_SPECS = {
    "sac": VariantSpec("sac", "twin", None, 2, 0),
    "saac-cons": VariantSpec("saac-cons", "twin", "cons", 2, 0),
    "saac-msd": VariantSpec("saac-msd", "twin", "msd", 2, 0),
    "saac-cvar": VariantSpec("saac-cvar", "quantile", "cvar", 2, 2),
    "tqc": VariantSpec("tqc", "quantile", None, 5, 2),
    "tqc-cvar": VariantSpec("tqc-cvar", "quantile", None, 5, 4),
}


def canonical(name: str) -> str:
    """Full variant name for ``name`` or an alias; ValueError listing the choices otherwise."""
    key = str(name).strip().lower()
    key = ALIASES.get(key, key)
    if key not in _SPECS:
        raise ValueError(
            f"unknown variant {name!r}: choose one of {', '.join(VARIANTS)} "
            f"(aliases: {', '.join(f'{a}={v}' for a, v in ALIASES.items())})"
        )
    return key


def spec(name: str) -> VariantSpec:
    return _SPECS[canonical(name)]
