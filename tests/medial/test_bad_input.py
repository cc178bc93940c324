"""Bad meshes (issue 23, item 4) and the mesh distance's memory (item 9).

A mesh must be closed and consistently oriented; an inside-out one is turned. The signed
distance uses a k-d tree of the faces and must equal the brute-force minimum over every
face (with the generalised winding number's sign) exactly.
"""

import tracemalloc

import numpy as np
import pytest

from graspviz import objects
from graspviz.errors import InputError
from graspviz.human import paper_object
from graspviz.medial import TriangleMesh, closest_points_on_triangles, medial_spheres


def brute_force(mesh, points, nearest=False):
    """Signed distance (and with ``nearest`` the nearest points) by brute force: every
    face's closest point, and the sign from the generalised winding number (Jacobson et
    al. 2013, solid angles by Van Oosterom and Strackee), as graspviz computed it before
    the spatial index."""
    T = mesh.T_object_to_world
    p = (np.asarray(points, dtype=float) - T[:3, 3]) @ T[:3, :3]
    a, b, c = (mesh.vertices[mesh.faces[:, k]] for k in range(3))
    q = closest_points_on_triangles(p, a, b, c)
    all_d = np.linalg.norm(q - p[:, None], axis=-1)
    k = all_d.argmin(axis=1)
    d = all_d[np.arange(len(p)), k]
    A, B, C = a[None] - p[:, None], b[None] - p[:, None], c[None] - p[:, None]
    la, lb, lc = (np.linalg.norm(X, axis=-1) for X in (A, B, C))
    det = np.einsum("ptk,ptk->pt", A, np.cross(B, C))
    den = (la * lb * lc + np.einsum("ptk,ptk->pt", A, B) * lc
           + np.einsum("ptk,ptk->pt", B, C) * la + np.einsum("ptk,ptk->pt", C, A) * lb)
    winding = (2.0 * np.arctan2(det, den)).sum(axis=1) / (4.0 * np.pi)
    signed = np.where(winding > 0.5, -d, d)
    if nearest:
        return signed, q[np.arange(len(p)), k] @ T[:3, :3].T + T[:3, 3]
    return signed


class BruteForceMesh(TriangleMesh):
    """The same mesh, its distance by brute force (the reference for close_hand and
    hypotheses)."""

    def nearest_surface_points(self, points):
        return brute_force(self, points, nearest=True)

    def signed_distance(self, points):
        return brute_force(self, points)


@pytest.fixture(scope="module")
def meshes():
    return {"box": TriangleMesh.from_shape(objects.Box()),
            "cylinder": TriangleMesh.from_shape(objects.Cylinder()),
            "sphere": TriangleMesh(*objects.Sphere().mesh(16))}


# ---------------------------------------------------------------- item 4: bad meshes
def test_an_inside_out_mesh_is_turned_and_gives_the_same_spheres():
    box = objects.Box()
    v, f = box.mesh()
    good = TriangleMesh(v, f)
    inside_out = TriangleMesh(v, f[:, ::-1])
    assert not good.reoriented and inside_out.reoriented
    rng = np.random.default_rng(0)
    pts = rng.uniform(-0.1, 0.1, (500, 3))
    assert np.array_equal(inside_out.signed_distance(pts), good.signed_distance(pts))
    a, b = medial_spheres(good, 0.004), medial_spheres(inside_out, 0.004)
    assert len(a) > 0 and np.array_equal(a.centres, b.centres)
    assert np.array_equal(a.radii, b.radii)


def test_an_open_mesh_is_refused():
    v, f = objects.Box().mesh()
    with pytest.raises(InputError, match=r"not closed: 3 edges belong to one face only") as info:
        TriangleMesh(v, f[1:])   # one face missing: a hole of three edges
    assert info.value.name == "faces"
    v, f = objects.Mug().mesh()  # the mug's display mesh is open where the handle meets
    with pytest.raises(InputError, match="not closed"):
        TriangleMesh(v, f)


def test_a_mesh_with_one_face_turned_is_refused():
    v, f = objects.Box().mesh()
    f = f.copy()
    f[4] = f[4, ::-1]
    with pytest.raises(InputError, match=r"not consistently oriented: 3 edges"):
        TriangleMesh(v, f)


