"""The kernel manager of ``graspviz class``: Jupyter Server's, with one race closed.

Voila's warm pool (``preheat_kernel``) runs the notebook in a kernel long before a student
asks for it, and Jupyter Server's culler measures idleness from a kernel's *last
activity*. A warm kernel is protected while it sits in the pool, but once Voila hands it to
a page it has been "idle" since the notebook finished, and no page is connected yet: the
page still has to load its scripts (seconds, under a class's load) before it opens the
kernel's websocket. A cull tick in that window shuts the kernel down under the student's
page (observed: ``Culling 'idle' kernel ... with 0 connections due to 29 seconds of
inactivity`` right after ``Using pre-heated kernel``, then ``Kernel never reached an
'alive' state``).

:class:`ClassKernelManager` therefore culls a kernel only when it has had no page
connected for ``cull_idle_timeout`` seconds as the culler sees it (counted from the first
tick that finds it unconnected), *and* Jupyter Server's own rule holds (no activity for as
long, not busy unless ``cull_busy``, no connection unless ``cull_connected``). A closed
page's kernel still ends within about ``cull_idle_timeout + 2 cull_interval`` seconds.
Voila imports this class by name (``VoilaConfiguration.multi_kernel_manager_class``);
nothing else in graspviz imports it.
"""

from __future__ import annotations

import time

from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager

__all__ = ["ClassKernelManager"]


class ClassKernelManager(AsyncMappingKernelManager):
    """``AsyncMappingKernelManager`` whose culler spares a kernel handed to a page until
    the page has had ``cull_idle_timeout`` seconds to connect."""

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.unconnected_since: dict[str, float] = {}  # kernel id -> monotonic seconds

    async def cull_kernel_if_idle(self, kernel_id: str) -> None:
        """Cull ``kernel_id`` if Jupyter Server's rule holds and no page has been connected
        to it for ``cull_idle_timeout`` seconds (as seen by this and earlier ticks)."""
        if kernel_id not in self:
            self.unconnected_since.pop(kernel_id, None)
            return
        if self.kernel_model(kernel_id).get("connections", 0):
            self.unconnected_since.pop(kernel_id, None)
        else:
            since = self.unconnected_since.setdefault(kernel_id, time.monotonic())
            if time.monotonic() - since < self.cull_idle_timeout:
                return
        await super().cull_kernel_if_idle(kernel_id)
        if kernel_id not in self:
            self.unconnected_since.pop(kernel_id, None)
