#!/usr/bin/env bash
# dem2d calibrate at smoke size, 2 seeds an iterate: both ends of the bracket run as
# independent plan runs and are assembled, the report and the figure are written, and the
# reading file holds the stopping iterate's setting, parsed back by `reproduce --reading` (a
# path). A bracket that does not hold the target exits 2, names both ends and writes no reading;
# the end it shares with the first call is not run again (its runs are complete).
# Args: dem2d executable, source dir.
set -u
exe="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
need() { if eval "$1"; then echo "ok   $2"; else echo "FAIL $2"; fails=$((fails + 1)); fi; }
"$exe" calibrate --size smoke --seeds 2 --jobs 2 --bracket 0.05,0.4 --tolerance 5 --max-iterations 0 \
  --out "$tmp/cal" --reading-name trial --reading-file "$tmp/trial.toml" --quiet > "$tmp/o" 2> "$tmp/e"; rc=$?
cat "$tmp/o"
need '[ $rc -eq 0 ]' "calibrate exits 0 when an end meets the criterion (rc $rc: $(tail -n 3 "$tmp/e"))"
need '[ -s "$tmp/cal/report.md" ] && [ -s "$tmp/cal/calibration_phi_peak.png" ] && [ -s "$tmp/cal/summary.json" ]' \
     "report, figure and summary written"
python3 - "$tmp/cal/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
its = {round(i["x"], 6): i for i in s["iterates"]}
ok = set(its) == {0.05, 0.4} and all(i["n"] == 2 and len(i["values"]) == 2 for i in its.values())
# the rolling resistance strengthens: phi_peak rises with psi, and the target lies between
ok = ok and its[0.05]["mean"] < s["target"] < its[0.4]["mean"] and s["slope"] > 0 and 0.05 < s["root"] < 0.4
print(("ok   " if ok else "FAIL ") + f"both ends, 2 seeds each, phi_peak rising with psi: {[(x, i['mean']) for x, i in its.items()]}, root {s['root']}")
sys.exit(0 if ok else 1)
PY
[ $? -eq 0 ] || fails=$((fails + 1))
need 'grep -q "^settings = \[ .materials.sand.psi=0.05. \]" "$tmp/trial.toml"' "the reading holds the stopping iterate's setting"
need 'grep -q "target = .29.86." "$tmp/trial.toml" && grep -q "metric = .phi_peak." "$tmp/trial.toml" && grep -q "seeds = 2$" "$tmp/trial.toml"' "the reading's provenance"
"$exe" reproduce biaxial --reading "$tmp/trial.toml" --plan > "$tmp/plan" 2> "$tmp/e"; rc=$?
need '[ $rc -eq 0 ]' "reproduce --reading takes the file (rc $rc: $(cat "$tmp/e"))"
before=$(stat -c %Y "$tmp/cal/iterates/psi_0.4/seed_1/run.json")
sleep 1
"$exe" calibrate --size smoke --seeds 2 --jobs 2 --bracket 0.3,0.4 --out "$tmp/cal" --reading-file "$tmp/none.toml" \
  --quiet > "$tmp/o" 2> "$tmp/e"; rc=$?
need '[ $rc -eq 2 ] && grep -q "is not between them; widen --bracket" "$tmp/e" && [ ! -e "$tmp/none.toml" ]' \
     "a bracket without the target exits 2 and writes no reading (rc $rc: $(cat "$tmp/e"))"
need '[ "$(stat -c %Y "$tmp/cal/iterates/psi_0.4/seed_1/run.json")" = "$before" ]' "the shared end is not run again (its stamp unchanged)"
"$exe" reproduce biaxial --reading no_such_reading --plan > "$tmp/o" 2> "$tmp/e"; rc=$?
need '[ $rc -eq 2 ] && grep -q "the readings are:" "$tmp/e"' "an unknown reading exits 2 listing the readings (rc $rc)"
[ $fails -eq 0 ]
