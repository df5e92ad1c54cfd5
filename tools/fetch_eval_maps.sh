#!/usr/bin/env bash
# The evaluation's public maps that the project does not ship (it ships maps of its own):
# fetched at a pinned commit, checked by SHA-256, into $OSMAG_EVAL_MAPS (default
# ../eval_maps beside the clone, where config/eval/{dev,test}/*.yaml look for them).
# Without them the evaluation skips those maps and says so.
set -euo pipefail
cd "$(dirname "$0")/.."
DEST=${OSMAG_EVAL_MAPS:-$(dirname "$PWD")/eval_maps}
mkdir -p "$DEST"
fetch() {  # repo commit path sha256
  local out="$DEST/$(basename "$3")"
  if [ -f "$out" ] && echo "$4  $out" | sha256sum -c --status; then
    echo "ok: $out"; return; fi
  curl -fsSL "https://raw.githubusercontent.com/$1/$2/$3" -o "$out.tmp"
  echo "$4  $out.tmp" | sha256sum -c --status || { rm -f "$out.tmp"; \
    echo "checksum mismatch: $1 $3" >&2; exit 1; }
  mv "$out.tmp" "$out"; echo "fetched: $out"
}
# The CAD-derived first floor of the SIST building, with Chinese and compound room names
# (public repository jiajiezhang7/osmAG-from-cad).
fetch jiajiezhang7/osmAG-from-cad 05bc537af39fe5a6c9216bcba66e9777defe3e83 \
  cad2osm/data/SIST/ag_osm/SIST-F1_texted.osm \
  9ba91cad0cab57dbb9f91f28c301d12767045060aba7dc3dc4104973b549e170
