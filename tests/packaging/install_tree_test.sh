#!/usr/bin/env bash
# cmake --install into a DESTDIR stage installs exactly the expected files (docs/packaging.md),
# with directories 0755 and the bash completion parsing.
#   install_tree_test.sh BUILD_DIR SOURCE_DIR LIBDIR
set -euo pipefail
build=$1 source=$2 libdir=$3
id=io.github.gyropanel.Gyropanel
stage=$(mktemp -d /tmp/gyropanel-install-XXXXXX)
trap 'rm -rf "$stage"' EXIT
DESTDIR=$stage cmake --install "$build" --prefix /opt/gyropanel >/dev/null
root=$stage/opt/gyropanel

{
  echo bin/gyropanel
  echo "$libdir/gyropanel/gyropanel-gui.so"
  echo "share/applications/$id.desktop"
  echo "share/mime/packages/$id.xml"
  echo "share/icons/hicolor/scalable/apps/$id.svg"
  for size in 16 32 48 64 128 256; do echo "share/icons/hicolor/${size}x${size}/apps/$id.png"; done
  echo "share/metainfo/$id.metainfo.xml"
  echo share/man/man1/gyropanel.1.gz
  echo share/bash-completion/completions/gyropanel
  echo share/doc/gyropanel/copyright
  echo share/doc/gyropanel/changelog.gz
  (cd "$source" && for f in flights/*.csv lessons/*.toml; do echo "share/gyropanel/$f"; done)
  (cd "$source/assets" && for f in aircraft/*.toml magnetic/*; do echo "share/gyropanel/$f"; done)
} | sort >"$stage/expected"
(cd "$root" && find . -type f -o -type l | sed 's|^\./||' | sort) >"$stage/actual"
if ! diff -u "$stage/expected" "$stage/actual"; then
  echo "install_tree_test: the installed files differ from the expected ones (- expected, + installed)" >&2
  exit 1
fi

bad_dirs=$(find "$root" -type d ! -perm 0755)
if [[ -n $bad_dirs ]]; then
  echo "install_tree_test: directories not 0755:" >&2
  echo "$bad_dirs" >&2
  exit 1
fi
[[ -x $root/bin/gyropanel ]] || { echo "install_tree_test: bin/gyropanel is not executable" >&2; exit 1; }
bash -n "$root/share/bash-completion/completions/gyropanel"
gzip -t "$root/share/man/man1/gyropanel.1.gz" "$root/share/doc/gyropanel/changelog.gz"
echo "install_tree_test: $(wc -l <"$stage/expected") files, as expected"
