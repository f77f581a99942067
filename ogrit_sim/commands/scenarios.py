"""``ogrit-sim scenarios list``."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("scenarios", help="list the shipped scenarios")
    sp = p.add_subparsers(dest="scenarios_command", metavar="ACTION", help="list")
    lp = sp.add_parser("list", help="print every scenario with its dataset, goals and split")
    lp.set_defaults(handler=_list)
    p.set_defaults(handler=_list)


def _list(args) -> int:
    from recognizer.scenario import load_scenario, scenario_names

    print(f"{'scenario':<12} {'dataset':<7} {'goals':>5} {'buildings':>9}  {'network':<20} split (train/valid/test)")
    for name in scenario_names():
        s = load_scenario(name)
        net = s.network_path
        mark = "" if net.exists() else " (not built)"
        print(f"{s.name:<12} {s.dataset:<7} {len(s.goals):>5} {len(s.buildings):>9}  {net.name + mark:<20} "
              f"{len(s.split.train)}/{len(s.split.valid)}/{len(s.split.test)}")
    return 0
