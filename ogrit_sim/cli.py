"""The ``ogrit-sim`` command line.

Each group of subcommands lives in a module of :mod:`ogrit_sim.commands` that defines
``register(subparsers)``; a subcommand's handler takes the parsed arguments and
returns an exit code. The experiments' subcommands come from the experiment registry
(:mod:`experiments.registry`). Errors that are the user's are printed in one line,
``ogrit-sim COMMAND: error: MESSAGE``, in ONE place (:func:`main`), never a traceback:
a bad flag (argparse, exit 2), any :class:`recognizer.errors.OgritSimError` (bad
file, unknown scenario or model, ...; exit ``exit_code``, 2), a missing input file
and an output path the OS refuses. ``OGRIT_SIM_DEBUG=1`` re-raises them with the traceback. A warning
is one line too, ``ogrit-sim COMMAND: warning: MESSAGE``.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import warnings

from ogrit_sim.commands import Parser
from recognizer.errors import OgritSimError, UserError
from recognizer.scenario import OVERLAY_ENV

COMMAND_MODULES = (
    "ogrit_sim.commands.scenarios",   # scenarios list
    "ogrit_sim.commands.networks",    # networks build / import
    "ogrit_sim.commands.maps",      # map, goals
    "ogrit_sim.commands.features",  # features
    "ogrit_sim.commands.simulate",      # simulate, replay
    "ogrit_sim.commands.models",    # train, explain, draw-tree, verify
    "ogrit_sim.commands.experiment",  # experiment NAME (from the registry), demo
    "ogrit_sim.commands.episode",     # render-episode
    "ogrit_sim.commands.view",        # view
)

# OS errors about a path the user gave (the message names the path)
_PATH_ERRORS = (FileNotFoundError, PermissionError, IsADirectoryError, NotADirectoryError, FileExistsError)

DESCRIPTION = ("ogrit-sim: a closed-loop SUMO testbed for goal recognition under occlusion, with the OGRIT "
               "recognizer and its baselines on the paper's scenarios.")
EPILOG = ("Start with 'ogrit-sim demo --out ogrit-demo' (simulate, train, evaluate, report); "
          "'ogrit-sim COMMAND --help' shows a command's options.")

__all__ = ["main", "build_parser", "UserError", "COMMAND_MODULES", "DESCRIPTION"]


def build_parser() -> argparse.ArgumentParser:
    from ogrit_sim import __version__

    parser = Parser(prog="ogrit-sim", description=DESCRIPTION, epilog=EPILOG)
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


def error_line(prog: str, e: BaseException) -> str:
    """The one line printed for a user's error ``e`` of the command ``prog`` (``ogrit-sim simulate``)."""
    if isinstance(e, OSError) and not isinstance(e, OgritSimError) and e.filename is not None \
            and e.strerror and str(e.filename) not in e.strerror:
        msg = f"{e.filename2 or e.filename}: {e.strerror}"  # filename2: the target of a rename
    else:
        msg = str(e) or type(e).__name__
    msg = "; ".join(line.strip() for line in msg.splitlines() if line.strip())  # one line
    return f"{prog}: error: {msg}"


def main(argv: list[str] | None = None) -> int:
    """Run ``ogrit-sim`` with ``argv`` (default ``sys.argv[1:]``); returns the exit code."""
    prog = ["ogrit-sim"]  # the command, once parsed: it names the warnings and the error
    with warnings.catch_warnings():  # a warning is one line too (also while the parser is built), not a source dump
        warnings.showwarning = lambda message, *a, **k: print(f"{prog[0]}: warning: {message}", file=sys.stderr)
        return _run(argv, prog)


def _named_scenarios(args) -> list[str] | None:
    """The scenarios a command was given (``SCENARIO``, ``--scenario``, ``--scenarios A,B``); None: its defaults."""
    given = getattr(args, "scenario", None)
    if given is None:
        given = getattr(args, "scenarios", None)
    if given is None:
        return None
    items = given if isinstance(given, (list, tuple)) else str(given).split(",")
    return [str(x).strip() for x in items if str(x).strip()] or None


def _run(argv: list[str] | None, prog: list[str]) -> int:
    parser = build_parser()
    try:
        args, extra = parser.parse_known_args(argv)
    except SystemExit as e:  # --help, --version, or a usage error (already printed)
        return e.code if isinstance(e.code, int) else (0 if e.code is None else 2)
    prog[0] = getattr(args, "prog", parser.prog)
    if extra:  # named by the subcommand that did not take them, not by `ogrit-sim`
        print(f"{prog[0]}: error: unrecognized arguments: {' '.join(extra)} (see '{prog[0]} --help')", file=sys.stderr)
        return 2
    if not getattr(args, "handler", None):
        parser.print_help()
        return 0
    before = os.environ.get(OVERLAY_ENV)
    try:
        from experiments.provenance import git_commit

        git_commit()  # the result files' commit is the checkout's when the command starts, not when it ends
        if getattr(args, "overlay", None):
            from recognizer.scenario import activate_overlays, check_overlay_targets

            # checked before the command writes anything; an overlay for no scenario it runs is an error
            check_overlay_targets(activate_overlays(args.overlay), _named_scenarios(args))
        return int(args.handler(args) or 0)
    except (OgritSimError, *_PATH_ERRORS) as e:
        if os.environ.get("OGRIT_SIM_DEBUG"):
            raise
        print(error_line(prog[0], e), file=sys.stderr)
        return int(getattr(e, "exit_code", 2))
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader went away (e.g. `ogrit-sim ... | head`): not an error
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    finally:  # a caller in this process (a test, a benchmark) gets its own overlays back
        if before is None:
            os.environ.pop(OVERLAY_ENV, None)
        else:
            os.environ[OVERLAY_ENV] = before


if __name__ == "__main__":
    sys.exit(main())
