"""One closed-loop episode as an independent job: what it depends on, where its result lives, how it runs.

An :class:`EpisodeJob` names everything an episode's result depends on (scenario, case, agents,
occlusion level, policy, seed, the model file's hash, the settings and a digest of the testbed's
code and inputs: the environment package, the scenario file and the network). Its result is one
small JSON file, written atomically by the process that ran it (:func:`run_episode_job`, a
module-level function: it maps over :func:`experiments.executors.make_executor`'s local pool or
Ray alike); a rerun skips every job whose file holds the same key, so a sweep resumes where it
stopped and never loses finished episodes. Each worker process keeps its environments (one per
scenario, case, agents, level and model) and the loaded models between jobs.

The episode: ``env.reset(seed=seed)``; every decision the policy acts on the scene (privileged
scenes are built for every policy, so that ``oracle_visible``'s decision in the same scene can be
compared with the policy's: a *false go* is a deciding step at which the policy goes while
``oracle_visible`` would yield, a *false yield* the reverse); the episode ends ``END_AFTER_CLEARING``
after the ego has left its junction, on a collision, or after ``max_episode_seconds``.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

FORMAT = 2  # of an episode file
END_AFTER_CLEARING = 2.0  # [s] an episode ends this long after the ego has cleared its junction


@dataclass(frozen=True)
class Settings:
    """What every episode of a sweep shares: warm-up [s], the ego's time limit [s], decision period [s]."""

    warmup: float = 20.0
    max_episode_seconds: float = 40.0
    decision_period: float = 0.2
    recordings: str | None = None  # replay: the recordings folder


@dataclass(frozen=True)
class EpisodeJob:
    """One episode (see the module docstring); ``model_path`` for ``recognizer:`` policies, ``slot``
    (replay) the index of the ego's slot in the scenario's recordings."""

    out: str
    scenario: str
    case: str
    agents: str
    level: str
    policy: str
    seed: int
    settings: Settings
    model_path: str | None = None
    model_sha: str | None = None

    @property
    def path(self) -> Path:
        return episode_path(Path(self.out), self.scenario, self.case, self.agents, self.level, self.policy, self.seed)

    def key(self) -> dict[str, Any]:
        return {"format": FORMAT, "settings": asdict(self.settings), "model_sha256": self.model_sha,
                "testbed": testbed_digest(self.scenario), "end_after_clearing": END_AFTER_CLEARING}


def policy_slug(policy: str) -> str:
    """The folder name of a policy (``recognizer:ogrit@0.4`` -> ``recognizer_ogrit_at_0.4``)."""
    return policy.replace(":", "_").replace("@", "_at_").replace("/", "_").replace("\\\\", "_")


def episode_path(out: Path, scenario: str, case: str, agents: str, level: str, policy: str, seed: int) -> Path:
    return Path(out) / "episodes" / scenario / case / agents / level / policy_slug(policy) / f"{seed}.json"


def file_sha(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]


@lru_cache(maxsize=16)
def testbed_digest(scenario: str) -> str:
    """A digest of what every episode's result depends on beyond its job: the environment's code,
    the scenario file and its network."""
    import ogrit_sim.env
    from recognizer.scenario import load_scenario

    h = hashlib.sha256()
    for p in sorted(Path(ogrit_sim.env.__file__).parent.glob("*.py")):
        h.update(p.read_bytes())
    sc = load_scenario(scenario)
    h.update(Path(sc.source).read_bytes())
    h.update(Path(sc.network_path).read_bytes())
    return h.hexdigest()[:16]


def is_done(job: EpisodeJob) -> bool:
    """The job's file exists and holds its key (a missing, torn or stale file: run it again)."""
    try:
        return json.loads(job.path.read_text(encoding="utf-8")).get("key") == job.key()
    except (OSError, ValueError):
        return False


# --------------------------------------------------------------------------- running (in worker processes)

_ENVS: dict[tuple, Any] = {}
_MODELS: dict[str, Any] = {}


