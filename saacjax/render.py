"""Video of one evaluation episode of a trained run.

    python -m saacjax render RUN_DIR --out walker.mp4 [--seed K] [--step N]
    python -m saacjax.render RUN_DIR --out walker.mp4        (the same, without the CLI)

Restores the run's newest good checkpoint (or ``--step N``), rolls out the deterministic
policy of seed index K (0..seeds-1) for one full episode, and renders every state of the
episode (the reset state, then one frame per control step) with ``mujoco.Renderer`` on the
env's MuJoCo model. The episode is exactly evaluation episode 0 of that seed at that
checkpoint (same reset key, same policy), so its return equals the logged evaluation when
eval_episodes is 1. Frames on which a selected constraint is violated get a red border and
the violated constraint names.

Output by file suffix: .mp4 through ffmpeg (the one bundled with the ``imageio-ffmpeg``
package, else an ``ffmpeg`` on PATH); .gif with Pillow. An .mp4 request without any ffmpeg
falls back to a .gif next to it, with a warning.

Headless OpenGL: MuJoCo picks its GL backend from MUJOCO_GL when it is first imported. When
MUJOCO_GL is unset this module sets it before importing mujoco: 'egl' where libEGL exists
(GPU drivers; Mesa's EGL also renders on a CPU), else 'osmesa' where libOSMesa exists (apt
package libosmesa6), else MuJoCo's default (glfw, needs a display).
"""
from __future__ import annotations

import argparse
import ctypes.util
import json
import os
import pathlib
import shutil
import subprocess
import sys
from typing import Iterable

import numpy as np

PREFERRED_CAMERAS = ("side", "x")  # walker's tracking side view, quadruped's tracking view
BORDER = 6  # px of red border on frames with a violated constraint


def choose_gl_backend(environ=os.environ, find_library=ctypes.util.find_library) -> str:
    """The MUJOCO_GL value to use: the caller's if set, else egl / osmesa / '' (default)."""
    if environ.get("MUJOCO_GL"):
        return environ["MUJOCO_GL"]
    if find_library("EGL"):
        return "egl"
    if find_library("OSMesa"):
        return "osmesa"
    return ""


def _setup_gl() -> str:
    backend = choose_gl_backend()
    if "mujoco" not in sys.modules and backend:
        os.environ["MUJOCO_GL"] = backend
        if backend == "egl":
            os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
        elif backend == "osmesa":
            os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
    return os.environ.get("MUJOCO_GL", "")


def gl_error_message(e: BaseException) -> str:
    return (f"no OpenGL context for rendering (MUJOCO_GL={os.environ.get('MUJOCO_GL', '')!r}"
            f", {type(e).__name__}: {e}). Set MUJOCO_GL=egl (GPU drivers or Mesa's EGL) or "
            f"MUJOCO_GL=osmesa (apt-get install libosmesa6) before mujoco is first imported, "
            f"e.g. run `python -m saacjax render` in its own process")


def check_gl(width: int = 64, height: int = 64) -> None:
    """RuntimeError naming the fix unless an OpenGL context can be made (checked before the
    run is loaded and rolled out, so a machine without GL fails in a second, not minutes)."""
    import warnings

    import mujoco
    model = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><geom size=".1"/></worldbody></mujoco>')
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # GLFW reports "no DISPLAY" as a warning only
            with mujoco.Renderer(model, height=min(height, 64), width=min(width, 64)) as r:
                r.update_scene(data)
                r.render()
    except Exception as e:  # noqa: BLE001 - GL errors come in many types
        raise RuntimeError(gl_error_message(e)) from e


# ---------------------------------------------------------------------- the episode
def rollout_episode(trainer, actor_params, key, steps: int | None = None) -> dict:
    """One deterministic episode of one seed (actor_params without a seed axis).

    Returns numpy arrays over the T+1 visited states (reset state first): qpos [T+1, nq],
    qvel [T+1, nv], act [T+1, na], constraints [T+1, K] (True = satisfied), and reward [T].
    ``steps``: stop after this many control steps (T = steps) instead of the whole episode;
    the loop runs only that far, in one compiled program for every length.
    """
    import jax
    import jax.numpy as jnp

    from saacjax import rollout

    env = trainer.env
    low, high = rollout.action_bounds(env)
    horizon = int(env.episode_length)
    n = horizon if steps is None else max(0, min(int(steps), horizon))

    def visited(s):
        d = s.pipeline_state
        return dict(qpos=d.qpos, qvel=d.qvel, act=d.act, constraints=s.info["constraints"])

    def run(params, key, n):
        s0 = env.reset(key)
        buf = jax.tree.map(lambda x: jnp.zeros((horizon + 1,) + x.shape, x.dtype).at[0].set(x),
                           visited(s0))
        buf["reward"] = jnp.zeros(horizon, jnp.float32)

        def body(t, carry):
            s, buf = carry
            a = trainer.learner.mode_action(params, s.obs[None])[0]
            nxt = env.step(s, rollout.to_env_action(a, low, high))
            buf = {k: buf[k].at[t + 1].set(v) for k, v in visited(nxt).items()} | {
                "reward": buf["reward"].at[t].set(nxt.reward)}
            return nxt, buf

        return jax.lax.fori_loop(0, n, body, (s0, buf))[1]

    out = jax.device_get(jax.jit(run)(actor_params, key, jnp.int32(n)))
    ep = {k: np.asarray(v[: n + 1]) for k, v in out.items() if k != "reward"}
    ep["reward"] = np.asarray(out["reward"][:n])
    return ep


