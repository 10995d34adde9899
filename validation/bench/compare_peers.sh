#!/bin/bash
# dem2d beside LAMMPS in the same run, on the identical pile (docs/performance.md).
#
# Prepares the peers' benchmark piles with the peers' own inputs (../shared/peers: gen_init.py +
# lammps/in.prep), then times LAMMPS and dem2d alternately (A B A B ...) on each pile:
#   plain  block: LAMMPS gran/hooke/history (hh), 1 rank     vs dem2d --model plain,  1 thread
#   thesis block: LAMMPS granular + rolling sds (granroll)   vs dem2d --model thesis, 1 thread
#   threads block: dem2d 1 vs 2 threads (both models), LAMMPS 2 ranks (mpirun -np 2) for reference,
#                  and two one-thread dem2d runs at once on vCPUs 0 and 1 (what two processes get)
# and writes reports/performance/{results.json,report.md,cost_vs_n.{png,gp,dat}}.
# The figures mean something only on an otherwise idle machine: the load is recorded.
#
# usage: validation/bench/compare_peers.sh [--sizes "4500 18000 72000"] [--quick] [--reps R]
#          [--peers DIR] [--work DIR] [--dem2d BIN] [--out DIR] [--no-bits]
set -euo pipefail

usage() {
  cat <<'EOF'
usage: validation/bench/compare_peers.sh [options]
  --sizes "N ..."  pile sizes, any of 4500 18000 72000 (default: all three)
  --quick          timed steps divided by 4 (a check of the script, not a measurement)
  --reps R         pairs per configuration (default 3; fewer than 3 is refused)
  --peers DIR      the peers folder (default: <repo>/../shared/peers)
  --work DIR       work folder: copy of the peers, piles, logs (default: ${TMPDIR:-/tmp}/dem2d_compare_peers);
                   prepared piles found there are reused
  --dem2d BIN      the dem2d binary to time (default: build Release in <repo>/build-bench)
  --out DIR        report folder (default: <repo>/reports/performance)
  --no-bits        do not build and run the unit test that checks 1 and 2 threads give the same bits
EOF
}

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(git -C "$HERE" rev-parse --show-toplevel)"
CMDLINE="$(cd "$REPO" && printf '%q ' "validation/bench/$(basename "$0")" "$@")"
SIZES="4500 18000 72000"
QUICK=0
REPS=3
PEERS="$REPO/../shared/peers"
WORK="${TMPDIR:-/tmp}/dem2d_compare_peers"
DEM2D=""
OUT="$REPO/reports/performance"
BITS=1
while [ $# -gt 0 ]; do
  case "$1" in
    --sizes) SIZES="$2"; shift 2;;
    --quick) QUICK=1; shift;;
    --reps) REPS="$2"; shift 2;;
    --peers) PEERS="$2"; shift 2;;
    --work) WORK="$2"; shift 2;;
    --dem2d) DEM2D="$2"; shift 2;;
    --out) OUT="$2"; shift 2;;
    --no-bits) BITS=0; shift;;
    -h|--help) usage; exit 0;;
    *) echo "compare_peers.sh: unknown option '$1' (see --help)" >&2; exit 2;;
  esac
done
case "$REPS" in ''|*[!0-9]*) echo "compare_peers.sh: --reps '$REPS' is not a whole number" >&2; exit 2;; esac
if [ "$REPS" -lt 3 ]; then
  echo "compare_peers.sh: --reps $REPS: at least 3 pairs per configuration are needed for a median" >&2; exit 2
fi
for N in $SIZES; do
  case $N in 4500|18000|72000) ;; *)
    echo "compare_peers.sh: --sizes: N = $N is not one of the peers' piles (4500 18000 72000)" >&2; exit 2;;
  esac
done
[ -f "$PEERS/gen_init.py" ] && [ -f "$PEERS/lammps/in.prep" ] && [ -f "$PEERS/run_one.sh" ] || {
  echo "compare_peers.sh: '$PEERS' is not the peers folder (gen_init.py, lammps/in.prep, run_one.sh expected); give --peers DIR" >&2
  exit 2
}
PEERS="$(cd "$PEERS" && pwd)"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
PY="python3 $HERE/make_report.py"

# ---- tools: LAMMPS, mpirun, GNU time ---------------------------------------------------------
SUDO=""
[ "$(id -u)" = 0 ] || SUDO="sudo"
PKGS=""
command -v lmp >/dev/null || PKGS="$PKGS lammps"
command -v mpirun >/dev/null || PKGS="$PKGS openmpi-bin"
[ -x /usr/bin/time ] || PKGS="$PKGS time"
if [ -n "$PKGS" ]; then
  echo "== installing$PKGS"
  [ "$PKGS" = "${PKGS/lammps/}" ] || PKGS="lammps openmpi-bin time"   # lmp absent: the peers' set
  $SUDO apt-get install -y $PKGS || { $SUDO apt-get update && $SUDO apt-get install -y $PKGS; }
