"""The command line's shared argument types and options, defined once.

Every numeric flag and output path of ``ogrit-sim`` is checked while the command line
is parsed, so a bad value gives the one line ``ogrit-sim COMMAND: error: argument
--FLAG: ...`` and exit code 2 before anything runs or is written:

* :func:`finite_float`, :func:`finite_positive_float`, :func:`finite_nonnegative_float`:
  numbers; ``nan`` and ``inf`` are refused (``1e400`` is ``inf``);
* :func:`positive_int`, :func:`nonnegative_int`;
* :func:`seed_int`: ``0 <= seed < 2**31`` (SUMO's ``--seed`` is a 32-bit signed int);
* bounded ones, for the numbers that size memory, processes or a run's length:
  :func:`duration_s` (``0 < S <= MAX_DURATION``), :func:`warmup_s` (``0 <= S <= MAX_DURATION``),
  :func:`rate_veh_h` (``0 < R <= MAX_RATE``, a scenario file's bound), :func:`jobs_int`
  (``1 <= N <= MAX_JOBS``), :func:`dpi_int` (``10 <= N <= MAX_DPI``);
* :func:`out_dir`, :func:`out_file`: output paths whose nearest existing folder is a
  writable folder, not a file where a folder is wanted or a folder where a file is;
* :func:`add_json_options`, :func:`emit_json`: ``--json`` prints the JSON document to
  stdout (nothing else goes there), ``--json-out PATH`` writes it atomically; the old
  ``--json PATH`` still writes the file, with a deprecation warning on stderr.

>>> finite_positive_float("2.5"), seed_int("7")
(2.5, 7)
>>> finite_positive_float("inf")
Traceback (most recent call last):
argparse.ArgumentTypeError: expected a finite number > 0, got 'inf'
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import tempfile
from pathlib import Path
from typing import Any

SEED_LIMIT = 2 ** 31
"""Seeds are in ``[0, SEED_LIMIT)``: SUMO parses ``--seed`` as a signed 32-bit int."""


def _number(text: str, what: str) -> float:
    try:
        x = float(text)
    except (TypeError, ValueError):
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
    if not math.isfinite(x):
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
    return x


def finite_float(text: str) -> float:
    """A finite number (any sign)."""
    return _number(text, "a finite number")


def finite_positive_float(text: str) -> float:
    """A finite number > 0 (durations [s], rates [veh/h], timeouts [s])."""
    x = _number(text, "a finite number > 0")
    if not x > 0:
        raise argparse.ArgumentTypeError(f"expected a finite number > 0, got {text!r}")
    return x


def finite_nonnegative_float(text: str) -> float:
    """A finite number >= 0 (warm-up [s], penalties)."""
    x = _number(text, "a finite number >= 0")
    if not x >= 0:
        raise argparse.ArgumentTypeError(f"expected a finite number >= 0, got {text!r}")
    return x


def _integer(text: str, what: str) -> int:
    try:
        return int(text)
    except (TypeError, ValueError):
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None


def positive_int(text: str) -> int:
    """An integer >= 1 (jobs, counts, depths)."""
    n = _integer(text, "an integer >= 1")
    if n < 1:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, got {text!r}")
    return n


def nonnegative_int(text: str) -> int:
    """An integer >= 0 (row numbers)."""
    n = _integer(text, "an integer >= 0")
    if n < 0:
        raise argparse.ArgumentTypeError(f"expected an integer >= 0, got {text!r}")
    return n


def seed_int(text: str) -> int:
    """A seed: an integer with ``0 <= seed < 2**31``."""
    what = "a seed, an integer 0 <= N < 2**31"
    n = _integer(text, what)
    if not 0 <= n < SEED_LIMIT:
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
    return n


MAX_DURATION = 86_400.0
"""[s] longest simulated time of a run (one day; a recording of the datasets is ~20 min, and a
simulated recording holds ~55 kB a second in memory)."""
MAX_RATE = 1e5
"""[veh/h] highest insertion rate, as a scenario file's ``demand.rate_veh_h`` (a lane carries ~2,000)."""
MAX_JOBS = max(8, 4 * (os.cpu_count() or 1))
"""Most parallel processes: 4 a CPU of this machine (each worker holds the whole stack, ~300 MB)."""
MAX_DPI = 1200
"""Highest drawing resolution [dots per inch] (a 10 in map at 1200 dpi is 576 MB of pixels)."""