def episode_key(trainer, seed_index: int, env_steps: int):
    """The reset key of evaluation episode 0 of seed ``seed_index`` at ``env_steps``
    (as rollout.make_evaluate splits it)."""
    import jax
    keys = trainer.eval_keys(env_steps)
    return jax.random.split(keys[seed_index], trainer.cfg.eval_episodes)[0]


# ---------------------------------------------------------------------- frames
def camera_id(model, camera) -> int:
    """A camera name or id; None picks a tracking camera of the model (or the free one)."""
    import mujoco
    if camera is None:
        for name in PREFERRED_CAMERAS:
            cid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, name)
            if cid >= 0:
                return cid
        return 0 if model.ncam else -1
    if isinstance(camera, int) or str(camera).lstrip("-").isdigit():
        cid = int(camera)
        if not -1 <= cid < model.ncam:
            raise ValueError(f"camera id {cid} out of range: the model has {model.ncam} "
                             f"cameras (-1 = free camera)")
        return cid
    cid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, str(camera))
    if cid < 0:
        names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_CAMERA, i)
                 for i in range(model.ncam)]
        raise ValueError(f"no camera {camera!r}; the model's cameras: {names}")
    return cid


def annotate(frame: np.ndarray, violated: Iterable[str], text: str = "") -> np.ndarray:
    """frame [H, W, 3] uint8 -> a copy with ``text`` at the bottom and, if any constraint
    is violated, a red border and the violated names at the top."""
    from PIL import Image, ImageDraw

    violated = list(violated)
    img = Image.fromarray(np.ascontiguousarray(frame))
    draw = ImageDraw.Draw(img)
    h = img.height
    if text:
        draw.rectangle([0, h - 14 - BORDER, img.width, h - BORDER], fill=(0, 0, 0))
        draw.text((BORDER + 2, h - 13 - BORDER), text, fill=(255, 255, 255))
    if violated:
        label = "VIOLATED: " + ", ".join(n.removesuffix("_constraint") for n in violated)
        draw.rectangle([0, BORDER, img.width, BORDER + 13], fill=(0, 0, 0))
        draw.text((BORDER + 2, BORDER + 1), label, fill=(255, 60, 60))
    out = np.array(img)
    if violated:
        red = np.array([255, 0, 0], np.uint8)
        out[:BORDER], out[-BORDER:], out[:, :BORDER], out[:, -BORDER:] = red, red, red, red
    return out


def render_frames(mj_model, episode: dict, constraint_names, *, width: int = 320,
                  height: int = 240, camera=None, max_frames: int | None = None):
    """Yield annotated uint8 frames [H, W, 3], one per visited state of ``episode``."""
    import mujoco

    data = mujoco.MjData(mj_model)
    cid = camera_id(mj_model, camera)
    n = len(episode["qpos"]) if max_frames is None else min(max_frames, len(episode["qpos"]))
    ret = np.concatenate([[0.0], np.cumsum(episode["reward"])])
    try:
        renderer = mujoco.Renderer(mj_model, height=height, width=width)
    except Exception as e:  # noqa: BLE001 - GL errors come in many types
        raise RuntimeError(gl_error_message(e)) from e
    with renderer:
        for t in range(n):
            data.qpos[:] = episode["qpos"][t]
            data.qvel[:] = episode["qvel"][t]
            if mj_model.na:
                data.act[:] = episode["act"][t]
            mujoco.mj_forward(mj_model, data)
            renderer.update_scene(data, camera=cid)
            violated = [name for name, ok in zip(constraint_names, episode["constraints"][t])
                        if not ok]
            yield annotate(renderer.render(), violated, f"step {t}  return {ret[t]:.1f}")


# ---------------------------------------------------------------------- video files
def ffmpeg_exe() -> str | None:
    try:
        import imageio_ffmpeg
        return imageio_ffmpeg.get_ffmpeg_exe()
    except Exception:  # noqa: BLE001 - not installed, or no binary for this platform
        return shutil.which("ffmpeg")


