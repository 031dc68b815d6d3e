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

from envs import presets as env_presets  # task names without importing JAX or MJX
from saacjax import variants as variants_lib

LOG_BACKENDS = ("jsonl", "csv", "tensorboard")
EVAL_MODES = ("auto", "chunk", "host")
BETA_RULES = ("paper", "fixed", "author")
ADV_INITS = ("independent", "agent")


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
    hidden: tuple[int, ...] = (256, 256)  # the actor's widths, and the critics' by default
    # The agent critics' (and Cons' cost critic's) widths; None: the variant's default
    # (TQC, TQC-CVaR: 3 x 512 as in the TQC authors' code), else `hidden`.
    critic_hidden: tuple[int, ...] | None = None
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
    # How beta is set (README "Variants", issue 12): "paper" learns it on
    # J = log beta (KL - A_bar); "fixed" keeps beta = init_beta; "author" is the first author's
    # public code (repulsion only lowers alpha by beta, beta matches the two entropies).
    beta_rule: str = "paper"
    beta_max: float | None = None  # clip log beta at log(beta_max) after each beta step
    adv_init: str = "independent"  # "agent": omega starts as a copy of theta (KL 0 at start)
    # |u| bound of the pre-tanh action at which the two densities are compared in the
    # repulsion and the KL estimate (networks.U_MAX = 7.25: |a| within 1e-6 of 1).
    repulsion_clip: float = 7.25
    # The adversary's entropy temperature: "shared" (the agent's alpha) or a fixed float > 0.
    adv_alpha: str | float = "shared"

    # Evaluation, logging, checkpoints (env steps per seed).
    eval_interval: int = 10_000
    eval_episodes: int = 10
    log_interval: int = 1_000
    checkpoint_interval: int = 100_000
    eval_obs_steps: tuple[int, ...] = ()  # at these evaluations also save visited observations
    # Where evaluation episodes run. "chunk": inside the training chunk, in the same batched
    # physics step as the training envs, with a snapshot of the policy taken at the evaluation
    # step (its row is written when the episodes end, episode_length iterations later).
    # "host": between chunks, episode_length sequential physics steps of their own. "auto":
    # chunk on one accelerator; host on a CPU (where a physics step costs in proportion to
    # its batch, so nothing is gained) and when sharded. eval_obs_steps run in the chunk too
    # when they are at least episode_length x num_envs env steps apart, else on host.
    eval_mode: str = "auto"
    run_dir: str | None = None  # None: runs/<task>-<variant>-<seed>-<time>
    log_backends: tuple[str, ...] = LOG_BACKENDS
    progress: bool = True
    devices: int | None = None  # shard seeds over this many devices, all hosts' (None: 1)

    def __post_init__(self):
        self._check_types()
        # Normalise the types that come from a CLI or JSON before checking them.
        object.__setattr__(self, "variant", variants_lib.canonical(self.variant))
        object.__setattr__(self, "hidden", tuple(int(h) for h in self.hidden))
        if self.critic_hidden is not None:
            object.__setattr__(self, "critic_hidden", tuple(int(h) for h in self.critic_hidden))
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
    def _check_types(self) -> None:
        """A value of the wrong kind (e.g. ``--set target_kl=abc`` or ``--set hidden=32``)
        fails naming the field and the form it takes, before anything compares it."""
        for f in dataclasses.fields(self):
            v, kind = getattr(self, f.name), str(f.type).replace(" ", "")
            optional = kind.endswith("|None")
            kind = kind.removesuffix("|None")
            if v is None and optional:
                continue
            number = isinstance(v, (int, float)) and not isinstance(v, bool)
            if kind in ("float", "int") and not number:
                example = f.default if f.default is not None else (1.0 if kind == "float" else 1)
                _fail(f.name, v, f"it must be {'a number' if kind == 'float' else 'an integer'}"
                      f"{' or None (the default)' if optional else ''}, e.g. "
                      f"--set {f.name}={example!r}")
            elif kind == "bool" and not isinstance(v, bool):
                _fail(f.name, v, "it must be True or False")
            elif kind == "tuple[int,...]" and (
                    not isinstance(v, (tuple, list))
                    or not all(isinstance(x, (int, float)) and not isinstance(x, bool)
                               for x in v)):
                example = f.default or ((0, 10_000) if f.name == "eval_obs_steps" else (256, 256))
                _fail(f.name, v, f"it must be a tuple of integers, e.g. {example!r}; on the "
                      f"command line --set {f.name}={','.join(map(str, example))} (one entry: "
                      f"{f.name}={example[0]},)")

    def _validate(self) -> None:
        try:  # names only: no model is loaded here (envs.make checks the values)
            env_presets.check(self.task, [k for k, _ in self.env_overrides])
        except ValueError as e:
            bad = "task" if self.task not in env_presets.PRESETS else "env_overrides"
            _fail(bad, getattr(self, bad), str(e))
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
        if self.critic_hidden is not None and (not self.critic_hidden or
                                               any(h < 1 for h in self.critic_hidden)):
            _fail("critic_hidden", self.critic_hidden,
                  "give one or more positive layer widths, e.g. (512, 512, 512), or None for "
                  "the variant's default")
        if self.beta_rule not in BETA_RULES:
            _fail("beta_rule", self.beta_rule, f"choose one of {', '.join(BETA_RULES)}")
        if self.beta_max is not None:
            if (isinstance(self.beta_max, bool) or not isinstance(self.beta_max, (int, float))
                    or not 0 < self.beta_max < math.inf):
                _fail("beta_max", self.beta_max, "the bound on beta must be a finite number > 0 "
                      "(or None for no bound)")
            if self.init_beta > self.beta_max:
                _fail("beta_max", self.beta_max,
                      f"it lies below init_beta={self.init_beta!r}: raise beta_max or lower "
                      "init_beta to at most beta_max")
        if self.adv_init not in ADV_INITS:
            _fail("adv_init", self.adv_init, f"choose one of {', '.join(ADV_INITS)}")
        if (isinstance(self.repulsion_clip, bool) or
                not isinstance(self.repulsion_clip, (int, float)) or
                not 0 < self.repulsion_clip < math.inf):
            _fail("repulsion_clip", self.repulsion_clip,
                  "the |u| bound must be a finite number > 0, e.g. 7.25 (the default) or 3.0")
        if self.adv_alpha != "shared" and (
                isinstance(self.adv_alpha, (bool, str)) or
                not isinstance(self.adv_alpha, (int, float)) or
                not 0 < self.adv_alpha < math.inf):
            _fail("adv_alpha", self.adv_alpha,
                  "use \"shared\" (the agent's alpha) or a fixed temperature > 0, e.g. 0.1")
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
        if self.warmup_steps > self.total_steps:
            _fail("warmup_steps", self.warmup_steps,
                  f"it exceeds total_steps={self.total_steps}, so the run would never make an "
                  f"update; lower it (e.g. --set warmup_steps={self.total_steps // 10 // n * n})"
                  " or train for longer")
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
        if self.eval_mode not in EVAL_MODES:
            _fail("eval_mode", self.eval_mode, f"choose from {EVAL_MODES}")
        if self.eval_mode == "chunk" and (self.devices or 1) > 1:
            _fail("eval_mode", self.eval_mode,
                  f"in-chunk evaluation runs on one device, and devices={self.devices}: use "
                  f"eval_mode='auto' or 'host'")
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
    def critic_widths(self) -> tuple[int, ...]:
        """The agent critics' layer widths: critic_hidden, else the variant's, else hidden."""
        if self.critic_hidden is not None:
            return self.critic_hidden
        return self.spec.critic_hidden if self.spec.critic_hidden is not None else self.hidden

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
        for f in ("hidden", "critic_hidden", "log_backends", "eval_obs_steps"):
            if isinstance(d.get(f), list):  # JSON; anything else is checked in __post_init__
                d[f] = tuple(d[f])
        return cls(**d)

    @classmethod
    def from_json(cls, text: str) -> "Config":
        return cls.from_dict(json.loads(text))
