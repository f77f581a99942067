"""The ``ogrit-sim`` command.

Each group of subcommands lives in a module of :mod:`ogrit_sim.commands` that defines
``register(subparsers)``; a subcommand's handler takes the parsed arguments and
returns an exit code. Errors that are the user's (bad file, unknown scenario, ...)
are printed in one line and give exit code 2, never a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys

COMMAND_MODULES = (
    "ogrit_sim.commands.scenarios",   # scenarios list
    "ogrit_sim.commands.networks",    # networks build / import
    "ogrit_sim.commands.mapcmd",      # map, goals
    "ogrit_sim.commands.simcmd",      # simulate, replay
    "ogrit_sim.commands.modelcmd",    # train, explain, draw-tree, verify
    "ogrit_sim.commands.experiment",  # experiment, demo
    "ogrit_sim.commands.episode",     # render-episode
)


class UserError(Exception):
    """An error caused by the user's input; printed without a traceback."""


def build_parser() -> argparse.ArgumentParser:
    from ogrit_sim import __version__

    parser = argparse.ArgumentParser(prog="ogrit-sim", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"ogrit-sim {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        try:
            mod = importlib.import_module(name)
        except ModuleNotFoundError as e:
            if e.name == name:
                continue
            raise
        mod.register(sub)
    return parser


def _user_errors() -> tuple[type[BaseException], ...]:
    errs: list[type[BaseException]] = [UserError, FileNotFoundError]
    from recognizer.scenario import ScenarioError
    from ogrit_sim.sumo_home import SumoNotFoundError
    from recognizer.samples import SamplesError

    errs += [ScenarioError, SumoNotFoundError, SamplesError]
    for modname, cls in (("recognizer.model", "ModelFileError"), ("ogrit_sim.recordings", "RecordingError"),
                         ("recognizer.map", "MapError")):
        try:
            errs.append(getattr(importlib.import_module(modname), cls))
        except (ImportError, AttributeError):
            pass
    return tuple(errs)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "handler", None):
        parser.print_help()
        return 0
    try:
        return int(args.handler(args) or 0)
    except _user_errors() as e:
        print(f"ogrit-sim {args.command}: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader went away (e.g. `ogrit-sim ... | head`): not an error
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
