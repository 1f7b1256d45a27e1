"""Synthetic colour for synthetic scans: an albedo fixed to the body surface, as a camera sees it.

The albedo is a procedural function of a point's position on the subject's *rest-pose*
body (metres), so the same anatomical point has the same albedo in every frame and pose:

* clothing by height on the rest body: trousers (a 4 cm check), a shirt (3.5 cm stripes),
  skin elsewhere (hands, neck, head), each in colours drawn from the seed;
* mottling: a sum of random 3-D sinusoids with wavelengths of 2-5 cm;

every edge soft, as a camera's optics make a printed edge (band-limited detail that a
15-20k-vertex mesh, about 1 cm between vertices, can carry);
* ``fine``: a 4-8 mm weave on top, detail finer than a 15-20k-vertex scan's vertex
  spacing (about 1 cm), which only a texture can carry (a 1024^2 atlas of a body has
  texels of about 1.5 mm).

What a camera adds per frame (:func:`camera_response`): an exposure and white-balance
flicker of a few per cent and 8-bit sensor noise. The *ground-truth colour* of a scan point
is its albedo, without the flicker or the noise.

Textured scans (:func:`texture_atlas`) get a fresh UV atlas every frame (xatlas on that
frame's mesh: seams split the UVs, not the positions) and an image in which every texel
holds the albedo of the surface point it covers.
"""

from __future__ import annotations

import numpy as np

#: Per-frame flicker of a capture, relative: exposure (all channels) and white balance (each).
EXPOSURE_FLICKER = 0.03
WHITE_BALANCE_FLICKER = 0.015
#: Sensor noise standard deviation, on the 8-bit scale.
SENSOR_NOISE_8BIT = 1.5


#: Pattern scales (module docstring): check cell, stripe period (metres), mottling amplitude.
CHECK_CELL_M = 0.025
STRIPE_PERIOD_M = 0.045
MOTTLE = 0.12


def _palette(rng: np.random.Generator) -> dict[str, np.ndarray]:
    skin = np.array([0.85, 0.64, 0.52]) * rng.uniform(0.45, 1.05) ** np.array([0.8, 1.0, 1.2])
    hue = rng.uniform(0, 2 * np.pi, 2)

    def cloth(h: float, lo: float, hi: float) -> np.ndarray:
        base = 0.5 + 0.38 * np.cos(h + np.array([0.0, 2.094, 4.189]))
        return np.clip(base * rng.uniform(lo, hi), 0.04, 0.96)

    shirt, trousers = cloth(hue[0], 0.7, 1.1), cloth(hue[1], 0.35, 0.75)
    # the second shade of each garment: a printed pattern in a related colour
    return {"skin": np.clip(skin, 0.05, 0.95), "shirt": shirt, "shirt2": np.clip(shirt * 0.8 + 0.05, 0, 1),
            "trousers": trousers, "trousers2": np.clip(trousers * 0.8, 0, 1)}


