"""The view layer: the only part of graspviz that imports meshcat / ipywidgets / anywidget.

* :class:`Viewer` draws a :class:`graspviz.scene.Scene` incrementally.
* :class:`App` is the widget panel bound to a controller.
* :class:`MeshcatWidget` is meshcat's viewer as a notebook widget (used by ``Viewer``).
"""

from .panel import App
from .viewer import Viewer
from .widget import MeshcatWidget

__all__ = ["App", "MeshcatWidget", "Viewer"]
