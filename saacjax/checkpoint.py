"""Checkpoints of the whole train state with orbax, verified by a checksum manifest.

Layout in a run directory::

    checkpoints/<env_steps>/            orbax StandardCheckpointer output (atomic rename)
    checkpoints/<env_steps>.manifest.json   sha256 + size of every file, written last

A checkpoint counts only once its manifest exists and matches; a truncated or altered one is
reported with ``CheckpointError`` naming the step, the file and the previous good step.
Older checkpoints are deleted only after a newer one has been written and verified.
"""
from __future__ import annotations

import hashlib
import json
import os
import pathlib
import shutil

import jax
import numpy as np
import orbax.checkpoint as ocp

MANIFEST = ".manifest.json"


class CheckpointError(RuntimeError):
    pass


def _digest(path: pathlib.Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _checkpointer() -> ocp.StandardCheckpointer:
    """A checkpointer for this process alone: with several JAX processes, process 0 writes
    host (numpy) copies and every process reads them; orbax must not wait for the others."""
    if jax.process_count() == 1:
        return ocp.StandardCheckpointer()
    me = jax.process_index()
    return ocp.StandardCheckpointer(multiprocessing_options=ocp.options.MultiprocessingOptions(
        primary_host=me, active_processes={me}, barrier_sync_key_prefix=f"saacjax-p{me}"))


def _files(step_dir: pathlib.Path):
    return sorted(p for p in step_dir.rglob("*") if p.is_file())


def steps(ckpt_dir) -> list[int]:
    """Steps that have a manifest (complete checkpoints), ascending."""
    d = pathlib.Path(ckpt_dir)
    if not d.is_dir():
        return []
    out = []
    for p in d.glob("*" + MANIFEST):
        name = p.name[: -len(MANIFEST)]
        if name.isdigit() and (d / name).is_dir():
            out.append(int(name))
    return sorted(out)


def verify(ckpt_dir, step: int) -> None:
    """Raise CheckpointError unless checkpoint ``step`` matches its manifest."""
    d = pathlib.Path(ckpt_dir)
    step_dir, man = d / str(step), d / f"{step}{MANIFEST}"
    try:
        manifest = json.loads(man.read_text())
    except (OSError, ValueError) as e:
        raise CheckpointError(f"checkpoint {step_dir}: manifest {man} unreadable ({e})") from e
    for rel, (size, digest) in manifest["files"].items():
        p = step_dir / rel
        if not p.is_file():
            raise CheckpointError(f"checkpoint {step_dir} is incomplete: {rel} is missing")
        if p.stat().st_size != size:
            raise CheckpointError(
                f"checkpoint {step_dir} is corrupt: {rel} does not match its manifest "
                f"(size {p.stat().st_size} vs {size} bytes)")
        if _digest(p) != digest:
            raise CheckpointError(
                f"checkpoint {step_dir} is corrupt: {rel} does not match its manifest "
                "(its sha256 checksum differs)")


def _to_flat(tree) -> tuple[dict, dict]:
    """Non-empty leaves keyed by index (orbax refuses zero-sized arrays, which mjx.Data has
    for absent model parts), and the index -> tree path map for readers."""
    flat, _ = jax.tree_util.tree_flatten_with_path(tree)
    arrays, names = {}, {}
    for i, (path, leaf) in enumerate(flat):
        if np.size(leaf):
            arrays[f"leaf{i:05d}"] = leaf
            names[f"leaf{i:05d}"] = jax.tree_util.keystr(path)
    return arrays, names


def save(ckpt_dir, step: int, state, keep: int = 2) -> pathlib.Path:
    """Write ``state`` (a pytree of arrays) as checkpoint ``step``; keep the newest ``keep``."""
    d = pathlib.Path(ckpt_dir).absolute()
    d.mkdir(parents=True, exist_ok=True)
    step_dir = d / str(step)
    if step_dir.exists():  # a leftover without manifest from a crash, or a re-save
        if (d / f"{step}{MANIFEST}").exists():
            raise CheckpointError(f"checkpoint {step_dir} already exists; refusing to overwrite")
        shutil.rmtree(step_dir)
    arrays, names = _to_flat(jax.tree.map(np.asarray, jax.device_get(state)))
    with _checkpointer() as ckptr:
        ckptr.save(step_dir, arrays)
        ckptr.wait_until_finished()
    (step_dir / "leaves.json").write_text(json.dumps(names))
    files = {str(p.relative_to(step_dir)): (p.stat().st_size, _digest(p))
             for p in _files(step_dir)}
    tmp = d / f".{step}{MANIFEST}.tmp"
    tmp.write_text(json.dumps({"step": step, "files": files}))
    os.replace(tmp, d / f"{step}{MANIFEST}")
    verify(d, step)
    for old in steps(d)[:-keep]:
        (d / f"{old}{MANIFEST}").unlink()
        shutil.rmtree(d / str(old), ignore_errors=True)
    return step_dir


def restore(ckpt_dir, step: int, like):
    """Restore checkpoint ``step`` into the structure (and dtypes) of the pytree ``like``."""
    d = pathlib.Path(ckpt_dir).absolute()
    verify(d, step)
    abstract = jax.tree.map(lambda x: x if isinstance(x, jax.ShapeDtypeStruct) else
                            jax.ShapeDtypeStruct(np.shape(x), np.asarray(x).dtype), like)
    leaves, treedef = jax.tree.flatten(abstract)
    wanted, names = _to_flat(jax.tree.map(lambda s: np.zeros(s.shape, s.dtype), abstract))
    wanted = {k: jax.ShapeDtypeStruct(v.shape, v.dtype) for k, v in wanted.items()}
    _check_layout(d / str(step), names)
    try:
        with _checkpointer() as ckptr:
            got = ckptr.restore(d / str(step), wanted)
        out = [got[f"leaf{i:05d}"] if f"leaf{i:05d}" in got else np.zeros(s.shape, s.dtype)
               for i, s in enumerate(leaves)]
        return jax.tree.unflatten(treedef, out)
    except Exception as e:  # noqa: BLE001 - orbax raises many types; name the file and fix
        raise CheckpointError(f"checkpoint {d / str(step)} could not be restored into this "
                              f"run's train state ({type(e).__name__}: {e})") from e


def _check_layout(step_dir: pathlib.Path, names: dict) -> None:
    """The leaves are stored by index: a checkpoint of a train state laid out otherwise (an
    older saacjax, e.g. before the episode statistics gained ``failures_at``) would restore
    into the wrong leaves, so its leaves.json must name the same tree paths."""
    path = step_dir / "leaves.json"
    if not path.exists():
        return
    saved = json.loads(path.read_text())
    if saved != names:
        # by stored key: a zero-sized leaf added (stored as no key) moves the later keys only
        diff = [f"{k}: saved {saved.get(k, '-')}, wanted {names.get(k, '-')}"
                for k in sorted(saved.keys() | names.keys()) if saved.get(k) != names.get(k)]
        raise CheckpointError(
            f"checkpoint {step_dir} holds a train state laid out otherwise than this run's "
            f"(written by another saacjax version?): {len(diff)} stored leaves differ, "
            f"{'; '.join(diff[:3])}{' ...' if len(diff) > 3 else ''}. Read it with the "
            f"version that wrote it, or train afresh in a new run directory")


def free_path(directory: pathlib.Path, name: str, ext: str = "") -> pathlib.Path:
    """``directory/name``, or when that exists the first free ``<stem>.<n><ext>`` (``name`` =
    ``<stem><ext>``): what is set aside twice under one name keeps both."""
    target, stem, n = directory / name, name[: len(name) - len(ext)], 1
    while target.exists():
        target, n = directory / f"{stem}.{n}{ext}", n + 1
    return target


def set_aside(ckpt_dir, newer_than: int) -> list[pathlib.Path]:
    """Move checkpoints newer than ``newer_than`` (e.g. a corrupt one, when resuming from an
    older step) into ``ckpt_dir/set-aside/``; nothing is deleted. Returns the new paths."""
    d = pathlib.Path(ckpt_dir)
    aside = d / "set-aside"
    moved = []
    names = {p.name for p in d.iterdir()} if d.is_dir() else set()
    for name in sorted(names):
        stem = name[: -len(MANIFEST)] if name.endswith(MANIFEST) else name
        if stem.isdigit() and int(stem) > newer_than:
            aside.mkdir(exist_ok=True)
            target = free_path(aside, name)
            os.replace(d / name, target)
            moved.append(target)
    return moved


def latest_good(ckpt_dir) -> tuple[int | None, list[tuple[int, str]]]:
    """(newest verified step or None, [(step, reason)] of newer checkpoints that failed)."""
    bad = []
    for step in reversed(steps(ckpt_dir)):
        try:
            verify(ckpt_dir, step)
            return step, bad
        except CheckpointError as e:
            bad.append((step, str(e)))
    return None, bad
