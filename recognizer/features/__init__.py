"""Queries and features: the one query builder, base and indicator features, query contexts.

* :mod:`~recognizer.features.queries`: :class:`QueryBuilder`, the one path from a Frame stream to
  query rows, shared by the online recognizer and offline extraction (visibility memory, goals,
  features, rows).
* :mod:`~recognizer.features.extractor`: :class:`FeatureExtractor`, the paper's base features
  and the indicator features (definitions and units in its docstring).
* :mod:`~recognizer.features.scene_rows`: per-frame rows of the traffic the features read.
* :mod:`~recognizer.features.context`: :class:`QueryContext`, what a model that needs more than
  the rows gets (the map, the target's observed track, the ego's view).
* :mod:`~recognizer.features.warmup`: :func:`warm_up`, filling the static map caches.
"""

from __future__ import annotations

from recognizer.features.context import ContextError, ObservedTrack, QueryContext, QueryInfo
from recognizer.features.extractor import FeatureError, FeatureExtractor
from recognizer.features.queries import Query, query_samples, QueryBuilder, QueryError, visible_at
from recognizer.features.warmup import warm_up

__all__ = ["ContextError", "ObservedTrack", "QueryContext", "QueryInfo", "FeatureError", "FeatureExtractor", "Query",
           "query_samples", "QueryBuilder", "QueryError", "visible_at", "warm_up"]
