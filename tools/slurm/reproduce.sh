#!/usr/bin/env bash
# Submits a study to Slurm: its independent runs (`dem2d reproduce STUDY --plan`, one per
# sample seed) as one job array, one task per run, and the assembly of the report as a job
# that starts when every task has ended well (--dependency=afterok). Slurm does the
# scheduling; nothing here waits or retries.
#
#   tools/slurm/reproduce.sh STUDY [--size smoke|full] [--seeds K] [--out DIR] [--jobs N]
#                                  [--reuse-sample] [--exe PATH] [sbatch options ...]
#
# The dem2d options are given to every run and to the assembly; every other option goes to
# both sbatch calls (--partition, --time, --account, --mem, ...). --jobs N (default 1) is the
# runs' threads: each task asks for N CPUs (--cpus-per-task). The report folder (--out, or
# reports/STUDY of the source tree dem2d was built from) must be on a file system every node
# sees. Prints the ids of the array and of the assembly job; Slurm's logs go to
# <out>/slurm/. A task whose run is already complete (same recipe, commit and program)
# ends at once, so submitting again after a failure reruns only what is missing.
set -euo pipefail
usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; }
[ $# -ge 1 ] || { usage >&2; exit 2; }
case "$1" in -h|--help) usage; exit 0;; esac
study="$1"; shift
exe="${DEM2D:-$(command -v dem2d || true)}"
size=smoke; seeds=1; out=""; jobs=1; reuse=()
sb=()
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size="$2"; shift 2;;
    --seeds) seeds="$2"; shift 2;;
    --out) out="$2"; shift 2;;
    --jobs) jobs="$2"; shift 2;;
    --exe) exe="$2"; shift 2;;
    --reuse-sample) reuse=(--reuse-sample); shift;;
    *) sb+=("$1"); shift;;
  esac
done
[ -n "$exe" ] && [ -x "$exe" ] || { echo "reproduce.sh: no dem2d executable (put it on PATH, or give --exe PATH)" >&2; exit 2; }
command -v sbatch > /dev/null || { echo "reproduce.sh: sbatch not found (is this a Slurm login node?)" >&2; exit 2; }
exe="$(cd "$(dirname "$exe")" && pwd)/$(basename "$exe")"
opts=(--size "$size" --seeds "$seeds")
[ -n "$out" ] && { mkdir -p "$out"; out="$(cd "$out" && pwd)"; opts+=(--out "$out"); }

plan="$("$exe" reproduce "$study" "${opts[@]}" --plan)"
ids="$("$exe" reproduce "$study" "${opts[@]}" --plan --ids)"
n=$(printf '%s\n' "$ids" | grep -c .)
[ "$n" -ge 1 ] || { echo "reproduce.sh: the plan of $study has no run" >&2; exit 1; }
folder="$(printf '%s\n' "$plan" | tail -n 1 | sed -n 's/.*"out": "\([^"]*\)".*/\1/p')"
[ -n "$folder" ] || { echo "reproduce.sh: no report folder in the plan" >&2; exit 1; }
mkdir -p "$folder/slurm"
printf '%s\n' "$plan" > "$folder/slurm/plan.jsonl"
printf '%s\n' "$ids" > "$folder/slurm/runs.txt"

q() { printf '%q ' "$@"; }
cat > "$folder/slurm/run_task.sh" <<TASK
#!/usr/bin/env bash
# One task of the array: the run on line SLURM_ARRAY_TASK_ID + 1 of runs.txt.
set -euo pipefail
id="\$(sed -n "\$((SLURM_ARRAY_TASK_ID + 1))p" $(q "$folder/slurm/runs.txt"))"
exec $(q "$exe" reproduce "$study" "${opts[@]}" "${reuse[@]}" --jobs "$jobs" --quiet) --run "\$id"
TASK
cat > "$folder/slurm/assemble.sh" <<TASK
#!/usr/bin/env bash
set -euo pipefail
exec $(q "$exe" reproduce "$study" "${opts[@]}" --quiet --assemble)
TASK
chmod +x "$folder/slurm/run_task.sh" "$folder/slurm/assemble.sh"

array=$(sbatch --parsable --job-name="dem2d-$study" --array="0-$((n - 1))" --cpus-per-task="$jobs" \
        --output="$folder/slurm/run_%A_%a.out" "${sb[@]}" "$folder/slurm/run_task.sh")
array="${array%%;*}"
assemble=$(sbatch --parsable --job-name="dem2d-$study-assemble" --dependency="afterok:$array" \
           --output="$folder/slurm/assemble_%j.out" "${sb[@]}" "$folder/slurm/assemble.sh")
assemble="${assemble%%;*}"
echo "array $array ($n runs) assemble $assemble report $folder"
