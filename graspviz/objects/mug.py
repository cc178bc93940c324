"""A parametric mug (seed 001's object category): an open cup and a handle, round (a half
torus) or square (three straight tubes with rounded outer corners)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .geometry import cylinder_sdf, revolve, sample_cylinder_parts
from .shape import Shape, positive_size, unit_vectors

#: Handle shapes of :class:`Mug`.
HANDLE_SHAPES = ("round", "square")


@dataclass
class Mug(Shape):
    """A parametric mug: an open cup (body) and a handle on its ``+x`` side.

    Parameters (metres)
    -------------------
    radius, height : outer radius and height of the body.
    handle_radius : radius of the handle's centre line (the torus' major radius); for a
        square handle, how far its centre line reaches out and up/down.
    handle_thickness : diameter of the handle's tube.
    wall : wall and bottom thickness of the cup.
    handle_shape : ``"round"`` (default) or ``"square"``.

    The round handle is the half of a torus in the ``xz`` plane beyond the body's outer
    wall, its ends cut by the plane ``x = radius - wall / 2`` inside the wall (so the cut
    faces are hidden in the solid). The square handle is a tube of the same thickness
    along three sides of a rectangle in that plane: out from the wall by
    ``handle_radius`` at heights ``+-handle_radius``, and straight down between, with
    round outer corners (the union of three capsules), cut the same way; it reaches as
    far out as the round one.

    The local origin is the centre of mass of the solid (uniform density);
    ``body_centre`` is the body axis' mid-height point in that frame.
    """

    radius: float = 0.04
    height: float = 0.095
    handle_radius: float = 0.03
    handle_thickness: float = 0.012
    wall: float = 0.005
    handle_shape: str = "round"
    kind = "mug"

    def __post_init__(self) -> None:
        for name in ("radius", "height", "handle_radius", "handle_thickness", "wall"):
            setattr(self, name, positive_size(name, getattr(self, name)))
        if not isinstance(self.handle_shape, str) or self.handle_shape not in HANDLE_SHAPES:
            raise InputError(f"handle_shape must be one of {list(HANDLE_SHAPES)}, got "
                             f"{self.handle_shape!r}", "handle_shape", self.handle_shape)
        R, w, a = self.radius, self.wall, self.handle_thickness / 2
        if w >= R or w >= self.height:
            raise InputError(f"wall must be thinner than radius ({R}) and height "
                             f"({self.height}), got {w}", "wall", w)
        x_cut = R - w / 2
        if x_cut**2 + a**2 > R**2:
            raise InputError(f"handle_thickness {self.handle_thickness} is too thick for the "
                             f"wall ({w}) to hold it: at most "
                             f"{2 * math.sqrt(R**2 - x_cut**2):.4g}", "handle_thickness",
                             self.handle_thickness)
        if self.handle_radius + a > self.height / 2:
            raise InputError(f"handle_radius {self.handle_radius} (+ half thickness {a}) must "
                             f"fit the body height {self.height}: at most "
                             f"{self.height / 2 - a:.4g}", "handle_radius", self.handle_radius)
        if self.handle_radius <= a:
            raise InputError(f"handle_radius {self.handle_radius} must exceed half the "
                             f"handle_thickness ({a})", "handle_radius", self.handle_radius)
        super().__post_init__()
        self.body_centre = -self._raw_com()

    # raw frame: body axis is the z axis, body mid-height at z = 0, handle at +x
    def _raw_com(self) -> np.ndarray:
        R, H, w = self.radius, self.height, self.wall
        ri = R - w
        v_outer = math.pi * R**2 * H
        v_cavity = math.pi * ri**2 * (H - w)
        z_cavity = (-H / 2 + w + H / 2) / 2
        Rh, a = self.handle_radius, self.handle_thickness / 2
        x_cut = R - w / 2
        if self.handle_shape == "square":
            v_handle, x_handle = self._square_handle_volume()
        else:
            v_handle = math.pi * a**2 * math.pi * Rh  # half torus
            # centroid of a half torus about its centre (Pappus-like): (2/pi)(Rh^2+a^2/4)/Rh
            x_handle = x_cut + 2 / math.pi * (Rh**2 + a**2 / 4) / Rh
        # the two tube ends between x_cut and R already belong to the wall: subtract them
        # (approximated as straight cylinders; their volume is ~0.1 % of the handle's)
        v_overlap = 2 * math.pi * a**2 * (R - x_cut)
        x_overlap = (x_cut + R) / 2
        volume = v_outer - v_cavity + v_handle - v_overlap
        x = (v_handle * x_handle - v_overlap * x_overlap) / volume
        z = (-v_cavity * z_cavity) / volume
        return np.array([x, 0.0, z])

    def bounds(self):
        c = self.body_centre
        R, H = self.radius, self.height
        x_max = R - self.wall / 2 + self.handle_radius + self.handle_thickness / 2
        return c + np.array([-R, -R, -H / 2]), c + np.array([x_max, R, H / 2])

    def _parts_sdf(self, p_raw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        R, H, w = self.radius, self.height, self.wall
        outer = cylinder_sdf(p_raw, R, -H / 2, H / 2)
        cavity = cylinder_sdf(p_raw, R - w, -H / 2 + w, H / 2 + w)  # open at the top
        body = np.maximum(outer, -cavity)
        x_cut = R - w / 2
        q = p_raw - np.array([x_cut, 0.0, 0.0])
        if self.handle_shape == "square":
            tube = self._square_tube_sdf(p_raw)
        else:
            ring = np.hypot(q[:, 0], q[:, 2]) - self.handle_radius
            tube = np.hypot(ring, q[:, 1]) - self.handle_thickness / 2
        handle = np.maximum(tube, -q[:, 0])  # keep the part beyond the cut plane
        return body, handle

    def _sdf(self, p):
        body, handle = self._parts_sdf(p - self.body_centre)
        return np.minimum(body, handle)

    def _sample(self, n, rng):
        R, H, w = self.radius, self.height, self.wall
        ri = R - w
        Rh, a = self.handle_radius, self.handle_thickness / 2
        x_cut = R - w / 2
        areas = np.array([
            2 * math.pi * R * H + math.pi * R**2,                  # outer side + bottom
            2 * math.pi * ri * (H - w) + math.pi * ri**2,          # cavity side + floor
            math.pi * (R**2 - ri**2),                              # rim
            (2 * math.pi * a * math.pi * Rh if self.handle_shape == "round"
             else self._square_candidate_area()),                  # handle surface
        ])
        points, normals = [], []
        total = 0
        oversample = 1.3  # some handle points fall inside the wall and are rejected
        while total < n:
            m = int((n - total) * oversample) + 16
            counts = rng.multinomial(m, areas / areas.sum())
            p0, n0 = sample_cylinder_parts(counts[0], rng, R, -H / 2, H / 2, caps=(True, False))
            p1, n1 = sample_cylinder_parts(counts[1], rng, ri, -H / 2 + w, H / 2,
                                            caps=(True, False), inward=True)
            t = rng.uniform(0, 2 * math.pi, counts[2])
            r = np.sqrt(rng.uniform(ri**2, R**2, counts[2]))
            p2 = np.column_stack([r * np.cos(t), r * np.sin(t), np.full(counts[2], H / 2)])
            n2 = np.tile([0.0, 0.0, 1.0], (counts[2], 1))
            if self.handle_shape == "square":
                p3, n3 = self._sample_square_handle(counts[3], rng)
            else:
                # torus: area-uniform by rejection on the tube angle (weight Rh + a cos(v))
                k = counts[3]
                u = rng.uniform(-math.pi / 2, math.pi / 2, 3 * k + 8)
                v = rng.uniform(0, 2 * math.pi, 3 * k + 8)
                ok = rng.uniform(0, Rh + a, len(v)) < Rh + a * np.cos(v)
                u, v = u[ok][:k], v[ok][:k]
                radial = np.column_stack([np.cos(u), np.zeros_like(u), np.sin(u)])
                tube = (np.cos(v)[:, None] * radial
                        + np.sin(v)[:, None] * np.array([0.0, 1.0, 0.0]))
                p3 = np.array([x_cut, 0.0, 0.0]) + Rh * radial + a * tube
                n3 = tube
            pts = np.vstack([p0, p1, p2, p3])
            nrm = np.vstack([n0, n1, n2, n3])
            body, handle = self._parts_sdf(pts)
            is_handle = np.arange(len(pts)) >= len(pts) - len(p3)
            # keep a body point only outside the handle and vice versa
            keep = np.where(is_handle, (body > 1e-12) & (pts[:, 0] > x_cut), handle > 1e-12)
            if self.handle_shape == "square":  # and a tube point only on the tubes' union
                keep &= ~is_handle | (self._square_tube_sdf(pts) > -1e-12)
            points.append(pts[keep])
            normals.append(nrm[keep])
            total += int(keep.sum())
        pts = np.vstack(points)
        nrm = np.vstack(normals)
        order = rng.permutation(len(pts))[:n]
        return pts[order] + self.body_centre, unit_vectors(nrm[order])

    def _mesh(self, resolution):
        R, H, w = self.radius, self.height, self.wall
        ri = R - w
        profile = np.array([[0, -H / 2], [R, -H / 2], [R, H / 2], [ri, H / 2],
                            [ri, -H / 2 + w], [0, -H / 2 + w]])
        v_body, f_body = revolve(profile, resolution)
        if self.handle_shape == "square":
            v_handle, f_handle = self._square_handle_mesh(resolution)
            vertices = np.vstack([v_body, v_handle]) + self.body_centre
            return vertices, np.vstack([f_body, f_handle + len(v_body)])
        # handle: a half torus swept over u in [-pi/2, pi/2]
        Rh, a, x_cut = self.handle_radius, self.handle_thickness / 2, R - w / 2
        nu, nv = max(resolution // 2, 8), max(resolution // 4, 6)
        u = np.linspace(-math.pi / 2, math.pi / 2, nu)
        v = np.linspace(0, 2 * math.pi, nv, endpoint=False)
        U, V = np.meshgrid(u, v, indexing="ij")
        x = x_cut + (Rh + a * np.cos(V)) * np.cos(U)
        z = (Rh + a * np.cos(V)) * np.sin(U)
        y = a * np.sin(V)
        v_handle = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
        faces = []
        for i in range(nu - 1):
            for j in range(nv):
                k = (j + 1) % nv
                a0, a1, b0, b1 = i * nv + j, i * nv + k, (i + 1) * nv + j, (i + 1) * nv + k
                faces += [(a0, b0, b1), (a0, b1, a1)]
        f_handle = np.array(faces, dtype=np.int64) + len(v_body)
        vertices = np.vstack([v_body, v_handle]) + self.body_centre
        return vertices, np.vstack([f_body, f_handle])

    # -- parts ------------------------------------------------------------------------------
    def part_distances(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Signed distances ``(n,)`` metres of world points ``(n, 3)`` to the body (cup)
        and to the handle separately: a surface point is on the part with distance ~0.
        The mug's own signed distance is their minimum."""
        return self._parts_sdf(self.to_local(points) - self.body_centre)

    def on_handle(self, points: np.ndarray, tolerance: float = 1e-3) -> np.ndarray:
        """``(n,)`` bool: world points within ``tolerance`` metres of the handle and
        nearer to it than to the body."""
        body, handle = self.part_distances(points)
        return (np.abs(handle) <= tolerance) & (handle <= body)

    # -- the square handle (raw frame: body axis z, handle in the xz plane) ----------------
    def _square_corners(self) -> np.ndarray:
        """Centre-line corners ``(4, 3)``: wall top, outer top, outer bottom, wall bottom."""
        x0, h = self.radius - self.wall / 2, self.handle_radius
        x1 = x0 + h
        return np.array([[x0, 0.0, h], [x1, 0.0, h], [x1, 0.0, -h], [x0, 0.0, -h]])

    def _square_tube_sdf(self, p: np.ndarray) -> np.ndarray:
        """Union of the three capsules around the centre line (before the cut)."""
        c = self._square_corners()
        out = np.full(len(p), np.inf)
        for a, b in zip(c[:-1], c[1:], strict=True):
            ab = b - a
            t = np.clip((p - a) @ ab / (ab @ ab), 0.0, 1.0)
            out = np.minimum(out, np.linalg.norm(p - a - t[:, None] * ab, axis=1))
        return out - self.handle_thickness / 2

    def _square_handle_volume(self) -> tuple[float, float]:
        """Volume and centroid ``x`` of the square handle beyond the cut plane: the three
        tubes and the two outer corner wedges (a quarter ball each)."""
        a, h = self.handle_thickness / 2, self.handle_radius
        x0 = self.radius - self.wall / 2
        tube = math.pi * a**2
        parts = [(tube * h, x0 + h / 2), (tube * h, x0 + h / 2), (tube * 2 * h, x0 + h)]
        # at each outer corner the tubes leave a quarter ball uncovered (x beyond the
        # vertical tube's axis, z beyond the horizontal one's); its centroid is 3a/8
        # beyond the corner in x, like a half ball's
        parts += [(math.pi * a**3 / 3, x0 + h + 3 * a / 8)] * 2
        volume = sum(v for v, _ in parts)
        return volume, sum(v * x for v, x in parts) / volume

    def _square_candidate_area(self) -> float:
        """Area of the surfaces the square handle's samples are drawn from (tube sides of
        the three segments and the two corner spheres; rejection keeps the union's)."""
        a, h = self.handle_thickness / 2, self.handle_radius
        return 2 * math.pi * a * 4 * h + 2 * 4 * math.pi * a**2

    def _sample_square_handle(self, k: int, rng: np.random.Generator
                              ) -> tuple[np.ndarray, np.ndarray]:
        """``k`` area-uniform candidates on the tube sides and corner spheres."""
        a, h = self.handle_thickness / 2, self.handle_radius
        c = self._square_corners()
        segs = list(zip(c[:-1], c[1:], strict=True))
        areas = np.array([2 * math.pi * a * h, 2 * math.pi * a * 2 * h, 2 * math.pi * a * h,
                          4 * math.pi * a**2, 4 * math.pi * a**2])
        counts = rng.multinomial(k, areas / areas.sum())
        pts, nrm = [], []
        for (p, q), m in zip(segs, counts[:3], strict=True):
            axis = (q - p) / np.linalg.norm(q - p)
            e1 = np.array([0.0, 1.0, 0.0])
            e2 = np.cross(axis, e1)
            t = rng.uniform(0.0, 1.0, m)
            phi = rng.uniform(0.0, 2 * math.pi, m)
            n = np.cos(phi)[:, None] * e1 + np.sin(phi)[:, None] * e2
            pts.append(p + t[:, None] * (q - p) + a * n)
            nrm.append(n)
        for centre, m in zip(c[1:3], counts[3:], strict=True):
            n = unit_vectors(rng.normal(size=(m, 3)))
            pts.append(centre + a * n)
            nrm.append(n)
        return np.vstack(pts), np.vstack(nrm)

    def _square_handle_mesh(self, resolution: int) -> tuple[np.ndarray, np.ndarray]:
        """Open tubes along the three segments and spheres at the two outer corners."""
        a = self.handle_thickness / 2
        c = self._square_corners()
        nv = max(resolution // 4, 6)
        phi = np.linspace(0, 2 * math.pi, nv, endpoint=False)
        vertices, faces = [], []
        offset = 0
        for p, q in zip(c[:-1], c[1:], strict=True):
            axis = (q - p) / np.linalg.norm(q - p)
            e1 = np.array([0.0, 1.0, 0.0])
            e2 = np.cross(axis, e1)
            ring = a * (np.cos(phi)[:, None] * e1 + np.sin(phi)[:, None] * e2)
            vertices.append(np.vstack([p + ring, q + ring]))
            for j in range(nv):
                k = (j + 1) % nv
                faces += [(offset + j, offset + nv + j, offset + nv + k),
                          (offset + j, offset + nv + k, offset + k)]
            offset += 2 * nv
        ball_v, ball_f = revolve(np.column_stack([a * np.sin(np.linspace(0, math.pi, nv)),
                                                  -a * np.cos(np.linspace(0, math.pi, nv))]),
                                 nv)
        for centre in c[1:3]:
            vertices.append(ball_v + centre)
            faces += [tuple(f + offset) for f in ball_f]
            offset += len(ball_v)
        return np.vstack(vertices), np.array(faces, dtype=np.int64)
