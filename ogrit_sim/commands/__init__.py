"""Subcommands of ``ogrit-sim``; each module defines ``register(subparsers)``."""
