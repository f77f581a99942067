"""ogrit-sim: a closed-loop SUMO testbed for goal recognition under occlusion.

Importing this package never starts SUMO and never needs ``SUMO_HOME``; the SUMO
binaries are looked up lazily by :mod:`ogrit_sim.bridge.sumo_home`.
"""

from recognizer import moved as _moved

_moved.install()  # the 0.1 module paths (ogrit_sim.sim, ...) import for one more release, with a DeprecationWarning

__version__ = "0.2.0"
