#!/usr/bin/env bash
# The desktop integration files as the package installs them, checked by the desktop's own
# tools: the .desktop entry (desktop-file-validate; Exec takes a file, MimeType names both of
# Mensura's types), the shared-mime-info XML (update-mime-database builds a database from it in
# which a design and a model are recognised by name), and the AppStream metainfo both without
# a public URL (as built by default: no <url>, no <screenshots>) and with one (appstreamcli).
# Usage: desktop-files-test.sh SOURCE_DIR
set -uo pipefail
src=$1
work=$(mktemp -d /tmp/mensura-desktop-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAILED: $1"; failures=$((failures + 1)); }

desktop=$src/packaging/org.mensura.Mensura.desktop
desktop-file-validate "$desktop" || fail "desktop-file-validate"
grep -qx 'Exec=mensura %f' "$desktop" || fail "Exec does not take a file"
grep -qx 'MimeType=application/x-mensura-design;application/x-mensura-model;' "$desktop" ||
  fail "MimeType line"

mkdir -p "$work/mime/packages"
cp "$src/packaging/org.mensura.Mensura.mime.xml" "$work/mime/packages/org.mensura.Mensura.xml"
[ -f /usr/share/mime/packages/freedesktop.org.xml ] &&
  cp /usr/share/mime/packages/freedesktop.org.xml "$work/mime/packages/"
if update-mime-database "$work/mime" >"$work/mime.log" 2>&1 && ! grep -qi 'error\|warning' "$work/mime.log"; then
  grep -q '^[0-9]*:application/x-mensura-design:\*\.mensura-design\.json$' "$work/mime/globs2" ||
    fail "the design glob is not in the database"
  grep -q '^[0-9]*:application/x-mensura-model:\*\.mensura-model$' "$work/mime/globs2" ||
    fail "the model glob is not in the database"
  grep -q 'application/x-mensura-design application/json' "$work/mime/subclasses" ||
    fail "a design is not a kind of JSON"
else
  cat "$work/mime.log"; fail "update-mime-database"
fi

for urls in "" "-DMENSURA_HOMEPAGE_URL=https://mensura.test/ -DMENSURA_SCREENSHOT_URL=https://mensura.test/designer.png"; do
  # shellcheck disable=SC2086
  cmake -DMENSURA_METAINFO_IN="$src/packaging/org.mensura.Mensura.metainfo.xml" \
    -DMENSURA_METAINFO_OUT="$work/metainfo.xml" -DPROJECT_VERSION=0.0.0 $urls \
    -P "$src/packaging/Metainfo.cmake" || fail "Metainfo.cmake $urls"
  appstreamcli validate --no-net "$work/metainfo.xml" || fail "appstreamcli validate ($urls)"
  if [ -n "$urls" ]; then
    grep -q '<image>https://mensura.test/designer.png</image>' "$work/metainfo.xml" || fail "no screenshot"
    grep -q '<url type="homepage">https://mensura.test/</url>' "$work/metainfo.xml" || fail "no homepage"
  else
    ! grep -q '<url\|<screenshots' "$work/metainfo.xml" || fail "a URL without a public address"
  fi
  grep -q 'example\.\(invalid\|com\|org\)' "$work/metainfo.xml" && fail "a placeholder address"
done
grep -rq 'example\.invalid' "$src/CMakeLists.txt" "$src/packaging" && fail "example.invalid is left"
[ $failures -eq 0 ] && echo "desktop files: valid"
exit $((failures > 0))
