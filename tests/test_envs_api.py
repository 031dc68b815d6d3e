"""envs construction: names, overrides, bad input (ValueError naming the choices and the
fix), model sources (dm_control, models_dir, SAACJAX_MODELS_DIR, auto-detected .assets)."""
import os
import pathlib
import subprocess
import sys

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest
from mujoco import mjx

import envs
from envs import models

REPO = pathlib.Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("call,match", [
    (lambda: envs.make("walker_jump"), "valid: 'quadruped_force_walk'.*make_task"),
    (lambda: envs.make_task("cheetah", "run"), "valid: 'walker', 'quadruped'"),
    (lambda: envs.make_task("walker", "trot"), "'stand', 'walk', 'run'"),
    (lambda: envs.make_task("quadruped", "stand"), "'walk', 'run'"),
    (lambda: envs.make_task("walker", "walk", constraints=("foo",)), "joint_angle_constraint"),
    (lambda: envs.make_task("quadruped", "walk", constraints=("dangerous_fall_constraint",)),
     "foot_force_constraint"),
    (lambda: envs.make_task("walker", "walk", constraints=("joint_velocity",
                                                           "joint_velocity_constraint")), "twice"),
    (lambda: envs.make_task("walker", "walk", safety_coeff=-0.1), r"\[0, 1\]"),
    (lambda: envs.make_task("walker", "walk", safety_coeff=1.01), r"\[0, 1\]"),
    (lambda: envs.make_task("walker", "walk", safety_coeff=float("nan")), r"\[0, 1\]"),
    (lambda: envs.make_task("walker", "walk", safety_coeff="0.5"), r"\[0, 1\]"),
    (lambda: envs.make_task("walker", "walk", count_coeffs=(1.5,)), r"count_coeffs.*\[0, 1\]"),
    (lambda: envs.make_task("walker", "walk", count_coeffs=1.0), r"count_coeffs.*list"),
    (lambda: envs.make_task("walker", "walk", count_coeffs=(True,)), r"count_coeffs"),
    (lambda: envs.make_task("walker", "walk", count_coeffs=(1.0, 1)), r"repeats a value"),
    (lambda: envs.make_task("walker", "walk", cost_mode="max"), "'fraction', 'any', 'all'"),
    (lambda: envs.make_task("walker", "walk", joint_angle_semantics="loose"), "'rwrl', 'strict'"),
    (lambda: envs.make_task("walker", "walk", observe_constraints="yes"), "True or False"),
    (lambda: envs.make_task("walker", "walk", solver_iterations=0), "positive int"),
    (lambda: envs.make_task("quadruped", "walk", contact_pairs="some"), "'all', 'feet_floor'"),
    (lambda: envs.make_task("walker", "walk", contact_pairs="feet_floor"), "quadruped only"),
    (lambda: envs.make("walker_walk", safty_coeff=0.5), "'safety_coeff'.*'models_dir'"),
    (lambda: envs.make("walker_walk", domain="quadruped"), "unknown override.*another name"),
])
def test_bad_input_raises_value_error(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_constraint_selection_normalised():
    env = envs.make_task("walker", "walk", constraints=("torso_upright", "joint_angle_constraint"))
    assert env.constraint_names == ("joint_angle_constraint", "torso_upright_constraint")
    env = envs.make("quadruped_walk", constraints=("action_roc_constraint",), safety_coeff=0.0)
    assert env.constraint_names == ("action_roc_constraint",) and env.safety_coeff == 0.0
    assert envs.make("quadruped_run").limits["joint_velocity"] == pytest.approx(0.4)
    assert envs.make("quadruped_walk").limits["joint_velocity"] == pytest.approx(20.0)


def test_wrong_action_and_state_shapes():
    env = envs.make("walker_walk")
    state = jax.eval_shape(env.reset, jax.random.PRNGKey(0))  # traces, compiles nothing
    for bad in (jnp.zeros(5), jnp.zeros((2, 6)), jnp.zeros(())):
        with pytest.raises(ValueError, match=r"action must have shape \(6,\).*vmap"):
            jax.eval_shape(env.step, state, bad)
    with pytest.raises(ValueError, match=r"qpos must have shape \(9,\)"):
        env.reset_to(jnp.zeros(8), jnp.zeros(9))
    with pytest.raises(ValueError, match=r"act must have shape \(0,\)"):
        env.reset_to(jnp.zeros(9), jnp.zeros(9), jnp.zeros(3))


# ------------------------------------------------------------------ model sources
def _write_models_dir(path: pathlib.Path, quadruped_floor=10):
    """What shared/tools/device-prep.sh writes, from the installed dm_control."""
    from dm_control.suite import common, quadruped, walker  # pylint: disable=import-outside-toplevel
    (path / "common").mkdir(parents=True)
    xml, _ = walker.get_model_and_assets()
    (path / "walker.xml").write_bytes(xml if isinstance(xml, bytes) else xml.encode())
    (path / "quadruped.xml").write_bytes(quadruped.make_model(
        floor_size=quadruped_floor, terrain=False, rangefinders=False, walls_and_ball=False))
    for key, data in common.ASSETS.items():
        (path / key).write_bytes(data)
    return path


def _assert_same_model(a: mujoco.MjModel, b: mujoco.MjModel):
    for f in ("nq", "nv", "nu", "na", "nbody", "ngeom", "nsensor", "njnt", "ntendon", "neq"):
        assert getattr(a, f) == getattr(b, f), f
    for f in ("body_mass", "body_pos", "body_quat", "body_inertia", "geom_size", "geom_type",
              "geom_pos", "geom_friction", "geom_contype", "geom_conaffinity", "geom_solref",
              "geom_solimp", "jnt_range", "jnt_type", "dof_damping", "dof_armature",
              "actuator_gainprm", "actuator_biasprm", "actuator_ctrlrange", "actuator_dynprm",
              "sensor_type", "sensor_adr", "qpos0", "tendon_stiffness", "eq_solref"):
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f), err_msg=f)
    assert a.opt.timestep == b.opt.timestep and a.opt.iterations == b.opt.iterations


