"""`Config`: one frozen dataclass for a training run, validated when it is built.

Defaults are the paper's SAC protocol (Haarnoja et al. 2018, App. D; SAAC paper Sec. 5):
1M env steps per seed, 2x256 MLPs, Adam 3e-4, batch 256, one gradient update per env step,
replay 1e6, gamma 0.99, tau 0.005, target entropy -|A|. Every bad field raises a
``ValueError`` that names the field, the value and the fix, before any long work starts.
"""
from __future__ import annotations

import dataclasses
import json
import math
from typing import Any, Mapping

from saacjax import variants as variants_lib

LOG_BACKENDS = ("jsonl", "csv", "tensorboard")


def _fail(field: str, value: Any, fix: str) -> None:
    raise ValueError(f"Config.{field}={value!r} is invalid: {fix}")


@dataclasses.dataclass(frozen=True)
class Config:
    # What to train.
    task: str = "walker_walk"
    variant: str = "saac-msd"
    seeds: int = 1  # number of seeds trained side by side in one vmapped program
    seed: int = 0  # seed k of the run uses PRNG seed `seed + k`
    env_overrides: tuple[tuple[str, Any], ...] = ()  # passed to envs.make(task, **overrides)

    # How much and how fast (counts are env steps per seed).
    total_steps: int = 1_000_000
    num_envs: int = 1  # envs per seed
    updates_per_step: float = 1.0  # gradient updates per env step (per seed)
    batch_size: int = 256
    warmup_steps: int = 5_000  # uniform random actions, no updates, for this many env steps
    # (updates also wait until the buffer holds batch_size transitions)
    replay_capacity: int = 1_000_000

    # Networks and optimisation.
    hidden: tuple[int, ...] = (256, 256)
    actor_lr: float = 3e-4
    critic_lr: float = 3e-4
    alpha_lr: float = 3e-4
    gamma: float = 0.99
    tau: float = 0.005
    init_alpha: float = 1.0
    target_entropy: float | None = None  # None: -|A|

    # SAAC (adversary) and distributional critics; None picks the variant's default.
    beta_lr: float = 3e-4
    # beta multiplies an unbounded repulsion whose theta_old half cancels beta of alpha's
    # entropy weight (learner.py), so it starts well below init_alpha: 1.0 diverged on the
    # walker (H100 run) and 0.1 collapsed the entropy for a while (CPU); docs/benchmarks.md.
    init_beta: float = 0.01
    # A_bar; None: 1 nat per action dimension (|A|). Kept by a measured sweep
    # (docs/benchmarks.md): above the KL the game reaches, beta grows without bound.
    target_kl: float | None = None
    msd_lambda: float = -1.0
    cvar_lambda: float = 0.25
    n_quantiles: int = 25
    n_critics: int | None = None
    drop_per_critic: int | None = None

    # Evaluation, logging, checkpoints (env steps per seed).
    eval_interval: int = 10_000
    eval_episodes: int = 10
    log_interval: int = 1_000
    checkpoint_interval: int = 100_000
    eval_obs_steps: tuple[int, ...] = ()  # at these evaluations also save visited observations
    run_dir: str | None = None  # None: runs/<task>-<variant>-<seed>-<time>
    log_backends: tuple[str, ...] = LOG_BACKENDS
    progress: bool = True
    devices: int | None = None  # shard seeds over this many devices, all hosts' (None: 1)

    def __post_init__(self):
        # Normalise the types that come from a CLI or JSON before checking them.
        object.__setattr__(self, "variant", variants_lib.canonical(self.variant))
        object.__setattr__(self, "hidden", tuple(int(h) for h in self.hidden))
        object.__setattr__(self, "log_backends", tuple(self.log_backends))
        object.__setattr__(self, "eval_obs_steps", tuple(int(x) for x in self.eval_obs_steps))
        overrides = self.env_overrides
        if isinstance(overrides, Mapping):
            overrides = tuple(sorted(overrides.items()))
        object.__setattr__(
            self, "env_overrides",
            tuple((str(k), tuple(v) if isinstance(v, list) else v) for k, v in overrides))
        self._validate()

    # ------------------------------------------------------------------ validation
    def _validate(self) -> None:
        ints = ("seeds", "total_steps", "num_envs", "batch_size", "replay_capacity",
                "eval_episodes", "eval_interval", "log_interval", "checkpoint_interval",
                "n_quantiles")
        for f in ints:
            v = getattr(self, f)
            if not isinstance(v, int) or isinstance(v, bool) or v < 1:
                _fail(f, v, "it must be a positive integer")
        if not isinstance(self.seed, int) or self.seed < 0:
            _fail("seed", self.seed, "it must be a non-negative integer")
        if not isinstance(self.warmup_steps, int) or self.warmup_steps < 0:
            _fail("warmup_steps", self.warmup_steps, "it must be a non-negative integer")
        if not self.hidden or any(h < 1 for h in self.hidden):
            _fail("hidden", self.hidden, "give one or more positive layer widths, e.g. (256, 256)")
        for f in ("actor_lr", "critic_lr", "alpha_lr", "beta_lr"):
            v = getattr(self, f)
            if not (isinstance(v, (int, float)) and 0 < v < 1):
                _fail(f, v, "a learning rate must lie in (0, 1), e.g. 3e-4")
        if not 0 <= self.gamma < 1:
            _fail("gamma", self.gamma, "the discount must lie in [0, 1), e.g. 0.99")
        if not 0 < self.tau <= 1:
            _fail("tau", self.tau, "the Polyak rate must lie in (0, 1], e.g. 0.005")
        if not self.init_alpha > 0:
            _fail("init_alpha", self.init_alpha, "the temperature must be > 0")
        if not self.init_beta > 0:
            _fail("init_beta", self.init_beta, "the adversary temperature must be > 0")
        if self.target_kl is not None and not self.target_kl > 0:
            _fail("target_kl", self.target_kl, "the target KL must be > 0 (or None for |A|)")
        if not self.msd_lambda < 0:
            _fail("msd_lambda", self.msd_lambda, "MSD needs lambda < 0 (the paper uses -1)")
        if not 0 < self.cvar_lambda < 1:
            _fail("cvar_lambda", self.cvar_lambda, "the CVaR level must lie in (0, 1), e.g. 0.25")
        k = self.updates_per_step * self.num_envs
        if not (self.updates_per_step > 0 and abs(k - round(k)) < 1e-9 and round(k) >= 1):
            _fail("updates_per_step", self.updates_per_step,
                  f"updates_per_step x num_envs ({k:g}) must be a positive whole number of "
                  "gradient updates per iteration")
        n = self.num_envs
        for f in ("log_interval", "eval_interval", "checkpoint_interval", "total_steps"):
            if getattr(self, f) % n:
                _fail(f, getattr(self, f), f"it must be a multiple of num_envs={n}")
        for f in ("eval_interval", "checkpoint_interval", "total_steps"):
            if getattr(self, f) % self.log_interval:
                _fail(f, getattr(self, f),
                      f"it must be a multiple of log_interval={self.log_interval}")
        if self.warmup_steps % n:
            _fail("warmup_steps", self.warmup_steps, f"it must be a multiple of num_envs={n}")
        if self.replay_capacity < self.batch_size:
            _fail("replay_capacity", self.replay_capacity,
                  f"it must hold at least one batch (batch_size={self.batch_size})")
        if self.replay_capacity < self.num_envs:
            _fail("replay_capacity", self.replay_capacity,
                  f"it must hold one iteration's transitions (num_envs={n})")
        odd = [x for x in self.eval_obs_steps
               if x < 0 or (x % self.eval_interval and x != self.total_steps and x != 0)]
        if odd:
            _fail("eval_obs_steps", self.eval_obs_steps,
                  f"{odd} are not evaluation steps: use 0, multiples of eval_interval="
                  f"{self.eval_interval} or total_steps")
        bad = [b for b in self.log_backends if b not in LOG_BACKENDS]
        if bad:
            _fail("log_backends", self.log_backends, f"choose from {LOG_BACKENDS}")
        spec = variants_lib.spec(self.variant)
        if self.n_critics is not None and self.n_critics < 1:
            _fail("n_critics", self.n_critics, "use at least one critic (or None for the default)")
        if spec.critic == "twin" and self.n_critics not in (None, 2):
            _fail("n_critics", self.n_critics,
                  f"variant {self.variant} uses twin critics; leave n_critics=None")
        if self.drop_per_critic is not None:
            if spec.critic != "quantile":
                _fail("drop_per_critic", self.drop_per_critic,
                      f"variant {self.variant} has no quantile critic; leave it None")
            if not 0 <= self.drop_per_critic < self.n_quantiles:
                _fail("drop_per_critic", self.drop_per_critic,
                      f"it must lie in [0, n_quantiles={self.n_quantiles})")
        if spec.risk == "cvar" and math.floor(self.cvar_lambda * self.n_quantiles *
                                              self.critics) < 1:
            _fail("cvar_lambda", self.cvar_lambda, "the CVaR level keeps no atom; raise it")
        if self.devices is not None and (not isinstance(self.devices, int) or self.devices < 1):
            _fail("devices", self.devices, "give a positive number of devices (or None)")

    # ------------------------------------------------------------------ derived
    @property
    def spec(self) -> variants_lib.VariantSpec:
        return variants_lib.spec(self.variant)

    @property
    def critics(self) -> int:
        return self.n_critics if self.n_critics is not None else self.spec.n_critics

    @property
    def drop(self) -> int:
        return self.drop_per_critic if self.drop_per_critic is not None else \
            self.spec.drop_per_critic

    @property
    def updates_per_iteration(self) -> int:
        return int(round(self.updates_per_step * self.num_envs))

    @property
    def iterations(self) -> int:
        return self.total_steps // self.num_envs

    def replace(self, **changes) -> "Config":
        return dataclasses.replace(self, **changes)

    # ------------------------------------------------------------------ (de)serialise
    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["env_overrides"] = {k: v for k, v in self.env_overrides}
        return d

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2, sort_keys=True)

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Config":
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - names)
        if unknown:
            raise ValueError(f"unknown Config fields {unknown}: valid fields are {sorted(names)}")
        d = dict(d)
        for f in ("hidden", "log_backends", "eval_obs_steps"):
            if f in d and d[f] is not None:
                d[f] = tuple(d[f])
        return cls(**d)

    @classmethod
    def from_json(cls, text: str) -> "Config":
        return cls.from_dict(json.loads(text))
