#!/usr/bin/env bash
# The installed desktop entry and AppStream metainfo pass their validators.
#   validate_test.sh BUILD_DIR VERSION       (exit 77, skipped, when a validator is missing)
set -euo pipefail
build=$1 version=$2
id=io.github.gyropanel.Gyropanel
for tool in desktop-file-validate appstreamcli; do
  command -v "$tool" >/dev/null || { echo "validate_test: $tool missing (scripts/install-deps.sh)"; exit 77; }
done
tmp=$(mktemp -d /tmp/gyropanel-validate-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp" >/dev/null
desktop-file-validate "$tmp/share/applications/$id.desktop"
appstreamcli validate --no-net "$tmp/share/metainfo/$id.metainfo.xml"
grep -q "<release version=\"$version\"" "$tmp/share/metainfo/$id.metainfo.xml" || {
  echo "validate_test: the metainfo's release is not the project's version $version" >&2
  exit 1
}
grep -q '^Exec=gyropanel' "$tmp/share/applications/$id.desktop"
