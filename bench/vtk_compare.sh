#!/bin/sh
# psplat and VTK side by side: bench/vtk_compare.py with Debian's python3 (the one python3-vtk9
# serves), whatever python3 comes first on PATH. Arguments pass through (--help lists them).
exec /usr/bin/python3 "$(dirname "$0")/vtk_compare.py" "$@"
