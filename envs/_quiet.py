"""Silence exactly the two lines MJX prints when the optional Warp backend is absent.

``mujoco.mjx.warp`` (imported by every ``from mujoco import mjx``) does
``print('Failed to import warp:', e)`` and ``print('Failed to import mujoco_warp:', e)``
to stdout when the ``warp`` package is not installed, which it never is here (MJX runs on
JAX). ``install()`` adds an import hook that runs that one module with its stdout captured
and writes back every other line it printed; warnings and errors are untouched. The hook
costs nothing until ``mujoco.mjx`` is imported, and nothing after.
"""
from __future__ import annotations

import contextlib
import importlib.abc
import importlib.machinery
import io
import sys

TARGET = "mujoco.mjx.warp"
NOISE = ("Failed to import warp: No module named 'warp'",
         "Failed to import mujoco_warp: No module named 'warp'")


def filter_noise(text: str) -> str:
    """``text`` without the lines in NOISE (whole lines only)."""
    return "".join(line for line in text.splitlines(keepends=True)
                   if line.rstrip("\r\n") not in NOISE)


class _QuietLoader(importlib.abc.Loader):
    def __init__(self, loader):
        self._loader = loader

    def create_module(self, spec):
        return self._loader.create_module(spec)

    def exec_module(self, module):
        module.__loader__ = self._loader
        if module.__spec__ is not None:
            module.__spec__.loader = self._loader
        buf = io.StringIO()
        try:
            with contextlib.redirect_stdout(buf):
                self._loader.exec_module(module)
        finally:
            rest = filter_noise(buf.getvalue())
            if rest:
                sys.stdout.write(rest)

    def __getattr__(self, name):
        return getattr(self._loader, name)


class _QuietFinder(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname, path, target=None):
        if fullname != TARGET:
            return None
        spec = importlib.machinery.PathFinder.find_spec(fullname, path, target)
        if spec is not None and spec.loader is not None:
            spec.loader = _QuietLoader(spec.loader)
        return spec


def install() -> None:
    """Add the hook once (a no-op if mujoco.mjx.warp was imported already)."""
    if TARGET in sys.modules or any(isinstance(f, _QuietFinder) for f in sys.meta_path):
        return
    sys.meta_path.insert(0, _QuietFinder())
