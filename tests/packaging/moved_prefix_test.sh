#!/usr/bin/env bash
# An install moved to another folder after install still works: the program finds its GUI
# module and its data relative to itself (docs/packaging.md).
#   moved_prefix_test.sh BUILD_DIR VERSION
set -euo pipefail
build=$(cd "$1" && pwd) version=$2
tmp=$(mktemp -d /tmp/gyropanel-moved-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/first" >/dev/null
mv "$tmp/first" "$tmp/moved"
exe=$tmp/moved/bin/gyropanel
data=$tmp/moved/share/gyropanel
cd "$tmp"  # not the source tree, nor the build folder
unset GYROPANEL_DATA_DIR
fail() { echo "moved_prefix_test: $*" >&2; exit 1; }

[[ $("$exe" --version) == "gyropanel $version" ]] || fail "--version says '$("$exe" --version)'"

"$exe" simulate "$data/flights/flight1.csv" >moved.txt
"$build/gyropanel" simulate "$data/flights/flight1.csv" >built.txt
cmp -s moved.txt built.txt || fail "simulate prints differently from the build folder's program"

# A bundled lesson by name, found in the moved prefix's share/gyropanel/lessons/.
"$exe" lesson check static-blockage >by_name.txt || fail "lesson check static-blockage failed"
grep -qF "$data/lessons/static-blockage.toml: ok" by_name.txt ||
  fail "lesson check static-blockage did not read the moved prefix's lesson: $(head -1 by_name.txt)"
# The build folder's program finds the same lesson by name in build/share/gyropanel/.
"$build/gyropanel" lesson check static-blockage >built_name.txt || fail "build/gyropanel lesson check static-blockage failed"
grep -qF "$build/share/gyropanel/lessons/static-blockage.toml: ok" built_name.txt ||
  fail "build/gyropanel did not read build/share/gyropanel/lessons/: $(head -1 built_name.txt)"
# Every installed lesson checks (each names its flight as ../flights/X.csv).
for lesson in "$data"/lessons/*.toml; do
  "$exe" lesson check "$lesson" >/dev/null || fail "lesson check $lesson failed"
done
# An aircraft profile from the moved prefix.
"$exe" simulate "$data/flights/flight2.csv" --aircraft "$data/aircraft/fast-trainer.toml" >/dev/null ||
  fail "simulate with the installed fast-trainer profile failed"

# The GUI module, loaded from the moved prefix's library folder, draws the panel headless.
"$exe" render "$data/flights/flight1.csv" --at 6:00 --size 320x200 --out panel.png ||
  fail "render failed (the GUI module was not found in the moved prefix?)"
[[ $(head -c 8 panel.png | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || fail "render wrote no PNG"
echo "moved_prefix_test: the moved install runs --version, simulate, lesson check and render"
