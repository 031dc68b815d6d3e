"""Where the MuJoCo models come from, and the constants derived from them once.

Models are never copied into this repository. They are read at run time from one of, in
this order of precedence:

1. an explicit ``models_dir`` argument,
2. the directory named by the environment variable ``SAACJAX_MODELS_DIR``,
3. the installed ``dm_control`` package's XML files (``suite/walker.xml``, and
   ``suite/quadruped.xml`` edited as ``suite.quadruped.make_model`` does),
4. ``<repo>/.assets`` when it exists (the layout ``shared/tools/device-prep.sh`` writes).

A models directory holds ``walker.xml``, ``quadruped.xml`` (dm_control's
``quadruped.make_model(terrain=False, rangefinders=False, walls_and_ball=False)``) and
``common/{materials,skybox,visual}.xml``. dm_control itself is never imported (only its
files are read), so the package imports and runs on machines without it, and nothing probes
for a display.
"""
from __future__ import annotations

import importlib.util
import os
import pathlib

import mujoco
import numpy as np

MODELS_DIR_ENV = "SAACJAX_MODELS_DIR"
REPO_ASSETS = pathlib.Path(__file__).resolve().parent.parent / ".assets"
COMMON_FILES = ("materials.xml", "skybox.xml", "visual.xml")
MODEL_FILES = {"walker": "walker.xml", "quadruped": "quadruped.xml"}

# RWRL (like dm_control) sizes the quadruped floor as time_limit * speed = 20 s * speed.
QUADRUPED_TIME_LIMIT_S = 20.0


def _check_models_dir(path: pathlib.Path, domain: str, origin: str) -> None:
    missing = [n for n in (MODEL_FILES[domain],) + tuple(f"common/{c}" for c in COMMON_FILES)
               if not (path / n).is_file()]
    if not path.is_dir() or missing:
        what = "is not a directory" if not path.is_dir() else f"lacks {', '.join(missing)}"
        raise ValueError(
            f"models directory {str(path)!r} (from {origin}) {what}. It must hold walker.xml, "
            f"quadruped.xml and common/{{{','.join(COMMON_FILES)}}}; create it with "
            "shared/tools/device-prep.sh, or pass models_dir=None with dm-control installed.")


def resolve_models_dir(models_dir: str | os.PathLike | None) -> pathlib.Path | None:
    """Returns the models directory to read, or None to read from the installed dm_control.

    Raises ValueError when an explicit or environment-named directory is invalid, or when
    there is no source at all.
    """
    if models_dir is not None:
        return pathlib.Path(models_dir)
    env = os.environ.get(MODELS_DIR_ENV)
    if env:
        return pathlib.Path(env)
    if dm_control_suite_dir() is not None:
        return None
    if REPO_ASSETS.is_dir():
        return REPO_ASSETS
    raise ValueError(
        "no MuJoCo model source: dm_control is not importable, no models_dir was given, "
        f"${MODELS_DIR_ENV} is unset and {str(REPO_ASSETS)!r} does not exist. Fix: "
        "`pip install dm-control==1.0.52`, or pass models_dir=/path/to/assets, or set "
        f"{MODELS_DIR_ENV} (the layout shared/tools/device-prep.sh writes to .assets/).")


def dm_control_suite_dir() -> pathlib.Path | None:
    """The installed dm_control's ``suite/`` directory (its XML files), or None.

    Found without importing dm_control: ``import dm_control.suite`` loads every domain and
    dm_control's renderer, which probes GLFW and warns "The DISPLAY environment variable is
    missing" on a headless machine, and costs ~1 s. Only the XML files are needed here.
    """
    try:
        spec = importlib.util.find_spec("dm_control")
    except (ImportError, ValueError):
        return None
    for root in (spec.submodule_search_locations or ()) if spec else ():
        suite = pathlib.Path(root) / "suite"
        if (suite / "walker.xml").is_file() and (suite / "quadruped.xml").is_file():
            return suite
    return None


def dm_control_assets(suite: pathlib.Path) -> dict:
    """dm_control.suite.common.ASSETS: the shared XML files, keyed as the models include them."""
    return {f"./common/{c}": (suite / "common" / c).read_bytes() for c in COMMON_FILES}


