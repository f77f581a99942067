"""The SUMO networks: building them from their sources, importing OpenDRIVE, comparing them.

* :mod:`~ogrit_sim.networks.build`: ``networks/src/NAME`` -> ``networks/NAME.net.xml`` with
  netconvert, and :func:`import_opendrive` for a user's own map (in its own frame).
* :mod:`~ogrit_sim.networks.topology`: routes through a network's lane graph, and the junction
  links on which cars overlap unguarded (:func:`~ogrit_sim.networks.topology.unguarded_overlaps`).
* :mod:`~ogrit_sim.networks.coverage`: two networks compared lane by lane (fidelity).
"""

from __future__ import annotations

from ogrit_sim.networks.build import (available_sources, build_network, DanglingLinkWarning, import_opendrive,
                                     UnguardedOverlapWarning)

__all__ = ["available_sources", "build_network", "DanglingLinkWarning", "import_opendrive", "UnguardedOverlapWarning"]
