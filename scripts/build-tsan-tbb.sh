#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds Debian's own oneTBB (the source package of the installed libtbb-dev, same version and
# patches) with ThreadSanitizer into PREFIX (default build/tsan-tbb), for the tsan CI stage.
#
# Why: TSan sees synchronisation only in instrumented code. Against Debian's uninstrumented
# libtbb it reported every hand-off of a task to a worker (and TBB's reuse of task memory) as a
# race; suppressing those would also have hidden races in hovcov's own tasks. With this build
# the tsan stage needs no suppressions at all.
#
# The sources come through apt (`apt-get source`, checked against the archive's signed Sources
# index with /usr/share/keyrings/debian-archive-keyring.gpg) from a private list directory, so
# the machine's apt configuration is not touched. Needs clang and dpkg-dev
# (scripts/install-deps.sh). Idempotent: skipped when PREFIX already holds this version.
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(realpath -m "${1:-build/tsan-tbb}")
version=$(dpkg-query -W -f='${source:Version}' libtbb-dev)
stamp=$prefix/.debian-version
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$version" ] && [ -d "$prefix/lib/cmake/TBB" ]; then
  echo "build-tsan-tbb: onetbb $version (TSan) already in $prefix" >&2
  exit 0
fi

work=$prefix.work
rm -rf "$work" "$prefix"
mkdir -p "$work/lists/partial" "$work/cache/archives/partial" "$work/src"
keyring=/usr/share/keyrings/debian-archive-keyring.gpg
{
  echo "deb-src [signed-by=$keyring] http://deb.debian.org/debian bookworm main"
  echo "deb-src [signed-by=$keyring] http://deb.debian.org/debian bookworm-updates main"
  echo "deb-src [signed-by=$keyring] http://deb.debian.org/debian-security bookworm-security main"
} >"$work/sources.list"
apt_opts=(-o "Dir::Etc::SourceList=$work/sources.list" -o Dir::Etc::SourceParts=/dev/null
          -o "Dir::State::Lists=$work/lists" -o "Dir::Cache=$work/cache" -o Debug::NoLocking=1
          -o APT::Sandbox::User=root -qq)
echo "build-tsan-tbb: fetching Debian's source package onetbb $version" >&2
apt-get "${apt_opts[@]}" update
(cd "$work/src" && apt-get "${apt_opts[@]}" source "onetbb=$version" >/dev/null)
src=$(find "$work/src" -mindepth 1 -maxdepth 1 -type d -name 'onetbb-*' | head -n 1)
[ -n "$src" ] || { echo "build-tsan-tbb: apt-get source gave no onetbb-* folder" >&2; exit 1; }

# oneTBB's own TBB_SANITIZE option adds -fsanitize=thread; only the core library is needed.
launcher=$(command -v ccache || true)
echo "build-tsan-tbb: building libtbb with ThreadSanitizer" >&2
cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DTBB_SANITIZE=thread \
  -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBB_STRICT=OFF -DTBBMALLOC_BUILD=OFF \
  -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib \
  ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher} >/dev/null
cmake --build "$work/build" --target install >/dev/null
echo "$version" >"$stamp"
rm -rf "$work"
echo "build-tsan-tbb: onetbb $version (TSan) installed in $prefix" >&2
