"""pfnav: reproduce, compare and sweep potential-field navigation methods from YAML experiment specs."""

__version__ = "0.1.0"
