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
``connect_grace`` seconds (default 120) from the first cull tick that finds it without a
page, and a kernel whose page has closed ``cull_idle_timeout`` seconds from the first tick
that finds it without a page; after that Jupyter Server's own rule decides for a closed
page's kernel (no activity for ``cull_idle_timeout``, not busy unless ``cull_busy``, no
connection unless ``cull_connected``). A closed page's kernel thus ends about
``cull_idle_timeout`` to ``cull_idle_timeout + 2 cull_interval`` seconds after the page
closed (``connect_grace`` if the page closed within one tick of opening).

A kernel that no page ever connected to (a ``GET`` whose client never opened the kernel's
websocket, such as ``curl``) is shut down once ``connect_grace`` seconds have passed since
the first tick that found it without a page and not busy (a kernel still running the
notebook for its page is busy), whatever its last activity.

**A cap on kernels**: ``max_kernels`` (0: no cap) bounds the kernels running or starting,
warm pool included. A page asking for a kernel past the cap gets HTTP 503 (the class
template's "the class is full" page, :class:`ClassFullError`) instead of a new kernel; a
warm-pool refill past the cap fails the same way, and every cull tick drops failed pool
entries and refills the pools while there is room.

Voila imports this class by name (``VoilaConfiguration.multi_kernel_manager_class``);
nothing else in graspviz imports it.
"""

from __future__ import annotations

import time

from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager
from tornado.web import HTTPError
from traitlets import Float, Int

__all__ = ["FULL_REASON", "ClassFullError", "ClassKernelManager"]

#: The reason phrase of the 503 answer (the template's error page shows its own text).
FULL_REASON = "The class is full"


class ClassFullError(HTTPError):
    """HTTP 503: the server runs ``max_kernels`` kernels, so no new one starts."""

    def __init__(self, max_kernels: int) -> None:
        super().__init__(503, f"the class is full: {max_kernels} kernel(s) running, the "
                         f"cap (--max-kernels)", reason=FULL_REASON)
        self.max_kernels = max_kernels


class ClassKernelManager(AsyncMappingKernelManager):
    """``AsyncMappingKernelManager`` whose culler spares a kernel handed to a page until
    the page has had ``connect_grace`` seconds to connect."""

    connect_grace = Float(120.0, config=True, help="Seconds a kernel that no page has "
                          "connected to yet is spared by the culler; then it is shut down.")
    max_kernels = Int(0, config=True, help="Most kernels running or starting, warm pool "
                      "included (0: no cap); past it a page gets HTTP 503.")

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.unconnected_since: dict[str, float] = {}  # kernel id -> monotonic seconds
        self.ever_connected: set[str] = set()  # kernels a tick saw with a page
        self.starting = 0  # kernels whose start is under way
        self.refused = 0  # kernel starts refused at the cap
        self.peak = 0  # most kernels running or starting at once

    def kernel_count(self) -> int:
        """Kernels running or starting (the count the cap bounds)."""
        return len(self.list_kernel_ids()) + self.starting

    async def start_kernel(self, *args, **kwargs) -> str:
        """Start a kernel unless ``max_kernels`` are running or starting
        (:class:`ClassFullError`, HTTP 503). Restarts (an existing ``kernel_id``) are not
        counted as new."""
        new = kwargs.get("kernel_id") is None or kwargs["kernel_id"] not in self
        if new and self.max_kernels and self.kernel_count() >= self.max_kernels:
            self.refused += 1
            self.log.warning("graspviz class: the class is full (%d kernels, the cap): "
                             "refused a new kernel (%d refused so far)", self.max_kernels,
                             self.refused)
            raise ClassFullError(self.max_kernels)
        self.starting += new
        self.peak = max(self.peak, self.kernel_count())
        try:
            return await super().start_kernel(*args, **kwargs)
        finally:
            self.starting -= new

    async def cull_kernels(self) -> None:
        """Jupyter Server's cull tick, then the warm pools refilled while there is room.

        A kernel waiting in a warm pool has no page yet, and none is due: its wait for a
        page starts when Voila hands it to one, so what earlier ticks saw of it (while it
        started, before its pool entry was ready) is forgotten first.
        """
        for kernel_id in self.pooled():
            self._forget(kernel_id)
        await super().cull_kernels()
        self.refill_pools()

    def pooled(self) -> list[str]:
        """The kernels waiting in Voila's warm pools (none without preheating)."""
        out = []
        for pool in getattr(self, "_pools", {}).values():
            for task in pool:
                if task.done() and not task.cancelled() and task.exception() is None:
                    out.append(task.result().get("kernel_id"))
        return out

    def refill_pools(self) -> None:
        """Drop the warm-pool entries whose start failed (at the cap) and refill each pool
        that is short, if the cap leaves room for all it misses."""
        pools = getattr(self, "_pools", None)  # Voila's VoilaKernelManager (preheating)
        if not pools:
            return
        for name, pool in pools.items():
            for task in [t for t in pool if t.done() and (t.cancelled() or t.exception())]:
                pool.remove(task)
            configs = getattr(self, "kernel_pools_config", {})
            config = configs.get(name, configs.get("default", {}))
            missing = config.get("pool_size", 0) - len(pool)
            room = (self.max_kernels - self.kernel_count()) if self.max_kernels else missing
            if 0 < missing <= room:
                self.fill_if_needed(delay=0, notebook_name=name)

    async def cull_kernel_if_idle(self, kernel_id: str) -> None:
        """Cull ``kernel_id`` if Jupyter Server's rule holds and no page has been connected
        to it for long enough (as seen by this and earlier ticks)."""
        if kernel_id not in self:
            self._forget(kernel_id)
            return
        model = self.kernel_model(kernel_id)
        if model.get("connections", 0):
            self.unconnected_since.pop(kernel_id, None)
            self.ever_connected.add(kernel_id)
        else:
            since = self.unconnected_since.setdefault(kernel_id, time.monotonic())
            if kernel_id not in self.ever_connected:
                if model.get("execution_state") in ("busy", "starting"):
                    # still running the notebook for its page (a lesson without a warm
                    # kernel): the page cannot connect before it is served
                    self.unconnected_since[kernel_id] = time.monotonic()
                    return
                if time.monotonic() - since < self.connect_grace:
                    return
                self.log.info("graspviz class: culling kernel %s: no page connected to it "
                              "in %.0f s", kernel_id, self.connect_grace)
                await self.shutdown_kernel(kernel_id)
                self._forget(kernel_id)
                return
            if time.monotonic() - since < self.cull_idle_timeout:
                return
        await super().cull_kernel_if_idle(kernel_id)
        if kernel_id not in self:
            self._forget(kernel_id)

    def _forget(self, kernel_id: str) -> None:
        self.unconnected_since.pop(kernel_id, None)
        self.ever_connected.discard(kernel_id)
