#!/usr/bin/env bash
# Rebuilds ../vendor/viewer.bundle.js (three.js + OrbitControls + GLTFLoader + viewer.js) from the
# npm registry's pinned packages (package-lock.json).  The bundle is committed: pano4d needs no
# Node.js at install or view time.  three.js is MIT licensed (../vendor/THREE_LICENSE).
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
npm run build
cp node_modules/three/LICENSE ../vendor/THREE_LICENSE
