"""Runtime: the generated C, compiled and called from Python."""

from nnosc.runtime.robot import Robot, load

__all__ = ["Robot", "load"]
