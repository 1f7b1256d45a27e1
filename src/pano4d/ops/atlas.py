"""UV atlases: charts of a mesh packed into one image (``xatlas``), and the texel map that
says which surface point every texel shows.

Used twice: ``pano4d synth --textured`` gives every scan a fresh atlas and paints it; the
tracking gives the *reference* mesh one atlas and re-fills it every frame
(:mod:`pano4d.track.texture`), so a whole segment shares one UV layout.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Texels of gutter kept around every chart by the packer, and the ring of texels around a
#: chart that continues its triangles (a bilinear lookup at a chart's border reads it).
PADDING = 4
RING = 3


def uv_bits(size: int) -> int:
    """Bits a stored UV coordinate of a ``size``-texel atlas takes: a quarter texel."""
    return min(16, max(1, int(size - 1).bit_length()) + 2)


def quantize_uv(corner_uv: np.ndarray, bits: int) -> np.ndarray:
    """UVs in [0, 1] -> ``uint16`` on ``bits`` bits (same shape)."""
    return np.rint(np.clip(np.asarray(corner_uv, np.float64), 0.0, 1.0) * ((1 << bits) - 1)).astype(np.uint16)


def dequantize_uv(q: np.ndarray, bits: int) -> np.ndarray:
    """Inverse of :func:`quantize_uv`: ``float32``."""
    return (np.asarray(q, np.float64) / ((1 << bits) - 1)).astype(np.float32)


def uv_atlas(vertices: np.ndarray, faces: np.ndarray, size: int = 1024, padding: int = PADDING) -> np.ndarray:
    """Charts of a mesh packed into a square image (xatlas), seams splitting the UVs.

    Parameters
    ----------
    vertices, faces
        ``(V, 3)`` metres, ``(F, 3)``.
    size
        The image's side, texels.
    padding
        Texels between charts.

    Returns
    -------
    ``(F, 3, 2) float32`` texture coordinates of each triangle corner in [0, 1] (OBJ / OpenGL
    convention, ``v = 0`` at the image's bottom). A triangle xatlas leaves uncharted (no area,
    or one it drops) shrinks to a point: its first vertex's UV in a charted triangle (giving
    each corner its own vertex's UV would span charts and paint over them).
    """
    import xatlas

    v = np.asarray(vertices, np.float32)
    f = np.asarray(faces, np.uint32)
    atlas = xatlas.Atlas()
    atlas.add_mesh(v, f)
    pack = xatlas.PackOptions()
    pack.resolution = size
    pack.padding = padding
    pack.bilinear = True
    pack.rotate_charts = False  # a quarter faster here, and packs as tightly
    atlas.generate(pack_options=pack)
    vmap, idx, uvs = atlas[0]
    if len(idx) != len(f) or not np.array_equal(vmap[idx], f.astype(vmap.dtype)):
        raise RuntimeError("xatlas changed the triangles")  # it keeps them in order; this guards the assumption
    corner = uvs[idx].astype(np.float64)  # (F, 3, 2)
    flat = _flat(corner, size)
    if flat.any():
        vuv = np.zeros((len(v), 2))
        vuv[f[~flat].ravel()] = corner[~flat].reshape(-1, 2)
        corner[flat] = vuv[f[flat][:, :1]]
    return corner.astype(np.float32)


def _flat(corner: np.ndarray, size: int) -> np.ndarray:
    e1, e2 = corner[:, 1] - corner[:, 0], corner[:, 2] - corner[:, 0]
    return np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]) * size * size < 1e-9


@dataclass
class TexelMap:
    """Which surface point every used texel of an atlas shows.

    Attributes
    ----------
    size
        The image's side, texels.
    rows, cols
        ``(T,) int32`` the used texels (inside a chart, or in the ring around one); row 0 is
        the image's top.
    face
        ``(T,) int32`` the triangle each shows.
    bary
        ``(T, 3) float64`` its barycentric coordinates in that triangle (clamped into it).
    gutter
        ``(size, size) int32`` for every texel, the flat index (``row * size + col``) of the
        nearest used texel: a whole image is ``used_values[nearest]`` (the gutter copies the
        charts' borders, so nothing bleeds at a seam and a video codec sees smooth gutters).
    """

    size: int
    rows: np.ndarray
    cols: np.ndarray
    face: np.ndarray
    bary: np.ndarray
    gutter: np.ndarray

    def image(self, values: np.ndarray) -> np.ndarray:
        """``(T, C)`` values of the used texels -> ``(size, size, C)`` image, gutter filled."""
        img = np.zeros((self.size * self.size, values.shape[1]), values.dtype)
        img[self.rows.astype(np.int64) * self.size + self.cols] = values
        return img[self.gutter].reshape(self.size, self.size, -1)

    def points(self, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
        """``(T, 3) float64`` the used texels' surface points on a mesh of these faces."""
        tri = np.asarray(vertices, np.float64)[np.asarray(faces)[self.face]]
        return np.einsum("nk,nkj->nj", self.bary, tri)


def texel_map(corner_uv: np.ndarray, size: int, ring: int = RING) -> TexelMap:
    """Rasterise an atlas's triangles into its texels.

    Parameters
    ----------
    corner_uv
        ``(F, 3, 2)`` texture coordinates of each triangle corner (:func:`uv_atlas`).
    size
        The image's side, texels.
    ring
        Texels around every chart that continue its border triangles.

    Returns
    -------
    TexelMap
    """
    from PIL import Image, ImageDraw
    from scipy import ndimage

    corner = np.asarray(corner_uv, np.float64)
    flat = _flat(corner, size)
    # each triangle's face index into the texels it covers (PIL: the polygon fill rule)
    ids = Image.new("I", (size, size), -1)
    draw = ImageDraw.Draw(ids)
    px = np.stack([corner[..., 0] * size, (1.0 - corner[..., 1]) * size], -1)  # texel i spans [i, i + 1)
    for n in np.flatnonzero(~flat):
        tri = px[n] - 0.5  # PIL puts pixel centres at integer coordinates
        # the outline too: the texels a chart's border crosses belong to the chart, so a
        # bilinear lookup at a border corner reads the chart, not the gutter
        draw.polygon([tuple(t) for t in tri], fill=int(n), outline=int(n))
    fid = np.asarray(ids, np.int64)
    dist, (iy, ix) = ndimage.distance_transform_edt(fid < 0, return_indices=True)
    own = fid >= 0
    near = ~own & (dist <= ring)
    fid = np.where(near, fid[iy, ix], fid)
    yy, xx = np.nonzero(own | near)
    fa = fid[yy, xx]
    # barycentric coordinates of each texel centre in its triangle, clamped into it
    c = np.stack([(xx + 0.5), (yy + 0.5)], -1)
    a, b, d = px[fa, 0], px[fa, 1], px[fa, 2]
    v0, v1, v2 = b - a, d - a, c - a
    den = v0[:, 0] * v1[:, 1] - v1[:, 0] * v0[:, 1]
    den = np.where(np.abs(den) < 1e-12, 1e-12, den)
    l1 = (v2[:, 0] * v1[:, 1] - v1[:, 0] * v2[:, 1]) / den
    l2 = (v0[:, 0] * v2[:, 1] - v2[:, 0] * v0[:, 1]) / den
    bary = np.clip(np.stack([1 - l1 - l2, l1, l2], -1), 0, 1)
    bary /= np.maximum(bary.sum(1, keepdims=True), 1e-12)
    _, (gy, gx) = ndimage.distance_transform_edt(fid < 0, return_indices=True)
    return TexelMap(size, yy.astype(np.int32), xx.astype(np.int32), fa.astype(np.int32), bary,
                    (gy * size + gx).astype(np.int32))


def remap_corners(values: np.ndarray, faces_from: np.ndarray, faces_to: np.ndarray) -> np.ndarray:
    """Per-corner values of one mesh's faces for the same triangles listed in another order.

    Parameters
    ----------
    values
        ``(F, 3, C)`` one value per corner of ``faces_from``.
    faces_from, faces_to
        ``(F, 3)`` the same triangles (as vertex sets), in any order and corner rotation
        (a codec may reorder them).

    Returns
    -------
    ``(F, 3, C)`` the values per corner of ``faces_to``.

    Raises
    ------
    ValueError
        The two lists are not the same triangles.
    """
    a = np.asarray(faces_from, np.int64)
    b = np.asarray(faces_to, np.int64)
    if a.shape != b.shape:
        raise ValueError(f"{len(a)} faces against {len(b)}")
    ka, kb = np.sort(a, axis=1), np.sort(b, axis=1)
    oa = np.lexsort(ka.T[::-1])
    ob = np.lexsort(kb.T[::-1])
    if not np.array_equal(ka[oa], kb[ob]):
        raise ValueError("the face lists are not the same triangles")
    src = np.empty(len(b), np.int64)
    src[ob] = oa  # faces_to[i] is faces_from[src[i]]
    fa = a[src]  # (F, 3) in faces_to's order, corners in faces_from's rotation
    # which corner of fa holds each corner of b's vertex
    pos = np.argmax(fa[:, None, :] == b[:, :, None], axis=2)  # (F, 3)
    return np.asarray(values)[src[:, None], pos]