fi
command -v gnuplot >/dev/null || echo "compare_peers.sh: gnuplot not found: the figure will be skipped (apt-get install gnuplot-nox)" >&2

# ---- dem2d (Release) -------------------------------------------------------------------------
BUILD="$REPO/build-bench"
if [ -z "$DEM2D" ]; then
  echo "== building dem2d (Release) in $BUILD"
  cmake -S "$REPO" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD" --target dem2d -j"$(nproc)" >/dev/null
  DEM2D="$BUILD/dem2d"
else
  BUILD="$(cd "$(dirname "$DEM2D")" && pwd)"
fi
DEM2D="$(cd "$(dirname "$DEM2D")" && pwd)/$(basename "$DEM2D")"
[ -x "$DEM2D" ] || { echo "compare_peers.sh: --dem2d '$DEM2D' is not an executable" >&2; exit 2; }
BUILD_TYPE="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$BUILD/CMakeCache.txt" 2>/dev/null || true)"
[ "$BUILD_TYPE" = Release ] || echo "compare_peers.sh: warning: $DEM2D is not from a Release build (CMAKE_BUILD_TYPE='$BUILD_TYPE')" >&2

# ---- work folder: a copy of the peers --------------------------------------------------------
mkdir -p "$WORK"
WORK="$(cd "$WORK" && pwd)"
cp -r "$PEERS/." "$WORK/"
cd "$WORK"
mkdir -p data logs/bench logs/dem2d
RUNS="$WORK/runs.jsonl"
: > "$RUNS"
$PY meta --phase start --file "$WORK/meta.json" --command "$CMDLINE" --repo "$REPO" --dem2d "$DEM2D" \
  --build-type "$BUILD_TYPE" --work "$WORK" --peers "$PEERS" --sizes "$SIZES" --reps "$REPS" --quick "$QUICK"
echo "== load average at start: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) CPUs" \
     "(the figures are meaningful only on an otherwise idle machine)"

# ---- piles: the peers' preparation (README.md), reused when present ----------------------------
pile_params() {  # N -> W_mm W_m nfall steps
  case $1 in
    4500) echo "50 0.05 90000 20000";;
    18000) echo "200 0.2 60000 5000";;
    72000) echo "800 0.8 60000 1250";;
  esac
}
for N in $SIZES; do
  read -r WMM WM NFALL STEPS <<<"$(pile_params "$N")"
  if [ -s "data/prep_N$N.data" ] && grep -q "^$N atoms" "data/prep_N$N.data"; then
    echo "== pile N=$N: reusing $WORK/data/prep_N$N.data"
    continue
  fi
  echo "== pile N=$N: preparing (gen_init.py, lmp in.prep: nfall $NFALL, nrelax 10000; not timed)"
  python3 gen_init.py "$N" "$WMM" "data/init_N$N.data" 1
  lmp -in lammps/in.prep -var init "data/init_N$N.data" -var out "data/prep_N$N.data.part" -var W "$WM" \
      -var nfall "$NFALL" -var nrelax 10000 -var g 5e5 -var gvisc 0.0025 -log "logs/prep_N$N.log" -screen none
  grep -q "^$N atoms" "data/prep_N$N.data.part" || {
    echo "compare_peers.sh: the prepared pile data/prep_N$N.data.part does not hold $N atoms (lost grains?); see $WORK/logs/prep_N$N.log" >&2
    exit 1
  }
  mv "data/prep_N$N.data.part" "data/prep_N$N.data"
done

