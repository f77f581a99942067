"""``ogrit-sim networks build [NAME ...]`` and ``ogrit-sim networks import MAP.xodr --out NET``."""

from __future__ import annotations

import warnings
from pathlib import Path

from ogrit_sim.commands.args import out_dir, out_file, usage_handler


def register(sub) -> None:
    p = sub.add_parser("networks", help="build the scenario networks or import an OpenDRIVE map")
    sp = p.add_subparsers(dest="networks_command", metavar="ACTION", help="build or import")
    b = sp.add_parser("build", help="build networks/NAME.net.xml from networks/src/NAME/ (netconvert)")
    b.add_argument("names", nargs="*", metavar="NAME", help="networks to build (default: every source folder)")
    b.add_argument("--out-dir", type=out_dir, default=None, metavar="DIR", help="where to write NAME.net.xml (default: networks/)")
    b.add_argument("--src-dir", type=Path, default=None, metavar="DIR", help="sources root (default: networks/src)")
    b.set_defaults(handler=_build)
    i = sp.add_parser("import", help="convert an OpenDRIVE map to a SUMO net in the map's own frame")
    i.add_argument("xodr", type=Path, metavar="MAP.xodr", help="the OpenDRIVE map to convert")
    i.add_argument("--out", type=out_file, required=True, metavar="NET.net.xml", help="output SUMO network")
    i.set_defaults(handler=_import)
    p.set_defaults(handler=usage_handler(p))  # no action: the help, exit code 2


def _build(args) -> int:
    from ogrit_sim.networks import available_sources, build_network
    from recognizer.errors import UserError

    names = args.names or list(available_sources(args.src_dir))
    if not names:
        raise UserError("no network sources found")
    for name in names:
        out = build_network(name, src_root=args.src_dir, out_dir=args.out_dir)
        print(f"{name}: {out}")
    return 0


def _import(args) -> int:
    from ogrit_sim.networks import DanglingLinkWarning, UnguardedOverlapWarning, import_opendrive

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", DanglingLinkWarning)
        warnings.simplefilter("always", UnguardedOverlapWarning)
        res = import_opendrive(args.xodr, args.out)
    for w in caught:
        print(f"warning: {w.message}")
    print(f"wrote {res.path}")
    return 0