def dm_control_quadruped_xml(suite: pathlib.Path, floor_size: float | None) -> bytes:
    """dm_control.suite.quadruped.make_model(floor_size, terrain=False, rangefinders=False,
    walls_and_ball=False), byte for byte (the same lxml edits; tests/test_envs_api.py checks)."""
    from lxml import etree  # pylint: disable=import-outside-toplevel  (a dm_control dependency)

    mjcf = etree.XML((suite / "quadruped.xml").read_bytes(),
                     etree.XMLParser(remove_blank_text=True))

    def find(tag, name):
        found = mjcf.find(f".//{tag}[@name={name!r}]")
        if found is None:
            raise ValueError(f"dm_control's quadruped.xml has no {tag} {name!r}")
        return found

    if floor_size is not None:
        mjcf.find(".//geom[@name='floor']").attrib["size"] = f"{floor_size} {floor_size} .5"
    for tag, name in [("geom", w) for w in ("wall_px", "wall_py", "wall_nx", "wall_ny")] + [
            ("body", "ball"), ("site", "target"), ("geom", "terrain")]:
        el = find(tag, name)
        el.getparent().remove(el)
    for rf in mjcf.findall(".//rangefinder"):
        rf.getparent().remove(rf)
    return etree.tostring(mjcf, pretty_print=True)


def _set_floor_size(model: mujoco.MjModel, floor_size: float) -> None:
    # Equivalent to dm_control's make_model(floor_size=...): it edits the same attribute.
    # For a plane the size only matters for rendering (collision treats planes as infinite).
    gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")
    model.geom_size[gid] = (floor_size, floor_size, 0.5)


def load_model(domain: str, move_speed: float,
               models_dir: str | os.PathLike | None = None) -> mujoco.MjModel:
    """Returns the compiled MuJoCo model for `domain` ('walker' or 'quadruped')."""
    source = resolve_models_dir(models_dir)
    if source is None:
        suite = dm_control_suite_dir()
        if domain == "walker":
            xml = (suite / "walker.xml").read_bytes()
        else:
            xml = dm_control_quadruped_xml(suite, QUADRUPED_TIME_LIMIT_S * move_speed)
        return mujoco.MjModel.from_xml_string(xml.decode(), dm_control_assets(suite))
    origin = "models_dir" if models_dir is not None else (
        f"${MODELS_DIR_ENV}" if os.environ.get(MODELS_DIR_ENV) else "auto-detected .assets")
    _check_models_dir(source, domain, origin)
    assets = {f"./common/{c}": (source / "common" / c).read_bytes() for c in COMMON_FILES}
    xml = (source / MODEL_FILES[domain]).read_text()
    try:
        model = mujoco.MjModel.from_xml_string(xml, assets)
    except ValueError as e:
        raise ValueError(f"models directory {str(source)!r}: {MODEL_FILES[domain]} does not "
                         f"compile ({e}); regenerate it with shared/tools/device-prep.sh.") from e
    if domain == "quadruped":
        _set_floor_size(model, QUADRUPED_TIME_LIMIT_S * move_speed)
    return model


def non_contacting_height(model: mujoco.MjModel, quat=(1.0, 0.0, 0.0, 0.0),
                          max_attempts: int = 10000) -> float:
    """RWRL's `_find_non_contacting_height` for the quadruped, run once with MuJoCo C.

    Starting embedded in the floor (z = 0), the root is raised in 1 cm steps (accumulated in
    float64 exactly as RWRL does) until the model has no contact. For yaw-only orientations
    the answer does not depend on the yaw (a rotation about the floor normal moves no point's
    height), so one call at yaw 0 serves every reset.
    """
    data = mujoco.MjData(model)
    z = 0.0
    for _ in range(max_attempts):
        mujoco.mj_resetData(model, data)
        data.qpos[:3] = (0.0, 0.0, z)
        data.qpos[3:7] = quat
        mujoco.mj_forward(model, data)
        if data.ncon == 0:
            return z
        z += 0.01
    raise RuntimeError("no non-contacting height found")  # unreachable for these models


def joint_ids_of_type(model: mujoco.MjModel, jtype: int) -> np.ndarray:
    return np.nonzero(np.asarray(model.jnt_type) == int(jtype))[0]