# ---- timed runs ----------------------------------------------------------------------------
# One-thread and one-rank runs are pinned: pair r on vCPU (r - 1) mod nproc, so LAMMPS and dem2d
# of a pair run on the same vCPU and the pairs take turns (the two vCPUs of the development
# machine run at different speeds, and an unpinned run lands on either: +-20 % between runs).
NCPU=$(nproc)
pin_of() {  # rep -> vCPU
  echo $(( ($1 - 1) % NCPU ))
}
run_lammps() {  # block model N np steps rep
  local block=$1 model=$2 N=$3 np=$4 steps=$5 rep=$6 tag load cpu="" pin=()
  tag=lammps_${model}_N${N}_np${np}_r${rep}
  load=$(cut -d' ' -f1 /proc/loadavg)
  if [ "$np" = 1 ]; then cpu=$(pin_of "$rep"); pin=(taskset -c "$cpu"); fi
  "${pin[@]}" ./run_one.sh lammps "$model" "$N" "$np" "$steps" "$rep" >/dev/null
  $PY record --runs "$RUNS" --code lammps --block "$block" --model "$model" --n "$N" --par "$np" \
    --steps "$steps" --rep "$rep" --load "$load" --cpu "$cpu" --log "logs/bench/$tag.log" --time "logs/bench/$tag.time"
}
run_dem2d() {  # block model N threads steps rep
  local block=$1 model=$2 N=$3 t=$4 steps=$5 rep=$6 tag load cpu="" pin=()
  tag=dem2d_${model}_N${N}_t${t}_r${rep}_${block}
  load=$(cut -d' ' -f1 /proc/loadavg)
  if [ "$t" = 1 ]; then cpu=$(pin_of "$rep"); pin=(taskset -c "$cpu"); fi
  "${pin[@]}" /usr/bin/time -v -o "logs/dem2d/$tag.time" "$DEM2D" bench --from "data/prep_N$N.data" --model "$model" \
    --threads "$t" --steps "$steps" --json > "logs/dem2d/$tag.json"
  $PY record --runs "$RUNS" --code dem2d --block "$block" --model "$model" --n "$N" --par "$t" \
    --steps "$steps" --rep "$rep" --load "$load" --cpu "$cpu" --log "logs/dem2d/$tag.json" --time "logs/dem2d/$tag.time"
}
# Two one-thread runs at once, one pinned to each of vCPU 0 and 1: what the machine gives two
# independent processes, beside which the two-thread speed-up can be read (the threads report).
run_dem2d_side() {  # model N steps rep
  local model=$1 N=$2 steps=$3 rep=$4 load c tag pids=()
  load=$(cut -d' ' -f1 /proc/loadavg)
  side_tag() { echo "dem2d_${model}_N${N}_t1_r${rep}_side$1"; }
  for c in 0 1; do
    tag=$(side_tag "$c")
    taskset -c "$c" /usr/bin/time -v -o "logs/dem2d/$tag.time" "$DEM2D" bench --from "data/prep_N$N.data" \
      --model "$model" --threads 1 --steps "$steps" --json > "logs/dem2d/$tag.json" &
    pids+=($!)
  done
  wait "${pids[@]}"
  for c in 0 1; do
    tag=$(side_tag "$c")
    $PY record --runs "$RUNS" --code dem2d --block side --model "$model" --n "$N" --par 1 \
      --steps "$steps" --rep "$rep" --load "$load" --cpu "$c" --log "logs/dem2d/$tag.json" --time "logs/dem2d/$tag.time"
  done
}
for N in $SIZES; do
  read -r WMM WM NFALL STEPS <<<"$(pile_params "$N")"
  [ "$QUICK" = 1 ] && STEPS=$((STEPS / 4))
  echo "== N=$N, $STEPS timed steps, $REPS pairs per configuration"
  for r in $(seq 1 "$REPS"); do run_lammps plain hh "$N" 1 "$STEPS" "$r"; run_dem2d plain plain "$N" 1 "$STEPS" "$r"; done
  for r in $(seq 1 "$REPS"); do run_lammps thesis granroll "$N" 1 "$STEPS" "$r"; run_dem2d thesis thesis "$N" 1 "$STEPS" "$r"; done
  for r in $(seq 1 "$REPS"); do
    run_dem2d threads plain "$N" 1 "$STEPS" "$r"; run_dem2d threads plain "$N" 2 "$STEPS" "$r"
    run_dem2d threads thesis "$N" 1 "$STEPS" "$r"; run_dem2d threads thesis "$N" 2 "$STEPS" "$r"
    if [ "$NCPU" -ge 2 ]; then run_dem2d_side plain "$N" "$STEPS" "$r"; run_dem2d_side thesis "$N" "$STEPS" "$r"; fi
    run_lammps threads hh "$N" 2 "$STEPS" "$r"; run_lammps threads granroll "$N" 2 "$STEPS" "$r"
  done
done
LOAD_END="$(cut -d' ' -f1-3 /proc/loadavg)"

# ---- 1 and 2 threads give the same bits: the unit test that checks it ---------------------------
BITS_RESULT="not run (--no-bits)"
if [ "$BITS" = 1 ]; then
  BITS_CASE="world/same_input_same_bits_on_one_and_two_threads"
  if [ -f "$BUILD/CMakeCache.txt" ] && cmake --build "$BUILD" --target unit_tests -j"$(nproc)" >"$WORK/logs/unit_tests_build.log" 2>&1; then
    if "$BUILD/unit_tests" --run_test="$BITS_CASE" --report_level=short >"$WORK/logs/bits.log" 2>&1; then
      BITS_RESULT="passed: $BITS_CASE (tests/unit/test_world.cpp), built in $BUILD from the sources as they were at the end of the run"
    else
      BITS_RESULT="FAILED: $BITS_CASE, see $WORK/logs/bits.log"
    fi
  else
    BITS_RESULT="not run: the unit_tests target did not build in $BUILD (see $WORK/logs/unit_tests_build.log)"
  fi
  echo "== bit identity 1 vs 2 threads: $BITS_RESULT"
fi

$PY meta --phase end --file "$WORK/meta.json" --bits "$BITS_RESULT" --load-end "$LOAD_END"
echo "== load average at end: $LOAD_END"
$PY report --runs "$RUNS" --meta "$WORK/meta.json" --out "$OUT"
