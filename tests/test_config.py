"""Config validation: each bad field is named, with the fix, at construction."""
import json

import pytest

from saacjax import Config
from saacjax import variants


def test_defaults_are_the_paper_protocol():
    c = Config()
    assert (c.total_steps, c.batch_size, c.hidden, c.actor_lr, c.critic_lr) == (
        1_000_000, 256, (256, 256), 3e-4, 3e-4)
    assert (c.replay_capacity, c.gamma, c.tau, c.updates_per_step, c.num_envs) == (
        1_000_000, 0.99, 0.005, 1.0, 1)
    assert c.target_entropy is None  # -|A| at build time
    assert c.variant == "saac-msd"


@pytest.mark.parametrize("alias,full", [("cons", "saac-cons"), ("msd", "saac-msd"),
                                        ("cvar", "saac-cvar"), ("SAC", "sac"),
                                        ("tqc-cvar", "tqc-cvar")])
def test_variant_aliases(alias, full):
    assert Config(variant=alias).variant == full


@pytest.mark.parametrize("field,value,words", [
    ("variant", "ppo", ["variant", "sac", "saac-msd", "tqc-cvar"]),
    ("seeds", 0, ["seeds", "positive integer"]),
    ("batch_size", -1, ["batch_size"]),
    ("gamma", 1.0, ["gamma", "[0, 1)"]),
    ("tau", 0.0, ["tau"]),
    ("actor_lr", 2.0, ["actor_lr", "learning rate"]),
    ("hidden", (), ["hidden"]),
    ("msd_lambda", 1.0, ["msd_lambda", "lambda < 0"]),
    ("cvar_lambda", 1.5, ["cvar_lambda"]),
    ("target_kl", -1.0, ["target_kl"]),
    ("log_backends", ("wandb",), ["log_backends", "jsonl"]),
    ("replay_capacity", 10, ["replay_capacity", "batch"]),
    ("eval_interval", 1500, ["eval_interval", "log_interval"]),
])
def test_bad_fields_name_the_field_and_fix(field, value, words):
    with pytest.raises(ValueError) as e:
        Config(**{field: value})
    for w in words:
        assert w in str(e.value)


def test_impossible_combinations():
    with pytest.raises(ValueError, match="updates_per_step x num_envs"):
        Config(num_envs=4, updates_per_step=0.1)
    with pytest.raises(ValueError, match="multiple of num_envs"):
        Config(num_envs=3)
    with pytest.raises(ValueError, match="twin critics"):
        Config(variant="sac", n_critics=5)
    with pytest.raises(ValueError, match="no quantile critic"):
        Config(variant="saac-msd", drop_per_critic=2)
    with pytest.raises(ValueError, match="n_quantiles"):
        Config(variant="tqc", drop_per_critic=25)


def test_variant_specs_follow_the_paper():
    assert variants.spec("tqc").n_critics == 5 and variants.spec("tqc").drop_per_critic == 2
    assert variants.spec("tqc-cvar").drop_per_critic == 4  # 16 % of the 25 atoms per critic
    assert variants.spec("saac-cvar").risk == "cvar" and variants.spec("saac-cvar").critic == "quantile"
    assert variants.spec("sac").risk is None


def test_json_round_trip_and_unknown_fields():
    c = Config(task="quadruped_joint_walk", variant="cvar", seeds=3, hidden=(64, 64),
               env_overrides={"safety_coeff": 0.5})
    back = Config.from_json(c.to_json())
    assert back == c and back.env_overrides == (("safety_coeff", 0.5),)
    d = json.loads(c.to_json())
    d["learning_rate"] = 1e-3
    with pytest.raises(ValueError, match="unknown Config fields"):
        Config.from_dict(d)
