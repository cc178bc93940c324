"""The view layer: the only part of graspviz that imports meshcat / ipywidgets / anywidget.

* :class:`Viewer` draws a :class:`graspviz.scene.Scene` incrementally and frames it.
* :class:`LessonPanel` is the one base of every panel (view toolbar, Save HTML, error
  area, layout rule, exercise slot, slider helper), :mod:`.lesson_panel`.
* :class:`App` is the widget panel bound to a controller, built from sections
  (:mod:`.sections`, :mod:`.joints`); ``App(controller, sections=LESSON_01)`` is lesson
  01's panel, the full App is for free play.
* :class:`MeshcatWidget` is meshcat's viewer as a notebook widget (used by ``Viewer``).
* :mod:`.lessons` holds the panels of one lesson each; :mod:`.exercises` puts each
  lesson's exercise (answer widgets on its checker) in its panel's exercise slot.
"""

from .lesson_panel import LessonPanel
from .panel import LESSON_01, LESSON_02, LESSON_03, SECTIONS, App
from .viewer import Viewer
from .widget import MeshcatWidget

__all__ = ["LESSON_01", "LESSON_02", "LESSON_03", "SECTIONS", "App", "LessonPanel",
           "MeshcatWidget", "Viewer"]
