"""Experiment specs: YAML loading (extends, overrides), the pydantic model and one-paragraph errors."""

from pfnav.spec.errors import SpecError
from pfnav.spec.load import load_spec

__all__ = ["SpecError", "load_spec"]
