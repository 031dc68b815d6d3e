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
    cvar = variants.spec("saac-cvar")
    assert cvar.risk == "cvar" and cvar.critic == "quantile"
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


def test_issue12_defaults_change_nothing():
    c = Config()
    assert (c.beta_rule, c.beta_max, c.adv_init, c.repulsion_clip, c.adv_alpha,
            c.critic_hidden) == ("paper", None, "independent", 7.25, "shared", None)
    assert c.critic_widths == c.hidden == (256, 256)
    for v in ("sac", "saac-cons", "saac-msd", "saac-cvar"):
        assert Config(variant=v).critic_widths == (256, 256)
    # TQC's own sizes: critics 3 x 512, the actor keeps hidden (2 x 256)
    for v in ("tqc", "tqc-cvar"):
        c = Config(variant=v)
        assert c.critic_widths == (512, 512, 512) and c.hidden == (256, 256)
    assert Config(variant="tqc", critic_hidden=[64, 64]).critic_widths == (64, 64)
    # saac-cvar's agent critic keeps all atoms; TQC's truncation is unchanged
    assert Config(variant="saac-cvar").drop == 0 and variants.spec("saac-cvar").drop_per_critic == 0
    assert (Config(variant="tqc").drop, Config(variant="tqc-cvar").drop) == (2, 4)
    assert Config(beta_rule="fixed", beta_max=0.01).beta_max == 0.01  # = init_beta: allowed
    assert Config(adv_alpha=0.2).adv_alpha == 0.2


@pytest.mark.parametrize("kw,words", [
    (dict(beta_rule="magic"), ["beta_rule", "'magic'", "paper", "fixed", "author"]),
    (dict(beta_max=0.0), ["beta_max", "> 0"]),
    (dict(beta_max=float("inf")), ["beta_max", "finite"]),
    (dict(beta_max=1e-3), ["beta_max", "init_beta=0.01", "raise beta_max"]),
    (dict(beta_rule="fixed", init_beta=0.5, beta_max=0.1), ["beta_max", "init_beta=0.5"]),
    (dict(adv_init="copy"), ["adv_init", "'copy'", "independent", "agent"]),
    (dict(repulsion_clip=0.0), ["repulsion_clip", "> 0", "7.25"]),
    (dict(repulsion_clip=True), ["repulsion_clip"]),
    (dict(adv_alpha="fixed"), ["adv_alpha", "'fixed'", "shared", "> 0"]),
    (dict(adv_alpha=-0.1), ["adv_alpha", "-0.1"]),
    (dict(critic_hidden=()), ["critic_hidden", "positive layer widths"]),
    (dict(critic_hidden=(0, 4)), ["critic_hidden"]),
])
def test_issue12_bad_fields_name_the_field_and_fix(kw, words):
    with pytest.raises(ValueError) as e:
        Config(**kw)
    for w in words:
        assert w in str(e.value)


def test_issue12_fields_round_trip_json():
    c = Config(variant="tqc", critic_hidden=(64, 32), beta_rule="author", beta_max=0.1,
               adv_init="agent", repulsion_clip=3.0, adv_alpha=0.05)
    back = Config.from_json(c.to_json())
    assert back == c and back.critic_hidden == (64, 32)
