"""GRIT-unaware: the recognizer that ignores occlusion (``grit_unaware``), the stress tests' lower bound.

Trees as OGRIT-Oracle's (one per goal type, shared across scenarios, OGRIT's chosen lambda),
trained on every base feature's true value and **no indicators**, as a GRIT-style recognizer
would be trained on fully observed data. At prediction time it reads the possibly-missing
features *as the ego sees them* (the ``seen_*`` columns, :data:`recognizer.schema.SEEN_FEATURES`):
a vehicle in front or an oncoming vehicle hidden from the ego is simply absent (the default
distance and speed), the exit number is judged from the first state the ego saw, the heading
change of a target not seen 1 s ago is 0. Nothing is masked, so every tree can use every
feature; what occlusion hides is silently wrong instead of known to be missing. It therefore
needs a table made by the query builder (extraction, the online recognizer), which holds the
as-seen columns.

On unoccluded data (every ``seen_f == f``) it is OGRIT-Oracle without indicators; the stress
tests compare it with OGRIT where occluders hide vehicles.
"""

from __future__ import annotations

import copy

import numpy as np

from recognizer.models.base import ModelError, SearchSpace
from recognizer.models.registry import register_model
from recognizer.models.trees import OGRIT_SHARED, TreeModel
from recognizer.samples import Samples
from recognizer.schema import BASE_FEATURES, INDICATOR_FEATURES, POSSIBLY_MISSING, seen_name


@register_model("grit_unaware")
class GRITUnaware(TreeModel):
    """Trees over every base feature, trained on true values, applied to the as-seen values
    (see the module docstring)."""

    default_features = BASE_FEATURES
    restrict_missing = False

    @classmethod
    def search_space(cls) -> SearchSpace:
        return OGRIT_SHARED

    def validate_params(self) -> None:
        super().validate_params()
        bad = [f for f in self.feature_list if f in INDICATOR_FEATURES]
        if bad:
            raise ModelError(f"grit_unaware ignores occlusion: it reads no indicators, got {bad}")

    reads_true_values = False
    """True on :meth:`reading_true_values`'s twin: the trees read every feature's true value."""

    def reading_true_values(self) -> "GRITUnaware":
        """The same trees reading every feature's *true* value instead of the as-seen one.

        Scored against this model on the same queries, it measures what the values occlusion
        hides are worth to a tree recognizer (the stress sweep's ``hidden_information``): if the
        twin is no better, knowing the hidden values does not help these trees, and no
        occlusion-aware recognizer can gain much over ignoring occlusion there."""
        twin = copy.copy(self)
        twin.reads_true_values = True
        return twin

    def inputs(self, samples: Samples) -> np.ndarray:
        """The feature rows with each possibly-missing feature replaced by its as-seen column
        (the true columns on :meth:`reading_true_values`'s twin)."""
        if self.reads_true_values:
            return samples.matrix(self.feature_list)
        if not samples.has_seen:
            raise ModelError(f"grit_unaware reads the features as the ego sees them (the seen_* columns), which "
                             f"{samples.source} lacks: use a table made by extraction or the online recognizer")
        feats = self.feature_list
        return samples.matrix([seen_name(f) if f in POSSIBLY_MISSING else f for f in feats])
