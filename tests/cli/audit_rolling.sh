#!/usr/bin/env bash
# dem2d audit flags a model change: with --set model.rolling=none (every scene built without
# rolling resistance) the biaxial study at smoke size loses strength, so its peak q and phi_peak
# move beyond their bands and the audit exits 1; the verification rows of cases without rolling
# resistance keep their bits; the rolling-law cases do not; the report draws the curves.
# Usage errors (a bad key or value, --update without --why) exit 2 naming what was wrong.
# (The unchanged build's audit runs in reproduce_all_smoke.sh, on the studies it ran.)
# Args: dem2d executable, source dir.
set -u
exe="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
need() { if eval "$1"; then echo "ok   $2"; else echo "FAIL $2"; fails=$((fails + 1)); fi; }

"$exe" audit --set model.rolling=nne --studies none > "$tmp/o" 2> "$tmp/e"; rc=$?
need '[ $rc -eq 2 ] && grep -q "model.rolling.*nne.*expected one of none, viscous, shifted_normal" "$tmp/e"' \
     "a bad value exits 2 naming key, value and the valid ones (rc $rc: $(cat "$tmp/e"))"
"$exe" audit --set materials.sand.muk=0.3 --studies none > "$tmp/o" 2> "$tmp/e"; rc=$?
need '[ $rc -eq 2 ] && grep -q "did you mean .mu_k." "$tmp/e"' "a misspelt key exits 2 with the closest key (rc $rc)"
"$exe" audit --update --studies none --against "$tmp/b" > "$tmp/o" 2> "$tmp/e"; rc=$?
need '[ $rc -eq 2 ] && grep -q -- "--why" "$tmp/e" && [ ! -e "$tmp/b" ]' "--update without --why exits 2 and writes nothing (rc $rc)"
"$exe" audit --studies wall_of_china > "$tmp/o" 2> "$tmp/e"; rc=$?
need '[ $rc -eq 2 ] && grep -q "no study named .wall_of_china." "$tmp/e"' "an unknown study exits 2 (rc $rc)"

"$exe" audit --set model.rolling=none --set materials.clay.mu_k=0.3 --studies biaxial --jobs 2 --quiet \
      --report "$tmp/report" > "$tmp/table" 2> "$tmp/err"; rc=$?
head -n 25 "$tmp/table"
need '[ $rc -eq 1 ]' "model.rolling=none: exit 1 (got $rc)"
for q in biaxial/q_peak_s3_100kPa biaxial/sigma1_peak_s3_50kPa biaxial/phi_peak; do
  need 'grep -E "^$q +.* MOVED$" "$tmp/table" > /dev/null' "$q flagged MOVED"
done
# cases without rolling resistance keep their bits; the rolling cases move
for q in normal_collision_restitution tangential_incline_onset conservation tangential_laws_tray; do
  need '! grep -E "^verification/$q/.*(MOVED|FAIL)$" "$tmp/table" > /dev/null && grep -E -q "^verification/$q/.* same$" "$tmp/table"' \
       "verification $q unflagged (same bits)"
done
need 'grep -E -q "^verification/rolling_incline/.*(MOVED|FAIL)$" "$tmp/table"' "verification rolling_incline flagged"
need 'grep -q "materials.clay.mu_k=0.3: no scene of biaxial has what it names" "$tmp/table"' "a setting no scene uses is reported"
need '[ -s "$tmp/report/report.md" ] && [ -s "$tmp/report/biaxial_fig_3_19_q_axial.png" ]' "report and overlaid q-eps_a curves written"
need 'grep -q "biaxial_fig_3_19_q_axial.png" "$tmp/report/report.md" && grep -q "model.rolling=none" "$tmp/report/report.md"' \
     "the report names the setting and shows the curves"
need 'grep -q "baseline: sigma_3 = 100 kPa" "$tmp/report/biaxial_fig_3_19_q_axial.gp"' "the figure has the baseline curve"
[ $fails -eq 0 ] || { echo "FAIL: $fails assertion(s)"; exit 1; }
echo "audit flags rolling=none: all assertions pass"
