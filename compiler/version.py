"""Bumped whenever the generated tables change shape or meaning: it invalidates every cache."""
COMPILER_VERSION = "0.3.0"
