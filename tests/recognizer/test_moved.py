"""The 0.1 module paths still import for one release: with a DeprecationWarning, as the very module."""

import importlib
import subprocess
import sys

import pytest

from recognizer.moved import MOVED


@pytest.mark.parametrize("old,new", sorted(MOVED.items()))
def test_every_old_path_points_at_a_module_that_exists(old, new):
    assert importlib.util.find_spec(new) is not None, new
    assert old not in {new} and old.split(".")[0] == new.split(".")[0]


def test_an_old_import_warns_and_gives_the_same_module():
    code = ("import warnings\n"
            "warnings.simplefilter('error', DeprecationWarning)\n"
            "try:\n"
            "    import ogrit_sim.sim\n"
            "except DeprecationWarning as w:\n"
            "    print('warned:', w)\n"
            "warnings.simplefilter('ignore', DeprecationWarning)\n"
            "from ogrit_sim.sim import Simulation\n"
            "from ogrit_sim.bridge import Simulation as New\n"
            "from recognizer.tree import OcclusionAwareTree\n"
            "from recognizer.trees import OcclusionAwareTree as NewTree\n"
            "print(Simulation is New, OcclusionAwareTree is NewTree)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True).stdout
    assert "warned: ogrit_sim.sim moved to ogrit_sim.bridge.simulation" in out
    assert out.strip().endswith("True True")


def test_the_new_paths_do_not_warn():
    code = ("import warnings\nwarnings.simplefilter('error', DeprecationWarning)\n"
            "import recognizer.map, recognizer.goals, recognizer.occlusion, recognizer.features, recognizer.trees\n"
            "import ogrit_sim.bridge, ogrit_sim.env, experiments.data\nprint('ok')\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