def albedo(points: np.ndarray, rest_height: tuple[float, float], seed: int = 0, fine: bool = False) -> np.ndarray:
    """The albedo at rest-pose body points.

    Parameters
    ----------
    points
        ``(N, 3)`` points on the subject's rest-pose body, metres (z up).
    rest_height
        ``(z_min, z_max)`` of the rest-pose body, metres: clothing is placed by height.
    seed
        Picks the colours and the mottling (one per subject).
    fine
        Add the millimetre-scale weave and speckle (for textures).

    Returns
    -------
    ``(N, 3) float32`` sRGB in [0, 1].
    """
    p = np.asarray(points, np.float64)
    rng = np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(41,)))
    pal = _palette(rng)
    z0, z1 = rest_height
    h = (p[:, 2] - z0) / max(z1 - z0, 1e-6)
    out = np.empty((len(p), 3))
    # trousers: a 5 cm check (2.5 cm cells) between the ankles and the hips, with soft edges
    # (a camera's optics blur a printed edge: every pattern here is band-limited)
    legs = (h > 0.045) & (h < 0.47)
    q = np.sin(np.pi * p / CHECK_CELL_M).prod(1)
    chk = 0.5 + 0.5 * np.tanh(q / 0.35)
    out[legs] = pal["trousers"] * chk[legs, None] + pal["trousers2"] * (1 - chk[legs, None])
    # shirt: 4.5 cm stripes from the hips to the neck (sleeves included)
    torso = (h >= 0.47) & (h < 0.815)
    stripe = 0.5 + 0.5 * np.sin(2 * np.pi * p[:, 2] / STRIPE_PERIOD_M)
    out[torso] = pal["shirt"] * stripe[torso, None] + pal["shirt2"] * (1 - stripe[torso, None])
    skin = ~(legs | torso)
    out[skin] = pal["skin"]
    out[h <= 0.045] = np.array([0.12, 0.1, 0.09])  # shoes
    # mottling: random 3-D sinusoids, wavelengths 2-5 cm, a few per cent
    k = rng.normal(size=(12, 3))
    k *= (2 * np.pi / rng.uniform(0.02, 0.05, 12) / np.linalg.norm(k, axis=1))[:, None]
    ph = rng.uniform(0, 2 * np.pi, 12)
    mott = np.sin(p @ k.T + ph).mean(1) * MOTTLE
    out *= (1.0 + mott)[:, None]
    if fine:
        kf = rng.normal(size=(8, 3))
        kf *= (2 * np.pi / rng.uniform(0.004, 0.008, 8) / np.linalg.norm(kf, axis=1))[:, None]
        phf = rng.uniform(0, 2 * np.pi, 8)
        weave = np.sin(p @ kf.T + phf).mean(1) * 0.25
        out *= (1.0 + weave)[:, None]
    return np.clip(out, 0.0, 1.0).astype(np.float32)


def frame_gains(n_frames: int, seed: int = 0) -> np.ndarray:
    """``(N, 3) float64`` per-frame RGB gains: exposure x white-balance flicker (around 1)."""
    rng = np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(43,)))
    expo = np.exp(rng.normal(0, EXPOSURE_FLICKER, (n_frames, 1)))
    wb = 1.0 + rng.normal(0, WHITE_BALANCE_FLICKER, (n_frames, 3))
    return expo * wb


def camera_response(albedo_rgb: np.ndarray, gain: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """What a camera records of an albedo: ``(N, 3)`` in [0, 1] x ``(3,)`` gain, plus 8-bit
    sensor noise, clipped, as ``(N, 3) uint8``."""
    c = np.asarray(albedo_rgb, np.float64) * np.asarray(gain)[None, :] * 255.0
    c = c + rng.normal(0, SENSOR_NOISE_8BIT, c.shape)
    return np.clip(np.rint(c), 0, 255).astype(np.uint8)


def texture_atlas(vertices: np.ndarray, faces: np.ndarray, rest_points: np.ndarray, rest_height: tuple[float, float],
                  gain: np.ndarray, rng: np.random.Generator, size: int = 1024, seed: int = 0
                  ) -> tuple[np.ndarray, np.ndarray]:
    """A fresh UV atlas of one scan and its texture image.

    Parameters
    ----------
    vertices, faces
        ``(V, 3)``, ``(F, 3)`` the scan.
    rest_points
        ``(V, 3)`` each scan vertex's ground-truth point on the rest-pose body, metres.
    rest_height
        ``(z_min, z_max)`` of the rest-pose body.
    gain
        ``(3,)`` this frame's camera gain (:func:`frame_gains`).
    rng
        Sensor noise.
    size
        Image side, texels.
    seed
        The subject's albedo seed.

    Returns
    -------
    uv : ``(F, 3, 2) float32``
        Texture coordinates of each triangle corner (``v = 0`` at the image's bottom).
    image : ``(size, size, 3) uint8``
        The albedo of each covered texel's surface point through the camera response; the
        gutter around the charts is filled from the nearest chart texel (no seams bleed).
    """
    from pano4d.ops.atlas import texel_map, uv_atlas

    corner = uv_atlas(vertices, faces, size)
    tm = texel_map(corner, size)
    pts = tm.points(rest_points, faces)
    vals = camera_response(albedo(pts, rest_height, seed, fine=True), gain, rng)
    return corner, tm.image(vals)
