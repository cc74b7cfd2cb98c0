"""Component registry: one decorator per component, discriminated unions per kind.

Every component (plant, control term, constraint, obstacle shape, obstacle motion, figure, analysis) is a
pydantic spec class with a ``type: Literal[name]`` field, registered with ``@register(kind, name)``. The spec
builds its batched implementation with ``spec.build(batch)``. ``spec_union(kind)`` returns the
``Annotated[Union[...], Field(discriminator="type")]`` that the experiment model uses for that kind.
"""

from __future__ import annotations

import difflib
import functools
import importlib
import importlib.util
import pkgutil
import re
from collections.abc import Sequence
from typing import Annotated, Any, ClassVar, Literal, Union

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator

KINDS = ("plant", "term", "constraint", "shape", "motion", "analysis", "figure")

# The modules that hold components; importing them fills the registry.
COMPONENT_PACKAGES = (
    "pfnav.plants",
    "pfnav.control",
    "pfnav.constraints",
    "pfnav.obstacles",
    "pfnav.analysis",
    "pfnav.figures",
)

_REGISTRY: dict[str, dict[str, type[ComponentSpec]]] = {kind: {} for kind in KINDS}
_LOADED = False


class ComponentSpec(BaseModel):
    """Base of every component spec: strict (``extra="forbid"``), immutable, hashable.

    ``batch_fields`` names the numeric fields that may differ between the points of one batch; they are
    stacked into arrays of shape ``(B,)`` or ``(B, k)`` by :meth:`stacked`. Any other field must be equal
    across a batch (the sweep engine groups points accordingly).
    """

    # Numbers are finite unless a field opts in with ``Field(..., allow_inf_nan=True)`` (e.g. a sensor's range).
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    kind: ClassVar[str] = ""
    batch_fields: ClassVar[tuple[str, ...]] = ()
    description: ClassVar[str] = ""
    # The component's ingredients a user may break (issue 18): name -> what the ablation removes or changes,
    # citing the paper's equation. ``ablate: [name, ...]`` in a spec switches them; ``pfnav list`` shows them.
    ablations: ClassVar[dict[str, str]] = {}

    ablate: tuple[str, ...] = Field(
        (), description="ablations to apply (names from this component's `ablations`; `pfnav list` shows them)")

    @field_validator("ablate")
    @classmethod
    def _known_ablations(cls, names: tuple[str, ...]) -> tuple[str, ...]:
        for name in names:
            if name not in cls.ablations:
                known = ", ".join(sorted(cls.ablations)) or "(none: this component declares no ablations)"
                close = difflib.get_close_matches(name, list(cls.ablations), n=1)
                hint = f"; did you mean {close[0]!r}?" if close else ""
                raise ValueError(f"unknown ablation {name!r}{hint} known: {known}")
        if len(set(names)) != len(names):
            raise ValueError(f"an ablation is named twice: {list(names)}")
        return tuple(names)

    def ablated(self, name: str) -> bool:
        """Whether ablation ``name`` (one of ``ablations``) is switched on in this spec."""
        if name not in type(self).ablations:  # a typo in the component's own code, not the user's
            raise KeyError(f"{type(self).__name__} declares no ablation {name!r}")
        return name in self.ablate

    def build(self, batch: Sequence[ComponentSpec] | None = None) -> Any:  # pragma: no cover - abstract
        raise NotImplementedError(f"{type(self).__name__} does not build a component")

    def stacked(self, batch: Sequence[ComponentSpec] | None, field: str) -> np.ndarray:
        """The values of ``field`` (a dotted path) over the batch as a float array, ``(B,)`` or ``(B, k)``."""
        if hasattr(batch, "stacked_values"):  # a sweep chunk's FieldBatch (pfnav.sim.batch)
            return batch.stacked_values(field)
        specs = batch if batch else [self]
        return np.asarray([_get_dotted(spec, field) for spec in specs], dtype=float)

    @classmethod
    def example(cls) -> ComponentSpec:
        """A valid instance for tests and docs: the defaults, unless a subclass says otherwise."""
        return cls()


def _get_dotted(obj: Any, path: str) -> Any:
    for part in path.split("."):
        obj = getattr(obj, part)
    return obj


def register(kind: str, name: str):
    """Class decorator: register a spec class under ``kind``/``name``.

    The class must declare ``type: Literal[name] = name``; its docstring's first line becomes the
    description shown by ``pfnav list``.
    """
    if kind not in KINDS:
        raise ValueError(f"unknown component kind {kind!r}; kinds are {', '.join(KINDS)}")

    def decorate(cls: type[ComponentSpec]) -> type[ComponentSpec]:
        field = cls.model_fields.get("type")
        if field is None or field.default != name:
            raise TypeError(f"{cls.__name__} must declare `type: Literal[{name!r}] = {name!r}`")
        if name in _REGISTRY[kind] and _REGISTRY[kind][name] is not cls:
            raise ValueError(f"{kind} {name!r} is already registered by {_REGISTRY[kind][name].__name__}")
        cls.kind = kind
        cls.description = " ".join((cls.__doc__ or "").strip().split("\n\n")[0].split())  # first paragraph
        _REGISTRY[kind][name] = cls
        return cls

    return decorate


