"""whichone: find out which object a person means, asking as few questions as possible."""

from whichone.planners import Plan, Problem, make, registered
from whichone.scene import Request, Scene, SceneObject
from whichone.scene_io import load_scene, parse_scene, scene_from_data

__all__ = [
    "Plan", "Problem", "Request", "Scene", "SceneObject", "load_scene", "make", "parse_scene",
    "registered", "scene_from_data",
]
__version__ = "0.1.0"