def test_a_mesh_with_an_edge_of_three_faces_is_refused():
    v, f = objects.Box().mesh()
    a, b, c = v[f[0]]
    outward = np.cross(b - a, c - a)
    fin = np.vstack([v, (a + b) / 2 + 0.3 * outward / np.linalg.norm(outward)])
    extra = np.array([[f[0, 0], f[0, 1], len(v)], [f[0, 1], f[0, 0], len(v)]])
    with pytest.raises(InputError, match=r"not a surface: 1 edges belong to three faces"):
        TriangleMesh(fin, np.vstack([f, extra]))


# ---------------------------------------------------------------- item 9: the index
@pytest.mark.parametrize("name", ["box", "cylinder", "sphere"])
def test_signed_distance_equals_brute_force_exactly(meshes, name):
    mesh = meshes[name].with_pose(objects.pose_xyz_yaw(0.1, -0.05, 0.02, 0.7))
    rng = np.random.default_rng(1)
    lo, hi = mesh.bounds()
    local = np.vstack([rng.uniform(lo - 0.03, hi + 0.03, (700, 3)),
                       rng.uniform(lo, hi, (300, 3)),
                       mesh.vertices[:50], mesh.vertices[:50] * (1 + 1e-7)])
    T = mesh.T_object_to_world
    pts = local @ T[:3, :3].T + T[:3, 3]
    new, ref = mesh.signed_distance(pts), brute_force(mesh, pts)
    assert np.array_equal(np.abs(new), np.abs(ref))
    # signs agree wherever the winding number is decisive (off the surface)
    off = np.abs(ref) > 1e-9
    assert off.sum() > 950 and np.array_equal(np.sign(new[off]), np.sign(ref[off]))
    # and the nearest points are brute force's (argmin's first face on ties)
    d, q = mesh.nearest_surface_points(pts)
    ref_d, ref_q = brute_force(mesh, pts, nearest=True)
    assert np.array_equal(q, ref_q)


def test_memory_of_a_query_stays_small_on_a_fine_mesh():
    v, f = objects.Sphere().mesh(80)
    mesh = TriangleMesh(v, f)
    assert len(mesh.faces) > 6000
    pts = np.random.default_rng(2).uniform(-0.05, 0.05, (2048, 3))
    tracemalloc.start()
    try:
        d = mesh.signed_distance(pts)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    # brute force held (points x faces x 3) floats many times over: the issue measured
    # 3.4 GB for 2048 points on 6144 faces
    assert peak < 200e6
    assert np.array_equal(np.abs(d[:64]), np.abs(brute_force(mesh, pts[:64])))


def test_medial_spheres_and_hand_closing_on_a_mesh_equal_brute_force():
    # hypotheses use the mesh's distance twice: medial spheres (nearest points) and
    # placing and closing the hand (signed distance); both must not change
    from graspviz import robots
    from graspviz.contact import close_hand
    from graspviz.hypotheses import Approach, hand_geometry, place_hand
    box = paper_object("box")
    v, f = box.mesh()
    fast, slow = TriangleMesh(v, f), BruteForceMesh(v, f)
    a, b = medial_spheres(fast, 0.006), medial_spheres(slow, 0.006)
    assert len(a) > 0
    for field in ("centres", "radii", "angles"):
        assert np.array_equal(getattr(a, field), getattr(b, field))
    geom = hand_geometry(robots.load_robot("alex_psyonic").hand)
    closed_any = False
    for direction, orientation in (((1.0, 0, 0), (0, 0, 1.0)), ((0, -1.0, 0), (0, 0, 1.0)),
                                   ((0, 0, -1.0), (1.0, 0, 0))):
        app = Approach(np.zeros(3), np.array(direction), np.array(orientation), "plane", 0.03)
        placed = place_hand(geom, fast, app)
        assert placed is not None
        ref = place_hand(geom, slow, app)
        assert np.array_equal(placed[0], ref[0]) and placed[1] == ref[1]
        got = close_hand(geom.closing, fast, placed[0], q_start=geom.thumb_options[0])
        want = close_hand(geom.closing, slow, placed[0], q_start=geom.thumb_options[0])
        # the joint angles exactly; contacts and normals up to round-off (measured 3e-17 m
        # and 5e-13: the finite-difference normals sample the distance within 1e-17 m of
        # the surface, where the two signs may differ)
        assert np.array_equal(got.q, want.q) and np.array_equal(got.touching, want.touching)
        assert np.allclose(got.contacts, want.contacts, rtol=0, atol=1e-15)
        assert np.allclose(got.normals, want.normals, rtol=0, atol=1e-11)
        closed_any |= bool(np.any(got.touching))
    assert closed_any
