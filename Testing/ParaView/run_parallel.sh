#!/usr/bin/env bash
# The plugin under MPI: `mpirun -np 2 pvbatch` gives the serial run's summary line (the same
# cell counts and objective), no error from any rank, and the documented placement (every
# remeshed cell on rank 0, rank 1 empty: the stages are not distributed, README).
#
# usage: run_parallel.sh PVBATCH MPIEXEC SCRIPT PLUGIN MESH    (SCRIPT: pipeline_summary.py)
# As root, OpenMPI wants --allow-run-as-root and the OMPI_ALLOW_RUN_AS_ROOT variables.
set -u
pvbatch=$1 mpiexec=$2 script=$3 plugin=$4 mesh=$5
if [ ! -f "$mesh" ]; then
  echo "SKIPPED: $mesh is absent (no shared folder)"
  exit 0
fi
as_root=()
if [ "$(id -u)" = 0 ]; then
  as_root=(--allow-run-as-root)
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
fail() { echo "run_parallel: $*"; exit 1; }

serial=$("$pvbatch" "$script" "$plugin" "$mesh" 2>&1) || { echo "$serial"; fail "serial pvbatch failed"; }
echo "serial:"; echo "$serial"
parallel=$("$mpiexec" "${as_root[@]}" -np 2 "$pvbatch" "$script" "$plugin" "$mesh" 2>&1) ||
  { echo "$parallel"; fail "mpiexec -np 2 pvbatch failed"; }
echo "parallel:"; echo "$parallel"

s=$(grep '^summary:' <<<"$serial")
p=$(grep '^summary:' <<<"$parallel")
[ -n "$s" ] || fail "no summary line from the serial run"
[ "$s" = "$p" ] || fail "the parallel summary differs from the serial one"
grep -qE '^ranks: 2, remeshed cells per rank \[[1-9][0-9]*, 0\]$' <<<"$parallel" ||
  fail "expected 2 ranks with every remeshed cell on rank 0"
# loguru marks VTK errors "ERR|"; vtkErrorMacro text starts with "ERROR:" without it.
if grep -qE 'ERR\||ERROR:|Error:' <<<"$parallel$serial"; then
  fail "errors in the output"
fi
echo "PASSED"
