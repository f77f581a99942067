"""ogrit-sim: a closed-loop SUMO testbed for goal recognition under occlusion.

Importing this package never starts SUMO and never needs ``SUMO_HOME``; the SUMO
binaries are looked up lazily by :mod:`ogrit_sim.sumo_home`.
"""

__version__ = "0.1.0"
