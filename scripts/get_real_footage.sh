#!/usr/bin/env bash
# Real camera footage, had offline: OpenCV's sample clip vtest.avi (people walking on a campus, filmed by a still
# camera, 768x576 at 10 fps, 795 frames), taken from Debian's opencv-doc package through apt (a package registry, so
# it works where only the registries are reachable). Licence: Apache-2.0 AND BSD-3-Clause, per the package's
# usr/share/doc/opencv-doc/copyright (samples/data falls under its `Files: *`).
#
#   scripts/get_real_footage.sh [DEB] [OUT]     # default: apt-get download opencv-doc; OUT = data/real
#
# The package's other clips are left out: Megamind.avi and Megamind_bugy.avi are an animation, and tree.avi (a hand
# in front of a tree) decodes to 68 frames at 15 fps, which is not a whole number of the model's 0.1 s periods.
set -euo pipefail

PACKAGE=opencv-doc
VERSION=4.6.0+dfsg-12
SHA256=4b12681df35878207ac7097dc66184b2ae552e4bf4ddd2af04a0f03ed0b8682a
CLIPS=(vtest.avi)
MEMBER=./usr/share/doc/opencv-doc/examples/data

deb=${1:-}
out=${2:-data/real}
fail() { echo "get_real_footage: $*" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ -z "$deb" ]; then
  deb=$work/${PACKAGE}_${VERSION}_all.deb
  (cd "$work" && apt-get download "$PACKAGE=$VERSION" >/dev/null 2>"$work/apt.log") ||
    fail "apt-get download $PACKAGE=$VERSION failed ($(tail -n 1 "$work/apt.log")); pass the .deb's path instead"
  deb=$(ls "$work"/*.deb)
fi
[ -f "$deb" ] || fail "$deb is not a file: pass the path of ${PACKAGE}_${VERSION}_all.deb"
found=$(sha256sum "$deb" | cut -d' ' -f1)
[ "$found" = "$SHA256" ] || fail "$deb has sha256 $found, not $SHA256 ($PACKAGE $VERSION): a different or damaged file"

mkdir -p "$out"
dpkg-deb --fsys-tarfile "$deb" | tar -x -C "$work" "${CLIPS[@]/#/$MEMBER/}" ./usr/share/doc/opencv-doc/copyright ||
  fail "cannot extract ${CLIPS[*]} from $deb"
for clip in "${CLIPS[@]}"; do
  mv "$work/$MEMBER/$clip" "$out/$clip"
done
# The licence travels with the clips (a .txt: the footage reader passes it by).
cp "$work/usr/share/doc/opencv-doc/copyright" "$out/opencv-doc.copyright.txt"
echo "${CLIPS[*]} -> $out/ (from Debian's $PACKAGE $VERSION, Apache-2.0 AND BSD-3-Clause: $out/opencv-doc.copyright.txt)"