def _bounded(x: float, lo: float, hi: float, what: str, text: str, lo_open: bool = False):
    if (x <= lo if lo_open else x < lo) or x > hi:
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
    return x


def duration_s(text: str) -> float:
    """A simulated duration [s]: a finite number ``0 < S <= MAX_DURATION``."""
    what = f"a number of seconds 0 < S <= {MAX_DURATION:g}"
    return _bounded(_number(text, what), 0.0, MAX_DURATION, what, text, lo_open=True)


def warmup_s(text: str) -> float:
    """A warm-up [s]: a finite number ``0 <= S <= MAX_DURATION``."""
    what = f"a number of seconds 0 <= S <= {MAX_DURATION:g}"
    return _bounded(_number(text, what), 0.0, MAX_DURATION, what, text)


def rate_veh_h(text: str) -> float:
    """An insertion rate [veh/h]: a finite number ``0 < R <= MAX_RATE``."""
    what = f"a rate in veh/h 0 < R <= {MAX_RATE:g}"
    return _bounded(_number(text, what), 0.0, MAX_RATE, what, text, lo_open=True)


def bounded_int(lo: int, hi: int, what: str, name: str = "bounded_int"):
    """An argparse type: an integer ``lo <= N <= hi``; anything else is ``expected WHAT, got 'TEXT'``.

    >>> bounded_int(1, 3, "an integer 1 <= N <= 3")("2")
    2
    """
    def parse(text: str) -> int:
        return _bounded(_integer(text, what), lo, hi, what, text)

    parse.__name__ = parse.__qualname__ = name
    return parse


def jobs_int(text: str) -> int:
    """A number of parallel processes: ``1 <= N <= MAX_JOBS``."""
    what = f"an integer 1 <= N <= {MAX_JOBS} (4 a CPU of this machine)"
    return _bounded(_integer(text, what), 1, MAX_JOBS, what, text)


def dpi_int(text: str) -> int:
    """A drawing resolution [dots per inch]: ``10 <= N <= MAX_DPI``."""
    what = f"an integer 10 <= N <= {MAX_DPI}"
    return _bounded(_integer(text, what), 10, MAX_DPI, what, text)


def _writable_ancestor(path: Path, shown: Path) -> None:
    """Raise (naming ``shown``) unless the nearest existing folder of ``path`` is a folder we may write into."""
    anc = path
    while not anc.exists() and anc != anc.parent:
        anc = anc.parent
    if not anc.is_dir():
        raise argparse.ArgumentTypeError(f"{shown}: {anc} is a file, not a folder")
    if not os.access(anc, os.W_OK | os.X_OK):
        raise argparse.ArgumentTypeError(f"{shown}: folder {anc} is not writable")
    try:  # os.access trusts the mode bits: root passes them, a read-only mount or /proc does not take files
        with tempfile.TemporaryFile(dir=anc):  # (an unnamed file where the system has them: nothing to see)
            pass
    except OSError as e:
        raise argparse.ArgumentTypeError(f"{shown}: cannot write into folder {anc} ({e.strerror or e})") from None


def _os_checked(check):
    """``check(text) -> Path`` whose OS errors (a folder we may not even look into) become usage errors."""
    def checked(text: str) -> Path:
        try:
            return check(text)
        except OSError as e:
            raise argparse.ArgumentTypeError(f"{text}: {e.strerror or e}") from None
    checked.__name__, checked.__doc__ = check.__name__, check.__doc__
    return checked


@_os_checked
def out_dir(text: str) -> Path:
    """An output folder: absent (it is created) or an existing, writable folder."""
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise argparse.ArgumentTypeError(f"{path}: is a file, expected a folder")
    _writable_ancestor(path, path)
    return path


@_os_checked
def out_file(text: str) -> Path:
    """An output file: not an existing folder, in a (possibly new) folder we may write into."""
    if not str(text) or str(text).endswith(("/", os.sep)):
        raise argparse.ArgumentTypeError(f"{text!r}: expected a file name, got a folder")
    path = Path(text)
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"{path}: is a folder, expected a file")
    _writable_ancestor(path.parent, path)
    return path


def usage_handler(parser: argparse.ArgumentParser):
    """The handler of a command given without its action (``networks``): its help on stderr, exit code 2."""
    def handler(args: argparse.Namespace) -> int:
        parser.print_help(sys.stderr)
        return 2
    return handler