@pytest.fixture(scope="module")
def models_dir(tmp_path_factory):
    pytest.importorskip("dm_control.suite")
    return _write_models_dir(tmp_path_factory.mktemp("assets"))


@pytest.mark.parametrize("domain,speed", [("walker", 1.0), ("quadruped", 0.5), ("quadruped", 5.0)])
def test_models_dir_gives_dm_control_model(models_dir, domain, speed):
    _assert_same_model(models.load_model(domain, speed, models_dir),
                       models.load_model(domain, speed))
    if (REPO / ".assets" / "walker.xml").is_file():
        _assert_same_model(
            models.load_model(domain, speed, REPO / ".assets"), models.load_model(domain, speed)
        )


def test_quadruped_run_floor_size(models_dir):
    m = models.load_model("quadruped", 5.0, models_dir)
    np.testing.assert_array_equal(m.geom_size[m.geom("floor").id], [100, 100, 0.5])


def test_env_var_models_dir(models_dir, monkeypatch):
    monkeypatch.setenv(models.MODELS_DIR_ENV, str(models_dir))
    assert models.resolve_models_dir(None) == models_dir
    monkeypatch.setenv(models.MODELS_DIR_ENV, str(models_dir / "nope"))
    with pytest.raises(ValueError, match="SAACJAX_MODELS_DIR.*not a directory"):
        envs.make("walker_walk")


