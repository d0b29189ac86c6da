#!/usr/bin/env bash
# Fetches the photographs of scripts/photo_prompts.tsv from their Debian packages (GPL-2+) into
# OUT_DIR as NAME.jpg (downloads two packages, about 110 MB; nothing is installed).
#   bash scripts/fetch_photo_prompts.sh [OUT_DIR]   (default out/photos)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-out/photos}"
TSV=scripts/photo_prompts.tsv
mkdir -p "$OUT"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
mapfile -t PKGS < <(grep -v '^#' "$TSV" | cut -f1 | sort -u)
(cd "$WORK" && apt-get download "${PKGS[@]}" >/dev/null)
for deb in "$WORK"/*.deb; do dpkg-deb -x "$deb" "$WORK/root"; done
# The archives that hold the textures: Sweet Home 3D's jar, OpenArena's pk3 (both zip files).
archive_of() {
  case "$1" in
    sweethome3d) echo "$WORK/root/usr/share/sweethome3d/sweethome3d.jar" ;;
    openarena-081-textures) echo "$WORK/root/usr/share/games/openarena/baseoa/pak4-textures.pk3" ;;
    *) echo "fetch_photo_prompts: no archive known for package $1" >&2; exit 2 ;;
  esac
}
grep -v '^#' "$TSV" | while IFS=$'\t' read -r pkg path name kind tiles; do
  python3 - "$(archive_of "$pkg")" "$path" "$OUT/$name.jpg" <<'PY'
import sys, zipfile
with zipfile.ZipFile(sys.argv[1]) as z, open(sys.argv[3], "wb") as f:
    f.write(z.read(sys.argv[2]))
PY
done
echo "fetch_photo_prompts: $(ls "$OUT" | wc -l) photographs in $OUT"
