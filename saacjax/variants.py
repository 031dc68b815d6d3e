"""The learner variants: names, aliases, and what each one is made of.

A variant is an agent critic kind (twin soft Q critics, or TQC-style quantile critics) times an
adversary risk head (none, ``cons``, ``msd``, ``cvar``). See ``docs/design.md`` ("Algorithms").
The risk heads' functions and the beta rules (``Config.beta_rule``) are registered in
``saacjax.risk``.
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
    critic_hidden: the agent critics' layer widths, or None for ``Config.hidden`` (the actor
      always uses ``Config.hidden``); ``Config.critic_hidden`` overrides it.
    """

    name: str
    critic: str
    risk: str | None
    n_critics: int
    drop_per_critic: int
    critic_hidden: tuple[int, ...] | None = None

    @property
    def adversarial(self) -> bool:
        return self.risk is not None


# TQC: 5 critics x 25 quantiles, top 2 per critic dropped (Kuznetsov et al. 2020), with the
# TQC authors' network sizes: critics 3 x 512, actor 2 x 256 (Config.hidden's default); the
# SAAC paper says it used TQC's hyperparameters. TQC-CVaR: the same, 4 per critic dropped
# (16 % of the atoms; the paper's Sec. 5.2).
# SAAC-CVaR needs a distributional agent critic for its CVaR head; it keeps SAC's two
# critics and sizes, as quantile critics that keep all atoms (drop 0): TQC's truncation
# belongs to TQC, not to the SAAC-vs-SAC comparison, and the first author's code keeps them
# all too (issue 12).
_TQC_CRITIC = (512, 512, 512)
_SPECS = {
    "sac": VariantSpec("sac", "twin", None, 2, 0),
    "saac-cons": VariantSpec("saac-cons", "twin", "cons", 2, 0),
    "saac-msd": VariantSpec("saac-msd", "twin", "msd", 2, 0),
    "saac-cvar": VariantSpec("saac-cvar", "quantile", "cvar", 2, 0),
    "tqc": VariantSpec("tqc", "quantile", None, 5, 2, _TQC_CRITIC),
    "tqc-cvar": VariantSpec("tqc-cvar", "quantile", None, 5, 4, _TQC_CRITIC),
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
