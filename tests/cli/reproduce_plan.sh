#!/usr/bin/env bash
# A study as a plan of independent runs (dem2d reproduce STUDY --plan / --run / --assemble,
# --seeds), on the cheapest study (three_grains, smoke): the manifest's lines and ids; an
# assembly with nothing run refused; one run by id, then an assembly that names the missing
# run and exits 1; a plain run that runs only what is missing and skips the complete run;
# a second plain run that skips both; --rerun; a wrong id named with the plan's ids. And GNU
# parallel over the manifest, where it is installed. Args: dem2d executable, source dir.
set -u
exe="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
need() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fails=$((fails + 1)); fi; }
o=(three_grains --size smoke --seeds 2 --out "$tmp/tg")
"$exe" reproduce "${o[@]}" --plan > "$tmp/plan" 2> "$tmp/err"
need "--plan writes 2 runs and the assembly" '[ $(grep -c "\"kind\": \"run\"" "$tmp/plan") -eq 2 ] && [ $(grep -c "\"kind\": \"assemble\"" "$tmp/plan") -eq 1 ]'
need "--plan is JSON lines" 'python3 -c "import json,sys; [json.loads(l) for l in open(sys.argv[1])]" "$tmp/plan"'
"$exe" reproduce "${o[@]}" --plan --ids > "$tmp/ids"
need "--plan --ids lists the ids" '[ "$(cat "$tmp/ids")" = "$(printf "three_grains/seed_1\nthree_grains/seed_2")" ]'
need "--plan runs nothing" '[ ! -e "$tmp/tg/seed_1" ]'
"$exe" reproduce "${o[@]}" --assemble > /dev/null 2> "$tmp/err"; rc=$?
need "--assemble with no run refused (exit $rc)" '[ $rc -ne 0 ] && grep -q "none of the 2 run(s)" "$tmp/err"'
"$exe" reproduce "${o[@]}" --run three_grains/seed_9 > /dev/null 2> "$tmp/err"; rc=$?
need "a wrong id is named with the plan's ids (exit $rc)" '[ $rc -eq 2 ] && grep -q "three_grains/seed_1, three_grains/seed_2" "$tmp/err"'
"$exe" reproduce "${o[@]}" --run three_grains/seed_2 --quiet; rc=$?
need "--run seed_2 (exit $rc) writes its folder and stamp" '[ $rc -eq 0 ] && [ -s "$tmp/tg/seed_2/summary.json" ] && [ -s "$tmp/tg/seed_2/run.json" ] && [ ! -e "$tmp/tg/seed_1" ]'
"$exe" reproduce "${o[@]}" --assemble 2> "$tmp/err"; rc=$?
need "--assemble with seed_1 missing exits 1 and names it" '[ $rc -eq 1 ] && grep -q "missing: three_grains/seed_1" "$tmp/err" && grep -q "three_grains/seed_1" "$tmp/tg/report.md"'
"$exe" reproduce "${o[@]}" > /dev/null 2> "$tmp/err"; rc=$?
need "plain run (exit $rc) skips the complete seed_2 and runs seed_1" '[ $rc -eq 0 ] && grep -q "three_grains/seed_2: complete" "$tmp/err" && ! grep -q "three_grains/seed_1: complete" "$tmp/err" && [ -s "$tmp/tg/seed_1/run.json" ]'
python3 - "$tmp/tg/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
ok = s["samples"] == 2 and not s["missing"] and all(m["n"] == 2 and len(m["values"]) == 2 and "sd" in m and "ci95" in m
                                                     for m in s["metrics"] if m["value"] is not None)
print(("ok   " if ok else "FAIL ") + "the assembled summary has 2 samples and each metric's sd, ci95, n, values")
sys.exit(0 if ok else 1)
PY
[ $? -eq 0 ] || fails=$((fails + 1))
"$exe" reproduce "${o[@]}" > /dev/null 2> "$tmp/err"
need "a second plain run skips both runs" '[ $(grep -c ": complete in" "$tmp/err") -eq 2 ]'
"$exe" reproduce "${o[@]}" --rerun > /dev/null 2> "$tmp/err"
need "--rerun runs both again" '! grep -q ": complete in" "$tmp/err"'
"$exe" reproduce three_grains --size smoke --out "$tmp/one" --quiet
need "--seeds 1: the study's outputs in the report folder itself" '[ -s "$tmp/one/summary.json" ] && [ -s "$tmp/one/run.json" ] && [ ! -e "$tmp/one/seed_1" ]'
if command -v parallel > /dev/null; then
  "$exe" reproduce three_grains --size smoke --seeds 2 --out "$tmp/par" --plan --ids |
    parallel --will-cite -j 2 "$exe" reproduce three_grains --size smoke --seeds 2 --out "$tmp/par" --quiet --run {}
  "$exe" reproduce three_grains --size smoke --seeds 2 --out "$tmp/par" --quiet --assemble
  need "GNU parallel over the manifest, then --assemble" '[ $? -eq 0 ] && [ -s "$tmp/par/seed_1/run.json" ] && [ -s "$tmp/par/seed_2/run.json" ]'
else
  echo "(GNU parallel not installed: its use of the manifest is not run here)"
fi
echo "$fails failed"
[ $fails -eq 0 ]
