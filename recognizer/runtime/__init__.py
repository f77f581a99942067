"""How the project's work runs on the machine: worker processes that exit with their parent
(:mod:`recognizer.runtime.processes`), for the experiments' process pools and the LSTM's
training processes alike."""

from recognizer.runtime.processes import PARENT_POLL, die_with_parent

__all__ = ["PARENT_POLL", "die_with_parent"]
