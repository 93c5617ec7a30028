#!/usr/bin/env bash
# Regenerates materials/munsell/ from the npm package munsell@1.1.6 (munsell.js, MPL-2.0), and
# tests/color/munsell_js_reference.csv (conversions by munsell.js itself, for the tests).
# Usage: tools/munsell/generate.sh            (needs node + npm and access to the npm registry)
# The package is unpacked into a temporary directory (never installed into the tree); extract.js
# reads its compiled MRD module and writes the tables as CSV. The output is deterministic, so a
# regeneration that changes nothing leaves `git diff materials/munsell` empty.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
out="$repo/materials/munsell"
version="1.1.6"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

(cd "$tmp" && npm pack --silent "munsell@$version" >/dev/null)
tar -xzf "$tmp/munsell-$version.tgz" -C "$tmp"
pkg="$tmp/package"
integrity="$(cd "$tmp" && sha256sum "munsell-$version.tgz" | cut -d' ' -f1)"

mkdir -p "$out"
node "$here/extract.js" "$pkg" "$out" "$version" "$integrity"
cp "$pkg/LICENSE" "$out/LICENSE-MPL-2.0.txt"
# Reference conversions by munsell.js itself for the tests (tests/color/munsell_js_reference.csv).
node "$here/reference.js" "$pkg" > "$repo/tests/color/munsell_js_reference.csv"
echo "wrote $out (munsell@$version, tarball sha256 $integrity)"