# --------------------------------------------------------------------------- --json / --json-out

STDOUT = "-"


class _JsonFlag(argparse.Action):
    """``--json``: JSON to stdout; ``--json PATH`` (deprecated): same as ``--json-out PATH``."""

    def __call__(self, parser, namespace, value, option_string=None) -> None:
        if value is None or value == STDOUT:
            namespace.json = True
            return
        print(f"{parser.prog}: warning: '--json PATH' is deprecated (--json now prints the JSON to stdout); "
              f"use '--json-out {value}'", file=sys.stderr)
        try:
            namespace.json_out = out_file(value)
        except argparse.ArgumentTypeError as e:
            raise argparse.ArgumentError(self, str(e)) from None


class HelpFormatter(argparse.HelpFormatter):
    """argparse's formatter, showing ``--json`` without its deprecated optional PATH."""

    def _format_args(self, action, default_metavar):
        if isinstance(action, _JsonFlag):
            return ""
        return super()._format_args(action, default_metavar)

    def _format_action_invocation(self, action):
        return super()._format_action_invocation(action).rstrip()

    def _format_usage(self, usage, actions, groups, prefix):
        return super()._format_usage(usage, actions, groups, prefix).replace("--json ]", "--json]")


NEGATIVE_VALUE = re.compile(r"^-\.?\d")
"""A command-line word that is a value although it starts with ``-`` (no option of ogrit-sim starts with a digit)."""


class Parser(argparse.ArgumentParser):
    """The parser of ``ogrit-sim`` and of all its subcommands (argparse gives subparsers the parent's class).

    Usage errors are one line, ``PROG: error: MESSAGE (see 'PROG --help')``, exit code 2. A word that
    starts with a minus and a digit is a value (``--vehicle -7.9,5.6,-45,5``, ``--x -3``).
    """

    def __init__(self, *args, **kwargs) -> None:
        kwargs.setdefault("formatter_class", HelpFormatter)
        super().__init__(*args, **kwargs)
        self.set_defaults(prog=self.prog)  # the deepest subcommand's wins: `ogrit-sim experiment within`
        # a value that starts with a minus and a digit is a value, not an option, so that
        # `--vehicle -7.9,5.6,-45,5` works as typed (argparse's own pattern takes only plain numbers)
        self._negative_number_matcher = NEGATIVE_VALUE

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {one_line(message)} (see '{self.prog} --help')\n")


_LINE_BREAKS = str.maketrans({c: repr(c)[1:-1] for c in "\n\r\v\f\x1c\x1d\x1e\x85\u2028\u2029"})


def one_line(text: str) -> str:
    """``text`` with every character that breaks a line (for ``str.splitlines``: newline, the record and
    group separators, U+2028, ...) written as its escape: a value typed back in an error stays one line."""
    return text.translate(_LINE_BREAKS)


def add_json_options(parser: argparse.ArgumentParser, what: str = "the results") -> None:
    """Add ``--json`` (print ``what`` as JSON to stdout) and ``--json-out PATH`` (write it)."""
    parser.add_argument("--json", nargs="?", action=_JsonFlag, default=False, const=STDOUT, metavar="",
                        help=f"print {what} as JSON to stdout (and nothing else)")
    parser.add_argument("--json-out", type=out_file, default=None, metavar="PATH",
                        help=f"write {what} as JSON to PATH (atomically)")


def emit_json(args: argparse.Namespace, doc: Any, text: str | None = None) -> None:
    """Print ``doc`` to stdout if ``--json``, write it to ``--json-out`` if given.

    ``text``: the JSON text to use instead of ``json.dumps(doc, indent=1)``.
    """
    text = json.dumps(doc, indent=1) if text is None else text
    if getattr(args, "json", False):
        print(text)
    if getattr(args, "json_out", None) is not None:
        from recognizer.atomic import write_text

        write_text(args.json_out, text.rstrip("\n") + "\n")


OVERLAY_FLAG = dict(action="append", type=Path, default=None, metavar="FILE",
                    help="a scenario overlay (TOML, e.g. from 'ogrit-sim calibrate'): the scenario it names is "
                         "loaded with its values; may be given more than once")
"""``--overlay FILE`` (simulate, every experiment, demo, realism): :func:`ogrit_sim.cli.main` activates
them (:func:`recognizer.scenario.activate_overlays`) before the command runs."""
