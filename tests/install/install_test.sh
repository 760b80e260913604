#!/usr/bin/env bash
# `cmake --install` end to end (docs/install.md): installs the build into a fresh prefix and moves
# the prefix elsewhere (an install is relocatable), then
#   - the man page is there;
#   - the installed executable, run from a directory without a gallery/, builds one quick gallery
#     case from PREFIX/share/rotorwake/gallery (it says which manifest it read) with its figures;
#   - a project outside the tree finds the package (find_package(rotorwake)), links
#     rotorwake::solver, and its program marches a rotor;
#   - cpack makes a .deb with the executable and the gallery under /usr.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR. Label `slow` (about 30 s on the 2-core machine).
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
mv "$scratch/prefix" "$scratch/moved"
prefix=$scratch/moved
[ -f "$prefix/share/man/man1/rotorwake.1" ] || fail "no man page in $prefix/share/man/man1"

mkdir "$scratch/work"
cd "$scratch/work"
"$prefix/bin/rotorwake" gallery --quick --only resolution-study-coarse --out g > gallery.log 2>&1 \
  || { cat gallery.log; fail "the installed gallery failed"; }
grep -q "gallery: cases of $prefix/share/rotorwake/gallery/manifest.yaml" gallery.log \
  || { cat gallery.log; fail "the installed executable did not read the installed gallery"; }
[ -f g/index.html ] || fail "no g/index.html"
ls g/resolution-study-coarse/*.png > /dev/null || fail "no figures in g/resolution-study-coarse"

cmake -S "$source/tests/install/consumer" -B consumer -DCMAKE_PREFIX_PATH="$prefix" \
  > consumer.log 2>&1 || { cat consumer.log; fail "find_package(rotorwake) failed"; }
cmake --build consumer > consumer-build.log 2>&1 || { cat consumer-build.log; fail "consumer build"; }
./consumer/consumer || fail "the consumer program failed"

(cd "$build" && cpack -G DEB -B "$scratch/deb" > "$scratch/cpack.log" 2>&1) \
  || { cat "$scratch/cpack.log"; fail "cpack -G DEB failed"; }
deb=$(ls "$scratch"/deb/*.deb)
contents=$(dpkg-deb -c "$deb")
for path in ./usr/bin/rotorwake ./usr/share/rotorwake/gallery/manifest.yaml \
  ./usr/share/man/man1/rotorwake.1 ./usr/lib/cmake/rotorwake/rotorwakeConfig.cmake; do
  grep -q " $path\$" <<< "$contents" || fail "$deb lacks $path"
done
echo "install_test: installed, relocated, gallery built, package found, $(basename "$deb") made"
