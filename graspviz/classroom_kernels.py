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

:class:`ClassKernelManager` therefore gives a kernel that no page has connected to yet
``connect_grace`` seconds (default 120, at least ``cull_idle_timeout``) from the first
cull tick that finds it without a page, and a kernel whose page has closed
``cull_idle_timeout`` seconds from the first tick that finds it without a page; after that
Jupyter Server's own rule decides (no activity for ``cull_idle_timeout``, not busy unless
``cull_busy``, no connection unless ``cull_connected``). A closed page's kernel thus ends
about ``cull_idle_timeout`` to ``cull_idle_timeout + 2 cull_interval`` seconds after the
page closed (``connect_grace`` if the page closed within one tick of opening).
Voila imports this class by name (``VoilaConfiguration.multi_kernel_manager_class``);
nothing else in graspviz imports it.
"""

from __future__ import annotations

import time

from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager
from traitlets import Float

__all__ = ["ClassKernelManager"]


class ClassKernelManager(AsyncMappingKernelManager):
    """``AsyncMappingKernelManager`` whose culler spares a kernel handed to a page until
    the page has had ``connect_grace`` seconds to connect."""

    connect_grace = Float(120.0, config=True, help="Seconds a kernel that no page has "
                          "connected to yet is spared by the culler (at least "
                          "cull_idle_timeout).")

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.unconnected_since: dict[str, float] = {}  # kernel id -> monotonic seconds
        self.ever_connected: set[str] = set()  # kernels a tick saw with a page

    async def cull_kernel_if_idle(self, kernel_id: str) -> None:
        """Cull ``kernel_id`` if Jupyter Server's rule holds and no page has been connected
        to it for long enough (as seen by this and earlier ticks)."""
        if kernel_id not in self:
            self._forget(kernel_id)
            return
        if self.kernel_model(kernel_id).get("connections", 0):
            self.unconnected_since.pop(kernel_id, None)
            self.ever_connected.add(kernel_id)
        else:
            since = self.unconnected_since.setdefault(kernel_id, time.monotonic())
            wait = self.cull_idle_timeout
            if kernel_id not in self.ever_connected:
                wait = max(wait, self.connect_grace)
            if time.monotonic() - since < wait:
                return
        await super().cull_kernel_if_idle(kernel_id)
        if kernel_id not in self:
            self._forget(kernel_id)

    def _forget(self, kernel_id: str) -> None:
        self.unconnected_since.pop(kernel_id, None)
        self.ever_connected.discard(kernel_id)
