"""The package version (one definition; fdc_cli re-exports it)."""

__version__ = "0.1.0"
