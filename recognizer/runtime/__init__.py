"""How the project's work runs on the machine: worker processes that exit with their parent
(:mod:`recognizer.runtime.processes`), for the experiments' process pools and the LSTM's
training processes alike, and scratch folders that a killed process does not leave behind
(:mod:`recognizer.runtime.scratch`)."""

from recognizer.runtime.processes import PARENT_POLL, die_with_parent
from recognizer.runtime.scratch import alive, scratch_folder, sweep_scratch

__all__ = ["PARENT_POLL", "alive", "die_with_parent", "scratch_folder", "sweep_scratch"]
