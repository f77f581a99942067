"""Planning libraries of the baselines that are not trees (IGP2's inverse planning).

The baselines' model classes live in :mod:`recognizer.models` like every model.
"""
