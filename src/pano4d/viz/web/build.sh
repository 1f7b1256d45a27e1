#!/usr/bin/env bash
# Rebuilds ../vendor/viewer.bundle.js (three.js + OrbitControls + GLTFLoader, Draco's and xz-embedded's
# WebAssembly decoders, pano4d's .p4d decoder p4d.js with its SIMD kernel frame.wat, and viewer.js)
# from the npm registry's pinned packages (package-lock.json).  The bundle is committed: pano4d needs
# no Node.js at install or view time.  Licences: ../vendor/THREE_LICENSE (three.js, MIT),
# ../vendor/DRACO_LICENSE (Draco, Apache-2.0), ../vendor/XZ_DECOMPRESS_LICENSE (xz-decompress, MIT;
# xz-embedded, public domain).
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
npm run build
cp node_modules/three/LICENSE ../vendor/THREE_LICENSE