def test_invalid_models_dir(tmp_path):
    with pytest.raises(ValueError, match="not a directory.*device-prep"):
        envs.make("walker_walk", models_dir=tmp_path / "missing")
    (tmp_path / "walker.xml").write_text("<mujoco/>")
    with pytest.raises(ValueError, match="lacks common/materials.xml"):
        envs.make("walker_walk", models_dir=tmp_path)
    (tmp_path / "common").mkdir()
    for c in models.COMMON_FILES:
        (tmp_path / "common" / c).write_text("<mujoco/>")
    (tmp_path / "walker.xml").write_text("<mujoco><worldbody><body></mujoco>")
    with pytest.raises(ValueError, match="does not compile"):
        envs.make("walker_walk", models_dir=tmp_path)


def test_no_dm_control_no_assets(monkeypatch, tmp_path):
    monkeypatch.delenv(models.MODELS_DIR_ENV, raising=False)
    monkeypatch.setitem(sys.modules, "dm_control", None)  # makes `import dm_control...` fail
    monkeypatch.setitem(sys.modules, "dm_control.suite", None)
    monkeypatch.setattr(models, "REPO_ASSETS", tmp_path / "absent")
    with pytest.raises(ValueError, match="pip install dm-control.*SAACJAX_MODELS_DIR"):
        envs.make("walker_walk")


def test_no_dm_control_uses_repo_assets(monkeypatch, models_dir):
    monkeypatch.delenv(models.MODELS_DIR_ENV, raising=False)
    monkeypatch.setitem(sys.modules, "dm_control", None)
    monkeypatch.setitem(sys.modules, "dm_control.suite", None)
    monkeypatch.setattr(models, "REPO_ASSETS", models_dir)
    assert models.resolve_models_dir(None) == models_dir
    assert envs.make("quadruped_joint_walk").observation_size == 80


def test_imports_and_builds_without_dm_control(models_dir):
    """The GPU machine has no dm_control: importing envs must not import it."""
    code = (
        "import sys; sys.modules['dm_control'] = None\n"
        "import envs\n"
        f"e = envs.make('quadruped_joint_walk', models_dir={str(models_dir)!r})\n"
        "print(e.observation_size, e.task_logic.rwrl_height)\n"
    )
    r = subprocess.run(
        [sys.executable, "-c", code],
        cwd=REPO,
        capture_output=True,
        text=True,
        env={**os.environ, "JAX_PLATFORMS": "cpu"},
        timeout=120,
        check=False,
    )
    assert r.returncode == 0, r.stderr[-2000:]
    size, height = r.stdout.strip().splitlines()[-1].split()
    assert size == "80" and abs(float(height) - 0.52) < 1e-9



def test_dm_control_models_read_without_importing_dm_control():
    """The XML read from dm_control's files is dm_control's own, byte for byte."""
    suite_mod = pytest.importorskip("dm_control.suite")
    suite = models.dm_control_suite_dir()
    assert suite is not None
    for floor in (None, 10.0, 100.0):
        assert models.dm_control_quadruped_xml(suite, floor) == suite_mod.quadruped.make_model(
            floor_size=floor, terrain=False, rangefinders=False, walls_and_ball=False)
    xml, assets = suite_mod.walker.get_model_and_assets()
    assert (suite / "walker.xml").read_bytes() == xml
    assert models.dm_control_assets(suite) == dict(assets)


def test_imports_are_quiet_and_real_output_still_shows():
    """No "Failed to import warp" (MJX without Warp) and no GLFW DISPLAY warning (dm_control's
    renderer) from importing envs, loading both models and importing MJX; a real warning and
    any other line MJX's warp module prints still show."""
    from envs import _quiet

    code = ("import warnings, envs\n"
            "from envs import models\n"
            "models.load_model('walker', 1.0); models.load_model('quadruped', 0.5)\n"
            "from mujoco import mjx\n"
            "import envs.registry\n"
            "warnings.warn('a real warning')\n"
            "print('done')\n")
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "MUJOCO_GL")}
    r = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True,
                       env={**env, "JAX_PLATFORMS": "cpu"}, timeout=120, check=False)
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout == "done\n"
    assert "warp" not in r.stderr and "GLFW" not in r.stderr and "DISPLAY" not in r.stderr
    assert "UserWarning: a real warning" in r.stderr
    noisy = "Failed to import warp: No module named 'warp'\nother line\n" \
            "Failed to import mujoco_warp: No module named 'warp'\n" \
            "Failed to import warp: some RuntimeError\n"
    assert _quiet.filter_noise(noisy) == "other line\nFailed to import warp: some RuntimeError\n"


