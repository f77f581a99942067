"""The OGRIT recognizer: goal recognition with interpretable trees under occlusion.

Pure Python (numpy, shapely, sumolib to read ``.net.xml``); never starts SUMO.
"""
