"""One implementation per component: numerics written against an array namespace ``xp``.

A component's hot-path methods (a plant's ``derivative``, a term's ``__call__``, a shape's
``signed_distance``...) start with ``xp = namespace(state, ...)`` and call ``xp.`` where they would call
``np.``: eagerly the arrays are numpy's and ``xp`` is numpy (the reference path); inside the compiled
engine they are jax tracers and ``xp`` is ``jax.numpy``. Rules for such code, so that both paths run it:

- no in-place updates of arrays (``a[i] = v``, ``out=``, ``np.maximum(a, b, out=a)``); ``a = a + b`` is fine;
- no Python ``if`` on array values (use ``xp.where``); shapes and spec fields are fine to branch on;
- per-point parameters are attributes holding arrays of shape ``(B,)``/``(B, k)``, built once from the spec,
  so the engine can pass them into the compiled program as arguments (one compile serves every chunk).

This module never imports jax: a jax array is recognised by its type's module.
"""

from __future__ import annotations

import sys

import numpy as np


def is_jax(value) -> bool:
    """Whether ``value`` is a jax array or tracer (without importing jax)."""
    return type(value).__module__.startswith(("jax", "jaxlib"))


def namespace(*arrays):
    """``jax.numpy`` if any of ``arrays`` is a jax array or tracer, else ``numpy``."""
    for value in arrays:
        if is_jax(value):
            import jax.numpy as jnp

            return jnp
    return np


def jax_started() -> bool:
    """Whether this process has started a jax backend (its thread pools): a process forked after that can
    deadlock, so the sweep pool then starts its workers from a fork server instead (pfnav.sweep.pool)."""
    bridge = sys.modules.get("jax._src.xla_bridge")
    return bool(getattr(bridge, "_backends", None))
