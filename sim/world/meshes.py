"""Textured meshes for the scene's static objects, with texture coordinates in world units.

MuJoCo's own mapping of 2-D textures onto box and cylinder primitives stretches them on some
faces, so walls, boxes and cylinders are meshes whose texture coordinates are (surface
position) / tile: a texture covers ``tile`` x ``tile`` m on every face and repeats beyond.
Texture coordinate (u, v) samples column u·W, row v·H of the image (row 0 = first row).

Each builder returns ``(vertices (N, 3) float64 m, texcoords (N, 2) float64, faces (F, 3) int)``
with faces counter-clockwise seen from outside.
"""

from __future__ import annotations

import math

import numpy as np

#: Largest distance between a cylinder and its polygonal mesh, m.
CYLINDER_SAGITTA_M = 2e-4


def _quad(corners: np.ndarray, outward: np.ndarray, base: int) -> list[list[int]]:
    """Two triangles of the quad ``corners`` (4, 3) (in order around it), facing ``outward``."""
    order = [0, 1, 2, 3]
    if np.dot(np.cross(corners[1] - corners[0], corners[2] - corners[0]), outward) < 0:
        order = order[::-1]
    q = [base + i for i in order]
    return [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]


def box_mesh(half: tuple[float, float, float], tile: float):
    """A box of half-sizes ``half`` centred at the origin; each face textured in world units."""
    h = np.asarray(half, np.float64)
    verts, tex, faces = [], [], []
    for axis in range(3):
        u_ax, v_ax = [a for a in range(3) if a != axis]
        for sign in (-1.0, 1.0):
            corners = np.zeros((4, 3))
            for k, (du, dv) in enumerate(((-1, -1), (1, -1), (1, 1), (-1, 1))):
                corners[k, axis] = sign * h[axis]
                corners[k, u_ax] = du * h[u_ax]
                corners[k, v_ax] = -dv * h[v_ax]
            faces += _quad(corners, sign * np.eye(3)[axis], len(verts))
            verts += list(corners)
            tex += [[c[u_ax] / tile, -c[v_ax] / tile] for c in corners]
    return np.array(verts), np.array(tex), np.array(faces)


def cylinder_segments(radius: float, sagitta: float = CYLINDER_SAGITTA_M) -> int:
    """Number of sides that keeps the polygon within ``sagitta`` of the circle (16..512)."""
    if radius <= sagitta:
        return 16
    return int(min(512, max(16, math.ceil(math.pi / math.acos(1.0 - sagitta / radius)))))


def cylinder_mesh(radius: float, half_height: float, tile: float):
    """An upright cylinder (axis z) centred at the origin; side textured by arc length and
    height, caps by x, y."""
    n = cylinder_segments(radius)
    theta = np.linspace(0.0, 2 * math.pi, n + 1)  # the seam vertex repeats with u = 2πr/tile
    ring = np.stack([radius * np.cos(theta), radius * np.sin(theta)], axis=1)
    bottom = np.column_stack([ring, np.full(n + 1, -half_height)])
    top = np.column_stack([ring, np.full(n + 1, half_height)])
    u = theta * radius / tile
    verts = [bottom, top]
    tex = [np.column_stack([u, np.full(n + 1, half_height / tile)]),
           np.column_stack([u, np.full(n + 1, -half_height / tile)])]
    k = np.arange(n)
    b, t = k, k + n + 1
    faces = [np.stack([b, b + 1, t + 1], axis=1), np.stack([b, t + 1, t], axis=1)]
    # Caps: their own vertices (flat normals), a centre and the ring.
    for z, sign in ((-half_height, -1), (half_height, 1)):
        base = sum(len(v) for v in verts)
        cap = np.vstack([[0.0, 0.0, z], np.column_stack([ring[:n], np.full(n, z)])])
        verts.append(cap)
        tex.append(cap[:, :2] / tile * np.array([1.0, -1.0]))
        a, c = base + 1 + k, base + 1 + (k + 1) % n
        centre = np.full(n, base)
        faces.append(np.stack([centre, a, c], axis=1) if sign > 0
                     else np.stack([centre, c, a], axis=1))
    return np.vstack(verts), np.vstack(tex), np.vstack(faces)


def board_mesh(width: float, height: float, thickness: float):
    """A thin board whose front face is the x-y plane (z = 0, facing +z), centred on the
    origin, showing the whole texture once, upright: image column along +x, row 0 at +y."""
    verts, _, faces = box_mesh((width / 2, height / 2, thickness / 2), 1.0)
    verts = verts - np.array([0.0, 0.0, thickness / 2])
    tex = np.column_stack([(verts[:, 0] + width / 2) / width, (height / 2 - verts[:, 1]) / height])
    return verts, tex, faces
