"""Goal-recognition models as plugins: one file a model, one decorator to register it.

Built in: ``ogrit``, ``ogrit_oracle`` (:mod:`~recognizer.models.ogrit`), ``grit``
(:mod:`~recognizer.models.grit`), ``grit_unaware`` (:mod:`~recognizer.models.unaware`: ignores
occlusion, reads the features as the ego sees them), ``lstm`` (:mod:`~recognizer.models.lstm`, needs torch to fit
or predict) and ``igp2`` (:mod:`~recognizer.models.igp2`, inverse planning). Every model
implements :class:`~recognizer.models.base.GoalRecognitionModel`; see
:mod:`~recognizer.models.registry` for registering your own.

>>> model = make_model("ogrit", ccp_alpha=1e-4)          # doctest: +SKIP
>>> model.fit(train).save("ogrit.json")                   # doctest: +SKIP
>>> load_model("ogrit.json").predict_proba(test)          # doctest: +SKIP
"""

from __future__ import annotations

from recognizer.models import ogrit, grit, unaware, lstm, igp2  # noqa: F401, I001  (built-in models register on import, in this order)
from recognizer.models.base import (UNSEEN_LIKELIHOOD, GoalRecognitionModel, ModelError, ModelFileError,
                                    NotFittedError, Posterior, SearchSpace, normalise_groups, row_priors,
                                    scenario_priors, show_progress, training_progress)
from recognizer.models.files import load_model, model_from_dict, read_model_json
from recognizer.models.registry import (PluginError, available_models, built_in_models, load_plugins, make_model,
                                        model_class, register_model)
from recognizer.models.trees import TreeModel

__all__ = ["GoalRecognitionModel", "ModelError", "ModelFileError", "NotFittedError", "PluginError", "Posterior",
           "SearchSpace", "UNSEEN_LIKELIHOOD", "available_models", "built_in_models", "load_model", "load_plugins",
           "make_model", "model_class", "model_from_dict", "normalise_groups", "read_model_json", "register_model",
           "row_priors", "scenario_priors", "show_progress", "TreeModel", "training_progress"]
