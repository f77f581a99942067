"""Propositions for formal verification: what :func:`recognizer.verification.verifier.verify` proves.

A :class:`Proposition` is a claim about two situations ``t1`` and ``t2`` of one query
(its goals as :class:`GoalSpec`), given declaratively as a dict, a JSON file or a TOML
file (``[[proposition]]`` tables, see :func:`load_propositions`); a malformed one
raises :class:`PropositionError` naming the key and the problem.
:data:`PAPER_PROPOSITIONS` are the paper's three propositions
(:func:`proposition_by_name` finds one by name), :data:`PAPER_VERDICTS` the paper's results.

>>> proposition_by_name("exit_number_occluded").claim
'likelihood_geq'
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Mapping, Sequence

from recognizer.schema import ALL_FEATURES, FEATURE_KIND, GOAL_TYPES
from recognizer.errors import OgritSimError

CLAIMS = ("probability_geq", "likelihood_geq", "entropy_not_lower")
SITUATIONS = ("t1", "t2")
MAX_GOALS = 32
"""Most goals a proposition may list (a scenario has a handful; the encoding grows with each: 20,000 did not
finish in 5 minutes)."""
MAX_PROPOSITIONS = 1000
"""Most propositions in one file."""
MAX_FILE_BYTES = 16 * 1024 * 1024
"""Largest proposition file read [bytes]."""

class PropositionError(OgritSimError, ValueError):
    """A proposition (dict, JSON or TOML file) is malformed: names the key and the problem."""


@dataclass(frozen=True)
class GoalSpec:
    """One goal of a proposition: its type and, for per-goal models (GRIT), its
    scenario and goal index; ``prior`` is its prior weight (uniform by default)."""

    type: str
    scenario: str | None = None
    goal_index: int | None = None
    prior: float = 1.0

    @property
    def label(self) -> str:
        where = f"@{self.scenario}:{self.goal_index}" if self.scenario is not None else ""
        return f"{self.type}{where}"


@dataclass(frozen=True)
class Proposition:
    """A claim about two situations t1, t2 of one query.

    Attributes:
        name: identifier (used by ``--proposition NAME``).
        goals: the query's goals; ``goal`` indexes the one the claim is about (G1).
        claim: ``probability_geq`` (P(G|order[0]) >= P(G|order[1])),
            ``likelihood_geq`` (same with L), ``entropy_not_lower`` (entropy at
            order[0] >= entropy at order[1], in the paper's form: the goal most
            probable at order[0] is at least as probable at order[1]).
        given: situation -> {feature: value}, fixed for every goal of that situation.
        equal_except: features that may differ between t1 and t2 (all others are
            equal, per goal); None: no equality constraint at all.
        order: the two situations in the claim's ``>=`` order.
        domain: keep feature values physical (see the module docstring).
        tolerance: a claim fails only by more than this (float64 rounding makes
            leaves of mathematically equal likelihood differ by ~1e-16).
    """

    name: str
    goals: tuple[GoalSpec, ...]
    claim: str
    given: Mapping[str, Mapping[str, float | bool | int]] = field(default_factory=dict)
    equal_except: tuple[str, ...] | None = ()
    goal: int = 0
    order: tuple[str, str] = ("t1", "t2")
    domain: bool = True
    tolerance: float = 1e-9
    description: str = ""

    def __post_init__(self) -> None:
        _validate(self)

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], source: str = "<proposition>") -> "Proposition":
        """Build from the declarative form (strict: unknown keys are errors)."""
        if not isinstance(d, Mapping):
            raise PropositionError(f"{source}: a proposition must be an object, got {type(d).__name__}")
        keys = {"name", "goals", "claim", "given", "equal_except", "goal", "order", "domain", "tolerance",
                "description"}
        unknown = sorted(set(d) - keys)
        if unknown:
            raise PropositionError(f"{source}: unknown key(s) {unknown}; known: {sorted(keys)}")
        for k in ("name", "goals", "claim"):
            if k not in d:
                raise PropositionError(f"{source}: missing key {k!r}")
        src = f"{source} ({d['name']})"
        goals = d["goals"]
        if isinstance(goals, (str, bytes)) or not isinstance(goals, Sequence):
            raise PropositionError(f"{src}: 'goals' must be a list of goal types or goal objects")
        specs = []
        for i, g in enumerate(goals):
            if isinstance(g, str):
                specs.append(GoalSpec(g))
            elif isinstance(g, Mapping) and "type" in g and set(g) <= {"type", "scenario", "goal_index", "prior"}:
                specs.append(GoalSpec(**g))
            else:
                raise PropositionError(f"{src}: goals[{i}] must be a goal type or an object with 'type' "
                                       "(and optional 'scenario', 'goal_index', 'prior')")
        ee = d.get("equal_except", ())
        for key, value in (("equal_except", ee), ("order", d.get("order", ("t1", "t2")))):
            if value is not None and (isinstance(value, (str, bytes)) or not isinstance(value, Sequence)
                                      or not all(isinstance(v, str) for v in value)):
                raise PropositionError(f"{src}: {key!r} must be a list of names, got {value!r}")
        for i, g in enumerate(specs):
            if g.goal_index is not None and (isinstance(g.goal_index, bool) or not isinstance(g.goal_index, int)):
                raise PropositionError(f"{src}: goals[{i}].goal_index must be an integer, got {g.goal_index!r}")
        goal = d.get("goal", 0)
        if isinstance(goal, bool) or not isinstance(goal, int):
            raise PropositionError(f"{src}: 'goal' must be an integer index into 'goals', got {goal!r}")
        try:
            return cls(name=str(d["name"]), goals=tuple(specs), claim=d["claim"], given=d.get("given", {}),
                       equal_except=None if ee is None else tuple(ee), goal=d.get("goal", 0),
                       order=tuple(d.get("order", ("t1", "t2"))), domain=d.get("domain", True),
                       tolerance=d.get("tolerance", 1e-9),
                       description=str(d.get("description", "")))
        except PropositionError as e:
            raise PropositionError(f"{source}: {e}") from None

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["goals"] = [asdict(g) for g in self.goals]
        d["given"] = {s: dict(v) for s, v in self.given.items()}
        return d


def _validate(p: Proposition) -> None:
    src = f"proposition {p.name!r}"
    if p.claim not in CLAIMS:
        raise PropositionError(f"{src}: claim {p.claim!r} is not one of {', '.join(CLAIMS)}")
    if not p.goals or len(p.goals) > MAX_GOALS:
        raise PropositionError(f"{src}: 'goals' must list 1 to {MAX_GOALS} goals, got {len(p.goals)}")
    for g in p.goals:
        if g.type not in GOAL_TYPES:
            raise PropositionError(f"{src}: unknown goal type {g.type!r} (known: {', '.join(GOAL_TYPES)})")
        if not (isinstance(g.prior, (int, float)) and math.isfinite(g.prior) and g.prior > 0):
            raise PropositionError(f"{src}: goal {g.type!r} has prior {g.prior!r}, expected a number > 0")
    if not isinstance(p.goal, int) or not 0 <= p.goal < len(p.goals):
        raise PropositionError(f"{src}: 'goal' = {p.goal!r} is not an index into its {len(p.goals)} goals")
    if not isinstance(p.tolerance, (int, float)) or not 0 <= p.tolerance < 1:
        raise PropositionError(f"{src}: tolerance {p.tolerance!r} must be a number in [0, 1)")
    if sorted(p.order) != sorted(SITUATIONS):
        raise PropositionError(f"{src}: 'order' must be ['t1', 't2'] or ['t2', 't1'], got {list(p.order)}")
    if not isinstance(p.given, Mapping) or set(p.given) - set(SITUATIONS):
        raise PropositionError(f"{src}: 'given' must map 't1'/'t2' to feature values")
    for sit, values in p.given.items():
        if not isinstance(values, Mapping):
            raise PropositionError(f"{src}: given.{sit} must be an object of feature values")
        for f, v in values.items():
            _check_value(src, f"given.{sit}.{f}", f, v)
    for f in p.equal_except or ():
        if f not in ALL_FEATURES:
            raise PropositionError(f"{src}: equal_except names unknown feature {f!r}")
    if p.equal_except is not None:
        t1, t2 = p.given.get("t1", {}), p.given.get("t2", {})
        clash = [f for f in set(t1) & set(t2) if f not in p.equal_except and float(t1[f]) != float(t2[f])]
        if clash:
            raise PropositionError(f"{src}: {clash} differ between t1 and t2 but are not in equal_except "
                                   "(the premises would be contradictory and the claim vacuously true)")


def _check_value(src: str, key: str, feature: str, v: Any) -> None:
    if feature not in ALL_FEATURES:
        raise PropositionError(f"{src}: {key}: unknown feature {feature!r}")
    kind = FEATURE_KIND[feature]
    if not isinstance(v, (int, float)) or not math.isfinite(v):
        raise PropositionError(f"{src}: {key} = {v!r} is not a finite number")
    if kind == "binary" and not (isinstance(v, bool) or v in (0, 1)):
        raise PropositionError(f"{src}: {key} = {v!r}: a binary feature takes true/false")
    if kind != "binary" and isinstance(v, bool):
        raise PropositionError(f"{src}: {key} = {v!r}: a {kind} feature takes a number, not true/false")
    if kind == "integer" and not float(v).is_integer():
        raise PropositionError(f"{src}: {key} = {v!r}: an integer feature takes a whole number")


def load_propositions(path: str | Path) -> list[Proposition]:
    """Propositions from a JSON (one object or a list) or TOML file (``[[proposition]]`` tables); at most
    :data:`MAX_FILE_BYTES` of UTF-8 text and :data:`MAX_PROPOSITIONS` propositions (PropositionError otherwise)."""
    path = Path(path)
    if not path.is_file():
        raise PropositionError(f"{path}: no such proposition file")
    if path.stat().st_size > MAX_FILE_BYTES:
        raise PropositionError(f"{path}: {path.stat().st_size} bytes is larger than a proposition file can be "
                               f"({MAX_FILE_BYTES} bytes)")
    try:
        text = path.read_text(encoding="utf-8")
        if path.suffix.lower() == ".toml":
            import tomllib

            data = tomllib.loads(text)
            data = data.get("proposition", data)
        else:
            data = json.loads(text)
    except ValueError as e:  # JSONDecodeError, TOMLDecodeError and UnicodeDecodeError are ValueErrors
        raise PropositionError(f"{path}: cannot parse: {e}") from None
    except RecursionError:
        raise PropositionError(f"{path}: cannot parse: nested too deeply to be a proposition file") from None
    items = data if isinstance(data, list) else [data]
    if len(items) > MAX_PROPOSITIONS:
        raise PropositionError(f"{path}: {len(items)} propositions; a file holds at most {MAX_PROPOSITIONS}")
    return [Proposition.from_dict(d, f"{path}[{i}]") for i, d in enumerate(items)]


# --------------------------------------------------------------------- the paper's
PAPER_PROPOSITIONS: tuple[Proposition, ...] = (
    Proposition(
        name="entropy_oncoming_occluded",
        description=("straight-on vs exit-left: if oncoming-vehicle-missing is true, the goal entropy is not "
                     "lower than when it is false, all other features equal"),
        goals=(GoalSpec("straight-on"), GoalSpec("exit-left")), claim="entropy_not_lower",
        given={"t1": {"oncoming_vehicle_missing": True}, "t2": {"oncoming_vehicle_missing": False}},
        equal_except=("oncoming_vehicle_missing",)),
    Proposition(
        # The paper's text: enter-right is at least as probable when the oncoming lanes are
        # occluded (t1) as when they are visible and empty (t2); its printed formula has the
        # inequality the other way round. We implement the text (order t1 >= t2).
        name="enter_right_oncoming_occluded",
        description=("a vehicle stopped at a junction, straight in its lane: enter-right is at least as probable "
                     "with the oncoming lanes occluded as with them visible and empty"),
        goals=(GoalSpec("enter-right"), GoalSpec("enter-left"), GoalSpec("straight-on")),
        claim="probability_geq",
        given={"t1": {"speed": 0.0, "angle_in_lane": 0.0, "target_1s_occluded": False,
                      "oncoming_vehicle_missing": True},
               "t2": {"speed": 0.0, "angle_in_lane": 0.0, "target_1s_occluded": False,
                      "oncoming_vehicle_missing": False, "oncoming_vehicle_dist": 100.0,
                      "oncoming_vehicle_speed": 20.0}},
        equal_except=("oncoming_vehicle_missing", "oncoming_vehicle_dist", "oncoming_vehicle_speed")),
    Proposition(
        name="exit_number_occluded",
        description=("exit-roundabout at path-to-goal-length 50 m and angle-in-lane 0: the likelihood with the "
                     "exit number missing is not lower than with exit number 4 known"),
        goals=(GoalSpec("exit-roundabout"),), claim="likelihood_geq",
        given={"t1": {"path_to_goal_length": 50.0, "angle_in_lane": 0.0, "exit_number_missing": True},
               "t2": {"path_to_goal_length": 50.0, "angle_in_lane": 0.0, "exit_number": 4,
                      "exit_number_missing": False}},
        equal_except=("exit_number_missing",)),
)

# The paper's verdicts on its trained OGRIT model (its Verification section).
PAPER_VERDICTS: Mapping[str, str] = {"entropy_oncoming_occluded": "verified",
                                     "enter_right_oncoming_occluded": "counterexample",
                                     "exit_number_occluded": "verified"}


def proposition_by_name(name: str) -> Proposition:
    for p in PAPER_PROPOSITIONS:
        if p.name == name:
            return p
    raise PropositionError(f"unknown proposition {name!r}; the paper's are: "
                           f"{', '.join(p.name for p in PAPER_PROPOSITIONS)} (or give a .json/.toml file)")