def load_components() -> None:
    """Import every component module once, so that the registry is complete: pfnav's own and those of the
    enabled plugins (:mod:`pfnav.plugins`)."""
    global _LOADED
    if _LOADED:
        return
    from pfnav import plugins

    for package_name in COMPONENT_PACKAGES:
        package = importlib.import_module(package_name)
        for info in pkgutil.iter_modules(package.__path__):
            importlib.import_module(f"{package_name}.{info.name}")
    for plugin in plugins.enabled():
        plugins.import_plugin(plugin)
    _LOADED = True


def plugins_changed() -> None:
    """Forget what was derived from the set of enabled plugins (the source index, the full spec model)."""
    global _LOADED
    _LOADED = False
    component_index.cache_clear()
    import sys

    model = sys.modules.get("pfnav.spec.model")
    if model is not None:
        model.experiment_model.cache_clear()


_REGISTER_CALL = re.compile(r'^@register\(\s*"(\w+)"\s*,\s*"([^"]+)"\s*\)', re.MULTILINE)


@functools.cache
def component_index() -> dict[tuple[str, str], str]:
    """``(kind, name) -> module`` of every component, read from the modules' source text (the literal
    ``@register("kind", "name")`` lines) without importing them: a spec imports only the components it
    uses, which saves most of the start-up (~100 pydantic models). A test checks the index against the
    registry that importing everything fills."""
    from pfnav import plugins

    modules = []
    for package_name in COMPONENT_PACKAGES:
        package = importlib.import_module(package_name)
        modules += [f"{package_name}.{info.name}" for info in pkgutil.iter_modules(package.__path__)]
    for plugin in plugins.enabled():  # a plugin's index never imports it: a spec naming none of its types
        modules += plugins.plugin_modules(plugin)
    index: dict[tuple[str, str], str] = {}
    for module in modules:
        spec = importlib.util.find_spec(module)
        if spec is None or not spec.origin or not spec.origin.endswith(".py"):
            continue
        with open(spec.origin, encoding="utf-8") as source:
            for kind, name in _REGISTER_CALL.findall(source.read()):
                index[(kind, name)] = module
    return index


def load_only(wanted: set[tuple[str, str]]) -> bool:
    """Import the modules of the ``(kind, name)`` components; False if one is not in the index (then
    only :func:`load_components` gives the full registry, e.g. for an unknown name's error)."""
    if not _LOADED:
        index = component_index()
        if any(key not in index for key in wanted):
            return False
        for key in sorted(wanted):
            importlib.import_module(index[key])
    return all(name in _REGISTRY[kind] for kind, name in wanted)


def registered(kind: str) -> dict[str, type[ComponentSpec]]:
    load_components()
    return dict(sorted(_REGISTRY[kind].items()))


def lookup(kind: str, name: str) -> type[ComponentSpec]:
    """The spec class of ``kind``/``name``, or a KeyError with a did-you-mean."""
    names = registered(kind)
    if name in names:
        return names[name]
    raise KeyError(unknown_name_message(kind, name, list(names)))


def unknown_name_message(kind: str, name: str, names: Sequence[str]) -> str:
    close = difflib.get_close_matches(str(name), names, n=1)
    hint = f" Did you mean {close[0]!r}?" if close else (
        " A type from a plugin needs that plugin enabled: `pfnav --plugins MODULE`, PFNAV_PLUGINS or an "
        "installed package's `pfnav.components` entry point.")
    return f"unknown {kind} type {name!r}; registered: {', '.join(names) or '(none)'}.{hint}"


def spec_union(kind: str, names: frozenset[str] | None = None) -> Any:
    """The discriminated union of the registered specs of ``kind`` (only ``names``, if given)."""
    if names is None:
        classes = tuple(registered(kind).values())
    else:
        classes = tuple(_REGISTRY[kind][n] for n in sorted(names))
    if not classes:
        return _Never
    if len(classes) == 1:
        # A one-member union still needs the discriminator so that errors name the tag.
        return Annotated[Union[classes + (_Never,)], Field(discriminator="type")]  # noqa: UP007
    return Annotated[Union[classes], Field(discriminator="type")]  # noqa: UP007


class _Never(BaseModel):
    """Placeholder member that makes a single-member discriminated union valid; never matches."""

    model_config = ConfigDict(extra="forbid")
    type: Literal["__never__"]
