#!/usr/bin/env bash
# Refreshes third_party/: the headers drake_systems.cc includes (the
# compiler's dependency list), copied from full source trees, with their
# licences. Usage: vendor.sh SOURCES, where SOURCES holds
#   drake/      Drake at the installed wheel's commit (pydrake/doc/drake/VERSION.TXT),
#               with drake/common/autodiff_config.h as the wheel's build wrote it
#   eigen/      Eigen at the release Drake pins (MODULE.bazel)
#   fmt/        fmt at the release Drake pins
#   pybind11/   pybind11 at the release Drake pins, Drake's patches applied
# (the layout of third_party/, each a full tree). Needs g++ and the Python headers.
set -euo pipefail
src=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
py_include=$(python3 -c "import sysconfig; print(sysconfig.get_paths()['include'])")
g++ -std=c++23 -M -I"$src/drake" -isystem "$src/eigen" -isystem "$src/fmt/include" \
    -isystem "$src/pybind11/include" -isystem "$py_include" "$here/drake_systems.cc" |
  tr ' \\' '\n\n' | grep "^$src/" | xargs -n1 realpath -s | sort -u |
  while read -r file; do
    rel=${file#"$src"/}
    mkdir -p "$here/third_party/$(dirname "$rel")"
    cp "$file" "$here/third_party/$rel"
  done
cp "$src/drake/LICENSE.TXT" "$here/third_party/drake/"
cp "$src/eigen/COPYING.MPL2" "$src/eigen/COPYING.README" "$here/third_party/eigen/"
cp "$src/fmt/LICENSE" "$here/third_party/fmt/"
cp "$src/pybind11/LICENSE" "$here/third_party/pybind11/"
du -sh "$here/third_party"
