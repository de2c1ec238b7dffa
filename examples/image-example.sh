#!/usr/bin/env bash
# Rebuilds the example of docs/image.md: the synthetic lab photo and its half-size overlay
# (written by the docs-example unit test), its photo.json, the silhouettes of a small
# simulated pile and the comparison plot, into docs/image/.
# Usage: examples/image-example.sh [BUILD_DIR]   (run from the repository root)
set -euo pipefail
build=${1:-build}
out=docs/image
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"

REPOSE_WRITE_DOCS_IMAGE="$out" "$build/unit_tests" --gtest_filter='ImageDocsExample.*' > /dev/null
"$build/repose" photo "$out/lab-pile.jpg" --mm-per-px 0.7 --out "$tmp/photo"
cp "$tmp/photo/photo.json" "$out/photo.json"

"$build/repose" run P-Steel --set sample.count=600 \
  --set container.inner_diameter=0.10 --set container.height=0.30 \
  --set pairs.pellet-pellet.mu_s=0.6 --set pairs.pellet-pellet.mu_r=0.5 \
  --set pairs.pellet-steel.mu_s=0.6 --set pairs.pellet-steel.mu_r=0.5 \
  --threads 1 --quiet --out "$tmp/run"
cp "$tmp/run/silhouette-+x.png" "$tmp/run/silhouette-+x-overlay.png" "$out/"
"$build/repose" compare "$tmp/run" "$out/photo.json" --out "$tmp/compare"
cp "$tmp/compare/compare.png" "$tmp/compare/compare.svg" "$out/"
# The run's image object, for the numbers quoted in docs/image.md.
jq "{angle, image}" "$tmp/run/result.json" > "$out/run-image.json"
cp "$tmp/compare/compare.json" "$out/compare.json"
ls -la "$out"
