"""Stage "warp": seed 001 B's contact warping from a known mug to the controller's mug.

Inputs it reads: the source (``warp_source``, a name of
:func:`graspviz.warping.mug_family`) and its grasp (``warp_grasp``, a grasp type of
:func:`graspviz.warping.reference_grasps`), both its own inputs, and the controller's
object, which must be a mug (the target), at its pose. The stage applies only when the
object is a mug: warping transfers contacts within one category.

The source mug is shown beside the target, ``SOURCE_OFFSET`` metres along world ``-x``,
with the human-like hand at its reference grasp (on the source mug itself; on another
family mug the grasp is the reference grasp warped onto it first, and no hand is shown).
The scene then holds both point sets, each source point in the paper's Figure 4 colours
(its three source coordinates as RGB) and its target partner in the same colour,
unassigned points of either shape in grey, a seeded subset of at most ``max_lines``
correspondences as line segments, and the contacts, source and warped, as large spheres
in the fingers' colours. Options: ``n_points`` per shape, ``normal_constraint``,
``assignment`` (``"auto"``, ``"dense"``, ``"sparse"``), ``max_lines``, ``seed``.
It publishes ``controller.warp`` (the :class:`graspviz.warping.Warp`, or ``None``).
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from ..errors import StageError
from ..inputs import InputSpec
from ..objects import Mug, pose_xyz_yaw
from ..objects.mug import HANDLE_SHAPES as HANDLE_SHAPES  # the target's, for lesson 04
from ..pipeline import OBJECT_INPUTS, Stage, StageContext
from ..scene import COLORS, FINGER_COLORS
from ..synergies import GRASP_TYPES
from ..warping import (
    ASSIGNMENT_METHODS,
    MIN_SURFLETS,
    Warp,
    WarpedContacts,
    mug_family,
    reference_grasps,
    warp,
)

#: Where the source mug is shown: this far from the target along world ``-x``, metres.
SOURCE_OFFSET = 0.22
#: Most surflets per shape the stage accepts (the dense assignment grows as N^3).
MAX_POINTS = 4000
#: Diameter of the contact spheres, metres.
CONTACT_SIZE = 0.012
#: Most correspondences drawn as lines.
MAX_LINES = 100_000
#: Largest seed (numpy's seeds are 32-bit here, as everywhere in graspviz's stages).
MAX_SEED = 2**32 - 1


@dataclass
class WarpStageResult:
    """What the warp stage computed.

    Attributes
    ----------
    warp : graspviz.warping.Warp
        The warp from the source (at its display pose) to the target (at its pose).
    grasp_type, source_name : str
    source : graspviz.objects.Mug
        The source mug at its display pose.
    T_source_display : ndarray, shape (4, 4)
        That pose (the source mug's frame to the world).
    fingers : tuple of str
    source_contacts, source_normals : ndarray, shape (F, 3)
        The grasp's contacts and normals on the displayed source, world frame.
    contacts : graspviz.warping.WarpedContacts
        The warped contacts on the target, world frame.
    hand_q : ndarray or None
        The human-like hand's configuration at the reference grasp (``None`` when the
        source is not the reference grasps' mug).
    T_hand_to_world : ndarray or None
        Its palm pose at the displayed source.
    """

    warp: Warp
    grasp_type: str
    source_name: str
    source: Mug
    T_source_display: np.ndarray
    fingers: tuple[str, ...]
    source_contacts: np.ndarray
    source_normals: np.ndarray
    contacts: WarpedContacts
    hand_q: np.ndarray | None = None
    T_hand_to_world: np.ndarray | None = None

    @property
    def pairs(self) -> np.ndarray:
        """Correspondences ``(M, 2)``: source index, target index."""
        return self.warp.pairs

    @property
    def T_source_to_target(self) -> np.ndarray:
        """The rigid alignment ``(4, 4)``, world frame."""
        return self.warp.T_source_to_target


def _transform(T: np.ndarray, points: np.ndarray, normals: np.ndarray | None = None):
    p = np.asarray(points) @ T[:3, :3].T + T[:3, 3]
    return p if normals is None else (p, np.asarray(normals) @ T[:3, :3].T)


def _shape_key(shape: Any) -> tuple:
    """A value key of a shape: its class and every field (arrays by shape and bytes)."""
    out: list = [type(shape).__name__]
    for f in fields(shape):
        v = getattr(shape, f.name)
        if isinstance(v, np.ndarray):
            v = (v.shape, np.ascontiguousarray(v, dtype=float).tobytes())
        out.append((f.name, v))
    return tuple(out)


class WarpStage(Stage[WarpStageResult]):
    """Warp a reference grasp's contacts from a source mug onto the controller's mug.

    A warp depends on the two mugs and the options, not on the grasp whose contacts it
    maps: the last :data:`KEEP_WARPS` are kept (by value), so choosing another grasp type
    maps its contacts through the same correspondences at once."""

    #: Warps kept per stage instance (a warp of 2000 + 2000 surflets holds about 0.4 MB).
    KEEP_WARPS = 4

    def __init__(self) -> None:
        super().__init__()
        self._warps: dict[tuple, Any] = {}  # oldest first

    name = "warp"
    needs = "the mug as the object"
    title = "Contact warping (seed 001 B)"
    inputs = (*OBJECT_INPUTS, "warp_source", "warp_grasp")
    option_specs = (
        InputSpec("n_points", 500, MIN_SURFLETS, MAX_POINTS, integer=True,
                  doc="surflets sampled per shape"),
        InputSpec("normal_constraint", True, choices=(False, True),
                  doc="pair only surflets whose normals agree (seed 001 B)"),
        InputSpec("assignment", "auto", choices=tuple(ASSIGNMENT_METHODS),
                  doc="assignment solver"),
        InputSpec("max_lines", 150, 0, MAX_LINES, integer=True,
                  doc="correspondences drawn as lines (a seeded subset)"),
        InputSpec("seed", 0, 0, MAX_SEED, integer=True,
                  doc="seed of the surflet sampling and of the lines shown"),
    )
    input_specs = (
        InputSpec("warp_source", "source", choices=tuple(mug_family()),
                  doc="source mug of the warp (a name of graspviz.warping.mug_family())"),
        InputSpec("warp_grasp", "surrounding", choices=GRASP_TYPES,
                  doc="grasp type whose reference contacts are warped"),
    )
    attributes = ("warp",)

    def applies(self, ctx: StageContext) -> bool:
        return ctx.inputs["object"] == "mug"

    def _warp(self, source: Any, target: Any, options: dict) -> Any:
        """:func:`graspviz.warping.warp` of ``source`` onto ``target`` with ``options``,
        computed once per value of the three (the last :attr:`KEEP_WARPS` kept)."""
        settings = {k: options[k] for k in ("n_points", "seed", "normal_constraint",
                                             "assignment")}
        key = (_shape_key(source), _shape_key(target), tuple(sorted(settings.items())))
        kept = self._warps
        if key not in kept:
            if len(kept) >= self.KEEP_WARPS:
                kept.pop(next(iter(kept)))
            kept[key] = warp(source, target, **settings)
        return kept[key]

    def attribute(self, controller, name: str) -> Any:
        result = controller.results.get(self.name)
        return None if result is None else result.warp

    # ------------------------------------------------------------------ running
    def _source(self, ctx: StageContext) -> tuple[Mug, np.ndarray]:
        target = ctx.object
        x, y, z = target.centre_of_mass
        T = pose_xyz_yaw(x - SOURCE_OFFSET, y, z, 0.0)
        return mug_family()[ctx.warp_source].with_pose(T), T

    def run(self, ctx: StageContext) -> WarpStageResult:
        options, progress = ctx.options, ctx.progress
        target = ctx.object
        if target.kind != "mug":
            raise StageError(f"contact warping needs a mug as the target, not a {target.kind}",
                             stage=self.name)
        grasp = reference_grasps(ctx.warp_grasp)
        source, T = self._source(ctx)
        contacts, normals = _transform(T, grasp.contacts, grasp.normals)
        hand_q = T_hand = None
        if ctx.warp_source == "source":
            hand_q, T_hand = grasp.q, T @ grasp.T_hand_to_world
        else:  # the grasp is known on the reference mug: warp it onto this source first
            progress(0.1, f"moving the {grasp.grasp_type} grasp onto the "
                          f"{ctx.warp_source!r} mug")
            first = self._warp(grasp.object, source, options)
            moved = first.map_contacts(grasp)
            contacts, normals = moved.points, moved.normals
        progress(0.3, f"warping {options['n_points']} + {options['n_points']} surflets")
        result = self._warp(source, target, options)
        warped = result.map_contacts(contacts, normals)
        return WarpStageResult(result, grasp.grasp_type, ctx.warp_source, source, T,
                               grasp.fingers, contacts, normals,
                               WarpedContacts(warped.source, warped.mapped, warped.points,
                                              warped.normals, grasp.fingers),
                               hand_q, T_hand)

    # ------------------------------------------------------------------ drawing
    def draw(self, ctx: StageContext, result: WarpStageResult, scene) -> None:
        w = result.warp
        grey = np.array(COLORS["grey"])
        vertices, faces = result.source.mesh()
        scene.add_mesh("warp/source", vertices, faces, result.T_source_display,
                       color="object", opacity=0.35)
        if result.hand_q is not None:
            scene.add_robot("warp/source_hand", "humanlike", result.hand_q,
                            result.T_hand_to_world, opacity=0.6)
        source_colors = np.tile(grey, (len(w.source_points), 1))
        source_colors[w.pairs[:, 0]] = w.source_colors()[w.pairs[:, 0]]
        scene.add_points("warp/source_points", w.source_points, source_colors, size=0.003)
        scene.add_points("warp/target_points", w.target_points, w.target_colors(grey),
                         size=0.003)
        max_lines = int(ctx.options_for(self.name)["max_lines"])
        if max_lines > 0 and len(w.pairs):
            rng = np.random.default_rng(int(ctx.options_for(self.name)["seed"]))
            shown = w.pairs if len(w.pairs) <= max_lines else w.pairs[
                np.sort(rng.choice(len(w.pairs), max_lines, replace=False))]
            scene.add_lines("warp/correspondences", w.source_points[shown[:, 0]],
                            w.target_points[shown[:, 1]], color="grey")
        colors = np.array([FINGER_COLORS.get(f, COLORS["orange"]) for f in result.fingers])
        scene.add_points("warp/source_contacts", result.source_contacts, colors,
                         size=CONTACT_SIZE)
        scene.add_points("warp/contacts", result.contacts.points, colors, size=CONTACT_SIZE)
        scene.add_label("warp/label",
                        f"{result.grasp_type}: {len(w.pairs)} pairs, "
                        f"{len(w.unassigned_source)} + {len(w.unassigned_target)} unassigned",
                        corner=True)
