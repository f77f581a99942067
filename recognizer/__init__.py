"""The OGRIT recognizer: goal recognition with interpretable trees under occlusion.

Pure Python (numpy, shapely, sumolib to read ``.net.xml``); never starts SUMO. Subpackages, bottom
to top: the data model here (:mod:`~recognizer.scenario`, :mod:`~recognizer.frame`,
:mod:`~recognizer.schema`, :mod:`~recognizer.samples`, :mod:`~recognizer.errors`,
:mod:`~recognizer.paths`, :mod:`~recognizer.atomic`, :mod:`~recognizer.angles`), then
:mod:`recognizer.map`, :mod:`recognizer.goals`, :mod:`recognizer.occlusion` (with its compiled
:mod:`~recognizer.occlusion.kernels`), :mod:`recognizer.features`, :mod:`recognizer.trees`,
:mod:`recognizer.baselines`, :mod:`recognizer.models`, :mod:`recognizer.verification`, and on top
:mod:`~recognizer.pipeline` (the online :class:`~recognizer.pipeline.Recognizer`) and
:mod:`~recognizer.plotting`. :mod:`recognizer.synthetic` holds test and benchmark inputs.
"""

from recognizer import moved as _moved

_moved.install()  # the 0.1 module paths import for one more release, with a DeprecationWarning
