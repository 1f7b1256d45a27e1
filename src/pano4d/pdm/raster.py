"""The paper's renderer: CM projection of every vertex, triangle rasterisation, z-buffer.

Each vertex is mapped with the concentric-mosaic projection (the "vertex shader"): its
azimuth gives the column, its position in the camera's vertical plane gives the row. A
point at azimuth ``alpha`` lies in the viewing planes of two columns, ``alpha`` (the near
side) and ``alpha + pi`` (beyond the axis), so every triangle is rasterised twice. Each
triangle's candidate pixels are the columns whose azimuth lies between its corners'
and the rows bounded by its corners' projections (widened by the chord sag, since
edges bend slightly in CM space); every candidate pixel is tested against the
triangle with an exact ray-triangle intersection, so coverage, depth and barycentrics
are exact (not interpolated) and the z-buffer keeps the nearest hit.

Special cases:

* the azimuth seam (``theta = 0 = 2 pi``): corner azimuths are unwrapped around the first
  corner and columns are taken modulo ``W``;
* triangles near the vertical axis (corner azimuths spanning more than ~30 degrees, or a
  corner on the axis): every column of their row range is tested.

Written with numba: no library rasterises this non-pinhole projection, and a NumPy
version spends its time building candidate lists (``bench/pdm.py`` compares).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from pano4d.pdm.camera import PDMCamera

_POLE_SPAN = math.radians(30.0)


@nb.njit(cache=True)
def _vertex_shader(V, center, up, a, b):
    """CM coordinates of every vertex: azimuth in [0, 2 pi), components along a, b, u."""
    nv = V.shape[0]
    alpha = np.empty(nv)
    pa = np.empty(nv)
    pb = np.empty(nv)
    zz = np.empty(nv)
    two_pi = 2.0 * math.pi
    for i in range(nv):
        rx = V[i, 0] - center[0]
        ry = V[i, 1] - center[1]
        rz = V[i, 2] - center[2]
        zz[i] = rx * up[0] + ry * up[1] + rz * up[2]
        pa[i] = rx * a[0] + ry * a[1] + rz * a[2]
        pb[i] = rx * b[0] + ry * b[1] + rz * b[2]
        al = math.atan2(pb[i], pa[i])
        if al < 0.0:
            al += two_pi
        alpha[i] = al
    return alpha, pa, pb, zz


@nb.njit(cache=True, inline="always")
def _row_of(s, z, cx, cz, fx, fz, vx, vz, tan_half, H):
    # continuous row of the in-plane point (s, z) seen from the camera (cx, cz)
    wx = s - cx
    wz = z - cz
    wf = wx * fx + wz * fz
    wv = wx * vx + wz * vz
    if wf <= 1e-12:
        return 1e9 if wv > 0 else -1e9
    return (wv / wf / tan_half + 1.0) * H * 0.5 - 0.5


@nb.njit(cache=True, parallel=True, fastmath=True)
def _raster_kernel(F, alpha, pa, pb, zz, radius, phis, tan_half, W, H, zbuf, fbuf, ubuf, vbuf):
    P = phis.shape[0]
    nf = F.shape[0]
    two_pi = 2.0 * math.pi
    ck = np.empty(W)
    sk = np.empty(W)
    for k in range(W):
        th = two_pi * (k + 0.5) / W
        ck[k] = math.cos(th)
        sk[k] = math.sin(th)
    tj = np.empty(H)
    nj = np.empty(H)
    for j in range(H):
        tj[j] = (2.0 * (j + 0.5) / H - 1.0) * tan_half
        nj[j] = math.sqrt(1.0 + tj[j] * tj[j])
    for p in nb.prange(P):
        phi = phis[p]
        cphi = math.cos(phi)
        sphi = math.sin(phi)
        # In the viewing plane of column k, coordinates (s, z): s along h(theta_k), z up.
        # The camera sits at (R cos phi, R sin phi), looks along f2 = (-cos phi, -sin phi);
        # image-down is v2 = (sin phi, -cos phi). Row j's ray is f2 + t_j v2 (norm nj).
        cx, cz = radius * cphi, radius * sphi
        fx, fz = -cphi, -sphi
        vx, vz = sphi, -cphi
        zb = zbuf[p]
        fb = fbuf[p]
        ub = ubuf[p]
        vb = vbuf[p]
        # Near sides first: the far-side pass then finds the z-buffer mostly filled and
        # skips occluded columns after a few comparisons against a depth lower bound.
        for side in range(2):
          for fi in range(nf):
            i0, i1, i2 = F[fi, 0], F[fi, 1], F[fi, 2]
            a0 = alpha[i0]
            a1 = alpha[i1]
            a2 = alpha[i2]
            if a1 - a0 > math.pi:
                a1 -= two_pi
            elif a0 - a1 > math.pi:
                a1 += two_pi
            if a2 - a0 > math.pi:
                a2 -= two_pi
            elif a0 - a2 > math.pi:
                a2 += two_pi
            amin = min(a0, a1, a2)
            amax = max(a0, a1, a2)
            r0 = pa[i0] * pa[i0] + pb[i0] * pb[i0]
            r1 = pa[i1] * pa[i1] + pb[i1] * pb[i1]
            r2 = pa[i2] * pa[i2] + pb[i2] * pb[i2]
            pole = (amax - amin) > _POLE_SPAN or min(r0, r1, r2) < 1e-18
            lower = 0.0
            jb_lo = 0
            jb_hi = H - 1
            if pole:
                if side == 1:
                    continue
                k_lo = 0
                k_hi = W - 1
            else:
                off = 0.0 if side == 0 else math.pi
                # columns whose azimuth lies in [amin, amax] (+ pi for the far side)
                k_lo = int(math.ceil((amin + off) * W / two_pi - 0.5 - 1e-9))
                k_hi = int(math.floor((amax + off) * W / two_pi - 0.5 + 1e-9))
                if side == 1:
                    # the segment lies in the box s in [-rho_max, -rho_min cos(span/2)],
                    # z in [z_min, z_max]: a depth lower bound and a row range for the
                    # occlusion test
                    s_lo = -math.sqrt(max(r0, r1, r2))
                    s_hi = -math.sqrt(min(r0, r1, r2)) * math.cos(0.5 * (amax - amin))
                    z_lo = min(zz[i0], zz[i1], zz[i2])
                    z_hi = max(zz[i0], zz[i1], zz[i2])
                    ds_ = max(s_lo - cx, 0.0, cx - s_hi)
                    dz_ = max(z_lo - cz, 0.0, cz - z_hi)
                    lower = math.sqrt(ds_ * ds_ + dz_ * dz_)
                    rr_lo = 1e30
                    rr_hi = -1e30
                    for ci in range(4):
                        rr = _row_of(s_lo if ci < 2 else s_hi, z_lo if ci % 2 == 0 else z_hi,
                                     cx, cz, fx, fz, vx, vz, tan_half, H)
                        rr_lo = min(rr_lo, rr)
                        rr_hi = max(rr_hi, rr)
                    jb_lo = max(0, int(math.ceil(rr_lo - 1e-7)))
                    jb_hi = min(H - 1, int(math.floor(rr_hi + 1e-7)))
                    if jb_lo > jb_hi:
                        continue
            for kk in range(k_lo, k_hi + 1):
                k = kk % W
                if lower > 0.0:
                    occluded = True
                    for j in range(jb_lo, jb_hi + 1):
                        if zb[j, k] > lower:
                            occluded = False
                            break
                    if occluded:
                        continue
                c_, s_ = ck[k], sk[k]
                # signed distances of the corners to the column's plane (normal -s a + c b)
                # and their in-plane coordinates: the triangle meets the plane in a segment
                d0 = -s_ * pa[i0] + c_ * pb[i0]
                d1 = -s_ * pa[i1] + c_ * pb[i1]
                d2 = -s_ * pa[i2] + c_ * pb[i2]
                p0 = d0 > 0.0
                p1 = d1 > 0.0
                p2 = d2 > 0.0
                if p0 == p1 and p1 == p2:
                    continue
                # the lone corner (sign differs from the other two) and its two edges
                if p1 == p2:
                    la, lb, lc, da, db, dc = i0, i1, i2, d0, d1, d2
                    ka = 0
                elif p0 == p2:
                    la, lb, lc, da, db, dc = i1, i2, i0, d1, d2, d0
                    ka = 1
                else:
                    la, lb, lc, da, db, dc = i2, i0, i1, d2, d0, d1
                    ka = 2
                sa = c_ * pa[la] + s_ * pb[la]
                l0 = da / (da - db)
                sb = c_ * pa[lb] + s_ * pb[lb]
                e_s0 = sa + l0 * (sb - sa)
                e_z0 = zz[la] + l0 * (zz[lb] - zz[la])
                l1 = da / (da - dc)
                sc = c_ * pa[lc] + s_ * pb[lc]
                e_s1 = sa + l1 * (sc - sa)
                e_z1 = zz[la] + l1 * (zz[lc] - zz[la])
                # barycentrics of corners 1 and 2 at the two segment ends (corner 0 is implied)
                b01 = 0.0
                b02 = 0.0
                b11 = 0.0
                b12 = 0.0
                if ka == 0:
                    b01 = l0
                    b12 = l1
                elif ka == 1:
                    b01, b02 = 1.0 - l0, l0
                    b11 = 1.0 - l1
                else:
                    b02 = 1.0 - l0
                    b12, b11 = 1.0 - l1, l1
                ra = _row_of(e_s0, e_z0, cx, cz, fx, fz, vx, vz, tan_half, H)
                rb = _row_of(e_s1, e_z1, cx, cz, fx, fz, vx, vz, tan_half, H)
                j_lo = max(0, int(math.ceil(min(ra, rb) - 1e-7)))
                j_hi = min(H - 1, int(math.floor(max(ra, rb) + 1e-7)))
                if j_lo > j_hi:
                    continue
                # ray C + t D_j meets the segment P0 + lam E:  t = (W x E) / (D x E),
                # lam = (W x D) / (D x E), W = P0 - C, D_j = f2 + t_j v2 (affine in t_j)
                Es = e_s1 - e_s0
                Ez = e_z1 - e_z0
                Ws = e_s0 - cx
                Wz = e_z0 - cz
                wxe = Ws * Ez - Wz * Es
                fxe = fx * Ez - fz * Es
                vxe = vx * Ez - vz * Es
                wxf = Ws * fz - Wz * fx
                wxv = Ws * vz - Wz * vx
                for j in range(j_lo, j_hi + 1):
                    t_ = tj[j]
                    den = fxe + t_ * vxe
                    if den == 0.0:
                        continue
                    lam = (wxf + t_ * wxv) / den
                    if lam < 0.0 or lam > 1.0:
                        continue
                    t = wxe / den * nj[j]
                    if t > 0.0 and t < zb[j, k]:
                        zb[j, k] = t
                        fb[j, k] = fi
                        ub[j, k] = b01 + lam * (b11 - b01)
                        vb[j, k] = b02 + lam * (b12 - b02)


@nb.njit(cache=True, parallel=True)
def finish_kernel(faces, fbuf, tbuf, ubuf, vbuf, oc, fc, vc, tj, nj, depth, bary, vert, points):
    """Depth, barycentrics, nearest corner and 3D points of every pixel (parallel over views)."""
    P, H, W = fbuf.shape
    for p in nb.prange(P):
        for j in range(H):
            for k in range(W):
                fi = fbuf[p, j, k]
                if fi < 0:
                    depth[p, j, k] = 0.0
                    vert[p, j, k] = -1
                    for i in range(3):
                        bary[p, j, k, i] = 0.0
                        points[p, j, k, i] = 0.0
                    continue
                t = tbuf[p, j, k]
                u = ubuf[p, j, k]
                v = vbuf[p, j, k]
                w = 1.0 - u - v
                depth[p, j, k] = t
                bary[p, j, k, 0] = w
                bary[p, j, k, 1] = u
                bary[p, j, k, 2] = v
                c = 0
                if u > w and u >= v:
                    c = 1
                elif v > w and v > u:
                    c = 2
                vert[p, j, k] = faces[fi, c]
                s = t / nj[j]
                for i in range(3):
                    points[p, j, k, i] = oc[p, k, i] + s * (fc[p, k, i] + tj[j] * vc[p, k, i])


def raster_first_hits(vertices: np.ndarray, faces: np.ndarray, cam: PDMCamera
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Rasterise all PDMs of ``cam``.

    Returns
    -------
    face : ``(P, H, W) int32`` (-1 background), t : ``(P, H, W) float64`` (inf background),
    u, v : ``(P, H, W) float64`` barycentrics of corners 1 and 2.
    """
    P, H, W = cam.n_views, cam.height, cam.width
    u_ax, a_ax, b_ax = cam.axes
    zbuf = np.full((P, H, W), np.inf)
    fbuf = np.full((P, H, W), -1, np.int32)
    ubuf = np.zeros((P, H, W))
    vbuf = np.zeros((P, H, W))
    alpha, pa, pb, zz = _vertex_shader(np.ascontiguousarray(vertices, np.float64),
                                       np.asarray(cam.center, np.float64), u_ax, a_ax, b_ax)
    _raster_kernel(np.ascontiguousarray(faces, np.int64), alpha, pa, pb, zz, float(cam.radius),
                   np.deg2rad(np.asarray(cam.latitudes_deg, np.float64)), float(np.tan(np.deg2rad(cam.fov_deg) / 2)),
                   W, H, zbuf, fbuf, ubuf, vbuf)
    return fbuf, zbuf, ubuf, vbuf