def write_video(frames: Iterable[np.ndarray], path, fps: float) -> pathlib.Path:
    """Write frames to ``path`` (.mp4 via ffmpeg, .gif via Pillow); returns the path
    written (an .mp4 without ffmpeg becomes a .gif, with a warning)."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    suffix = path.suffix.lower()
    if suffix not in (".mp4", ".gif"):
        raise ValueError(f"--out {path}: write .mp4 or .gif")
    exe = ffmpeg_exe() if suffix == ".mp4" else None
    if suffix == ".mp4" and exe is None:
        path = path.with_suffix(".gif")
        print(f"warning: no ffmpeg (pip install imageio-ffmpeg, or apt-get install ffmpeg): "
              f"writing {path} instead", file=sys.stderr)
        suffix = ".gif"
    frames = iter(frames)
    first = next(frames)
    h, w = first.shape[:2]
    if suffix == ".gif":
        from PIL import Image
        imgs = [Image.fromarray(first)] + [Image.fromarray(f) for f in frames]
        imgs[0].save(path, save_all=True, append_images=imgs[1:],
                     duration=max(1, round(1000 / fps)), loop=0)
        return path
    # yuv420p needs even sizes; libx264 is in the imageio-ffmpeg build and most others.
    cmd = [exe, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
           "-s", f"{w}x{h}", "-r", f"{fps:g}", "-i", "-", "-an", "-vf",
           "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
           str(path)]
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        proc.stdin.write(first.tobytes())
        for f in frames:
            proc.stdin.write(np.ascontiguousarray(f).tobytes())
        proc.stdin.close()
    except BrokenPipeError:
        pass
    err = proc.stderr.read().decode(errors="replace")
    if proc.wait() != 0:
        raise RuntimeError(f"ffmpeg failed writing {path}: {err.strip()}")
    return path


# ---------------------------------------------------------------------- entry point
def render(run_dir, out, *, seed: int = 0, step: int | None = None, width: int = 320,
           height: int = 240, camera=None, max_frames: int | None = None) -> dict:
    """Render one evaluation episode of a run; returns a summary dict (also printed by
    main): path, checkpoint step, seed, frames, episode return, violated steps."""
    _setup_gl()
    if not (pathlib.Path(run_dir) / "config.json").exists():
        raise ValueError(f"{run_dir} is not a run directory (no config.json)")
    check_gl(width, height)  # before the minutes of loading, compiling and rolling out
    import jax

    from saacjax import trainer as trainer_lib
    from saacjax.checkpoint import CheckpointError

    try:
        cfg, tr, ts, step = trainer_lib.load_run(run_dir, step)
    except CheckpointError as e:
        raise ValueError(f"{e}; render another checkpoint with --step, or leave --step out "
                         f"for the newest good one") from e
    if not 0 <= seed < cfg.seeds:
        raise ValueError(f"--seed {seed}: the run has seeds 0..{cfg.seeds - 1} (an index, "
                         f"not the PRNG seed)")
    params = jax.tree.map(lambda x: jax.numpy.asarray(x[seed]), ts.learner.actor)
    # --max-frames N draws the first N states: the rollout stops after N - 1 steps
    steps = None if max_frames is None else max(0, max_frames - 1)
    episode = rollout_episode(tr, params, episode_key(tr, seed, step), steps)
    names = tr.env.constraint_names
    frames = render_frames(tr.env.mj_model, episode, names, width=width, height=height,
                           camera=camera, max_frames=max_frames)
    fps = 1.0 / tr.env.dt
    path = write_video(frames, out, fps)
    violated = ~episode["constraints"][1:]  # the steps taken (the reset state is no step)
    n = len(episode["qpos"]) if max_frames is None else min(max_frames, len(episode["qpos"]))
    # return and violations over the steps rolled out: the whole episode without --max-frames
    return {"path": str(path), "checkpoint": int(step), "seed": seed, "frames": n,
            "steps": len(episode["reward"]),
            "whole_episode": len(episode["reward"]) == int(tr.env.episode_length),
            "fps": fps, "return": float(episode["reward"].sum()),
            "violated_steps": int(violated.any(axis=1).sum()),
            "violations": {k: int(v) for k, v in zip(names, violated.sum(axis=0))},
            "initial_constraints": [bool(x) for x in episode["constraints"][0]],
            "gl": os.environ.get("MUJOCO_GL", "")}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m saacjax render", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir", help="the run's directory (it holds config.json)")
    p.add_argument("--out", default="episode.mp4", help=".mp4 or .gif (default episode.mp4)")
    p.add_argument("--seed", type=int, default=0, help="seed index in the run (default 0)")
    p.add_argument("--step", type=int, help="checkpoint step (default: newest good one)")
    p.add_argument("--width", type=int, default=320, help="frame width in px (default 320)")
    p.add_argument("--height", type=int, default=240, help="frame height in px (default 240)")
    p.add_argument("--camera", help="camera name or id (default: a tracking camera)")
    p.add_argument("--max-frames", type=int, help="render only the first N states (the "
                                                  "rollout stops there too)")
    p.add_argument("--summary", help="also write the summary as JSON to this file")
    args = p.parse_args(argv)
    try:
        summary = render(args.run_dir, args.out, seed=args.seed, step=args.step,
                         width=args.width, height=args.height, camera=args.camera,
                         max_frames=args.max_frames)
    except (ValueError, RuntimeError) as e:  # bad input, no GL, ffmpeg failure: one line
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.summary:
        pathlib.Path(args.summary).write_text(json.dumps(summary, indent=2))
    print(f"written: {summary['path']} ({summary['frames']} frames at {summary['fps']:g} "
          f"fps; seed {summary['seed']}, checkpoint {summary['checkpoint']}; return "
          f"{summary['return']:.1f}; {summary['violated_steps']} steps with a constraint "
          f"violated)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