def _model(path: str | None):
    if path is None:
        return None
    if path not in _MODELS:
        from recognizer.models import load_model

        _MODELS[path] = load_model(path)
    return _MODELS[path]


def _env(job: EpisodeJob, recording=None):
    """The worker's environment for the job's (scenario, case, agents, level, model); one at a time
    (libsumo runs one simulation per process: the previous one is closed)."""
    key = (job.scenario, job.case, job.agents, job.level, job.model_path, job.settings)
    env = _ENVS.get(key)
    if env is None or job.agents == "replay":
        for other in _ENVS.values():
            other.close()
        _ENVS.clear()
        env = _ENVS[key] = episode_env(job, _model(job.model_path), recording)
    return env


def episode_env(job: EpisodeJob, model=None, recording=None):
    """A new environment of the job's episode (scenario, case, agents, level, settings) with the
    recognizer ``model`` (the job's model loaded, for ``recognizer:`` policies) and, for replay, the
    ``(recording, slot)`` of :func:`experiments.closed_loop.replay.slot_for`: what the sweep runs the
    episode in, and what ``ogrit-sim view --episode`` runs it again in."""
    from ogrit_sim.env import GoalRecognitionEnv

    s = job.settings
    return GoalRecognitionEnv(job.scenario, case=job.case, agents=job.agents, occlusion=job.level,
                              warmup=s.warmup, max_episode_seconds=s.max_episode_seconds,
                              decision_period=s.decision_period, model=model, recognize="junction",
                              end_after_clearing=END_AFTER_CLEARING, recording=recording)


def run_episode(env, policy, seed: int) -> dict[str, Any]:
    """One episode of ``policy`` in ``env`` from ``reset(seed=seed)``: its record (the environment's
    episode record plus the decision counts)."""
    import numpy as np

    from ogrit_sim.env import parse_policy

    reference = parse_policy("oracle_visible")
    policy.reset()
    env.reset(seed=seed)
    n = deciding = false_go = false_yield = 0
    done, info = False, {}
    while not done:
        scene = env.scene(privileged=True)
        stop = policy.stop_point(scene)
        if policy.deciding(scene):
            deciding += 1
            ref = reference.yields(scene) if policy.name != reference.name else stop is not None
            false_go += int(ref and stop is None)
            false_yield += int(stop is not None and not ref)
        _, _, term, trunc, info = env.step(np.array([policy.acceleration(scene, stop)], np.float32))
        n += 1
        done = term or trunc
    rec = dict(info["episode"])
    rec["decisions"] = {"total": n, "deciding": deciding, "false_go": false_go, "false_yield": false_yield}
    return rec


def run_episode_job(job: EpisodeJob) -> str:
    """Run ``job`` unless its file is up to date; writes the file; returns its path."""
    from ogrit_sim.env import parse_policy
    from recognizer.atomic import write_json

    if is_done(job):
        return str(job.path)
    recording = None
    if job.agents == "replay":
        from experiments.closed_loop.replay import slot_for

        recording = slot_for(job)
    import time

    env = _env(job, recording)
    c0 = time.process_time()
    rec = run_episode(env, parse_policy(job.policy), job.seed)
    rec["cpu_s"] = round(time.process_time() - c0, 3)  # the episode's CPU time (not in closed_loop.json)
    rec.update({"scenario": job.scenario, "case": job.case, "agents": job.agents, "level": job.level,
                "policy": job.policy, "seed": job.seed, "key": job.key()})
    job.path.parent.mkdir(parents=True, exist_ok=True)
    write_json(job.path, rec)
    return str(job.path)


def close_environments() -> None:
    """Close the worker's environments (tests, and the inline executor when the sweep ends)."""
    for env in _ENVS.values():
        env.close()
    _ENVS.clear()


__all__ = ["EpisodeJob", "Settings", "episode_env", "episode_path", "policy_slug", "run_episode", "run_episode_job", "is_done",
           "testbed_digest", "file_sha", "close_environments", "END_AFTER_CLEARING", "FORMAT"]