# ------------------------------------------------------------------ speed options
def test_feet_floor_option_prunes_pairs():
    full = envs.make("quadruped_joint_walk")
    fast = envs.make(
        "quadruped_joint_walk", contact_pairs="feet_floor", solver_iterations=4, ls_iterations=8
    )
    assert fast.mj_model.opt.iterations == 4 and fast.mj_model.opt.ls_iterations == 8
    assert full.mj_model.opt.iterations == 100  # the default stays dm_control's

    def n_pairs(env):  # contact slots MJX allocates = candidate pairs after filtering
        data = jax.eval_shape(lambda: mjx.make_data(env.mjx_model))
        return data._impl.contact.dist.shape[0]  # pylint: disable=protected-access

    assert n_pairs(fast) == 4 < n_pairs(full)


def test_count_coeffs_flags_at_other_bounds_for_counting_only():
    """The paper's walker counts violations at c = 1 too (info['constraints_at']): a joint at
    50 rad/s violates the paper's 65 x 0.7 = 45.5 rad/s bound but not RWRL's default 65, and
    one at 70 violates both; the observation, cost and info['constraints'] are those of an env
    without count_coeffs."""
    walker = envs.make("walker_walk")
    assert walker.count_coeffs == (1.0,) and walker.safety_coeff == 0.7
    plain = envs.make("walker_walk", count_coeffs=())
    qpos = jnp.asarray(walker.mj_model.qpos0, jnp.float32)
    speeds = jnp.array([0.0, 50.0, 70.0])
    qvel = jnp.zeros((3, walker.mj_model.nv)).at[:, 4].set(speeds)  # right knee, qvel[3:]
    a = jax.jit(jax.vmap(walker.reset_to, (None, 0)))(qpos, qvel)
    b = jax.jit(jax.vmap(plain.reset_to, (None, 0)))(qpos, qvel)
    assert walker.constraint_names[1] == "joint_velocity_constraint"
    np.testing.assert_array_equal(np.asarray(a.info["constraints"]),
                                  [[True, True], [True, False], [True, False]])
    np.testing.assert_array_equal(np.asarray(a.info["constraints_at"]),
                                  [[[True, True]], [[True, True]], [[True, False]]])
    assert "constraints_at" not in b.info
    for k in ("constraints", "cost"):
        np.testing.assert_array_equal(np.asarray(a.info[k]), np.asarray(b.info[k]))
    np.testing.assert_array_equal(np.asarray(a.obs), np.asarray(b.obs))
    s = jax.jit(jax.vmap(walker.step))(a, jnp.zeros((3, walker.action_size)))
    assert s.info["constraints_at"].shape == (3, 1, 2)


def test_preset_setting_is_override_then_preset_then_make_task_default():
    """presets.setting, which the report and tools use to read a run's safety_coeff from its
    config: the override, else the preset's (walker_walk: the paper's 0.7), else
    make_task's default (RWRL's c = 1)."""
    from envs import presets
    assert presets.setting("walker_walk", {"safety_coeff": 0.5}, "safety_coeff") == 0.5
    assert presets.setting("walker_walk", [("safety_coeff", 0.3)], "safety_coeff") == 0.3
    assert presets.setting("walker_walk", None, "safety_coeff") == 0.7
    assert presets.setting("walker_walk", {}, "count_coeffs") == (1.0,)
    assert presets.setting("walker_run", {}, "safety_coeff") == 1.0
    assert presets.setting("no_such_task", None, "cost_mode") == "fraction"
