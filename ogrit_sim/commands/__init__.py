"""Subcommands of ``ogrit-sim``; each module defines ``register(subparsers)``.

:mod:`~ogrit_sim.commands.args` holds the checked argument types (numbers, seeds, paths) and the
JSON output options every command shares; they are exported here for the experiments' own flags.
"""

from ogrit_sim.commands.args import (MAX_DURATION, OVERLAY_FLAG, Parser, add_json_options, bounded_int, emit_json,
                                     finite_positive_float, out_file, positive_int, seed_int, warmup_s)

__all__ = ["MAX_DURATION", "OVERLAY_FLAG", "Parser", "add_json_options", "bounded_int", "emit_json",
           "finite_positive_float", "out_file", "positive_int", "seed_int", "warmup_s"]
