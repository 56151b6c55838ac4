#!/usr/bin/env bash
# Same-mesh benchmark of issue #4: OpenFOAM's rhoCentralFoam against the
# aero-host Euler solver on one gmsh mesh of the M = 2, 10 deg cone (quarter
# sector, symmetry planes), both on all cores of this machine. Prints the
# wall time until the aft-half mean wall pressure settles (identical
# criterion for both codes, see aero_host::peer::settling_time) and the
# error against Taylor-Maccoll. Minutes long: not part of CI.
#
# Usage: scripts/openfoam-cone-benchmark.sh [output-dir]
# Environment: MAX_SIZE (gmsh largest element, default 0.0195 m: ~83 k tets),
# PROCS (default 2), END_TIME (rhoCentralFoam end time in a_inf = L = 1
# units, default 1.5, i.e. 3 flow-throughs), MAX_CO (default 0.5),
# BAND_CP (settling band in Cp, default 1e-4).
# Needs: cargo, gmsh, /usr/bin/time (Debian package time), and Debian's openfoam
# package (1912) with mpirun. The measured run settled at t = 1.02 (docs/euler.md).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
out="$(mkdir -p "${1:-$repo/target/openfoam-cone-benchmark}" && cd "${1:-$repo/target/openfoam-cone-benchmark}" && pwd)"
max_size="${MAX_SIZE:-0.0195}"
procs="${PROCS:-2}"
end_time="${END_TIME:-1.5}"
max_co="${MAX_CO:-0.5}"
band_cp="${BAND_CP:-1e-4}"

# Debian's openfoam has its binaries in /usr/bin and finds its etc/ files
# through WM_PROJECT_DIR; its etc/bashrc fails (no foamCleanPath), so it is
# not sourced.
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
if [[ $(id -u) == 0 ]]; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
for tool in /usr/bin/time gmsh gmshToFoam changeDictionary topoSet checkMesh decomposePar rhoCentralFoam; do
    command -v "$tool" >/dev/null || { echo "missing $tool (apt-get install time gmsh openfoam)" >&2; exit 1; }
done
if ((procs > 1)); then
    command -v mpirun >/dev/null || { echo "missing mpirun" >&2; exit 1; }
fi

say() { echo "==> $*"; }
load() { echo "    load: $(uptime | sed 's/.*load average: //') ($1)"; }
timed() { # label, command...: wall and CPU seconds into $out/time.<label>
    local label=$1
    shift
    /usr/bin/time -f "%e s wall, %U s user, %S s sys" -o "$out/time.$label" "$@"
}
show_time() { echo "    process $1: $(cat "$out/time.$1")"; }

say "building the aero-host benchmark driver"
(cd "$repo" && cargo build --release -q -p aero-host --example cone_benchmark)
driver="$repo/target/release/examples/cone_benchmark"

say "meshing (gmsh, max size $max_size m)"
"$driver" mesh --max-size "$max_size" --out "$out/cone.msh" | tee "$out/mesh.txt"

say "rhoCentralFoam case from scripts/openfoam-cone/ (end time $end_time, max Co $max_co, $procs processes)"
case_dir="$out/openfoam"
rm -rf "$case_dir"
cp -r "$repo/scripts/openfoam-cone" "$case_dir"
find "$case_dir" -type f -exec sed -i \
    -e "s/@END_TIME@/$end_time/g" -e "s/@MAX_CO@/$max_co/g" -e "s/@PROCS@/$procs/g" \
    -e "s/@MACH@/2/g" -e "s/@X_SPLIT@/0.5/g" {} +
(
    cd "$case_dir"
    gmshToFoam "$out/cone.msh" >log.gmshToFoam 2>&1
    changeDictionary >log.changeDictionary 2>&1
    topoSet >log.topoSet 2>&1
    checkMesh >log.checkMesh 2>&1 || { tail -30 log.checkMesh >&2; exit 1; }
    grep -E "^ +(points|cells):" log.checkMesh | sed 's/^ */    OpenFOAM mesh: /'
    grep -E "faceZoneSet coneAft now size" log.topoSet | sed 's/^ */    /'
    if ((procs > 1)); then
        decomposePar -force >log.decomposePar 2>&1
    fi
)

say "timed run: rhoCentralFoam"
load before
if ((procs > 1)); then
    (cd "$case_dir" && timed openfoam mpirun -np "$procs" rhoCentralFoam -parallel >log.rhoCentralFoam 2>&1)
else
    (cd "$case_dir" && timed openfoam rhoCentralFoam >log.rhoCentralFoam 2>&1)
fi
show_time openfoam
load after
grep -q "^End" "$case_dir/log.rhoCentralFoam" || { tail -30 "$case_dir/log.rhoCentralFoam" >&2; exit 1; }

say "timed run: aero-host ($procs threads)"
load before
timed aero-host "$driver" solve --mesh "$out/cone.msh" --threads "$procs" --history "$out/aero-host.csv" \
    2>"$out/log.aero-host" | tee "$out/aero-host.txt"
show_time aero-host
load after

say "result"
"$driver" report --ours "$out/aero-host.csv" --openfoam-log "$case_dir/log.rhoCentralFoam" \
    --openfoam-ranks "$procs" --band-cp "$band_cp" | tee "$out/report.md"
