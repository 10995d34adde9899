#!/usr/bin/env bash
# Every study at smoke size: `dem2d reproduce all --size smoke --jobs 2` into a temporary
# reports folder. Checks that --list names the studies, that every study wrote its summary,
# report and index rows, and that the index (README.md) has one row per line of
# data/thesis_items.tsv with "not yet" exactly for the studies not registered.
# Then the biaxial study (thesis 3.7), from the summary.json it wrote: the qualitative shape of a
# dense sand that the program itself asserts: for every confinement a peak of q at least 10 %
# above the residual mean, contraction (volumetric strain below -1e-4, dilation positive)
# then net dilation at the end; the peak envelope with phi_peak in [20, 40] deg and |c| at
# most 5 kPa (10 % of the lowest confining stress); the rolling resistance acting. The program
# must exit non-zero exactly when one of these fails.
# Last, the audit of what this run wrote (the studies are not run twice): `dem2d audit --from`
# compares every study metric and every verification row with data/baselines/ and must find
# nothing moved beyond its band; so an engine change that moves a result fails here unless the
# same commit updates the baselines (`dem2d audit --update --why TEXT`). Its report goes to the
# temporary folder; the committed reports/ stay as they are. Args: dem2d executable, source dir.
set -u
exe="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$exe" reproduce --list > "$tmp/list" || { echo "FAIL: reproduce --list"; exit 1; }
cat "$tmp/list"
for s in laws three_grains biaxial oedometer stress_path; do
  grep -q "^$s " "$tmp/list" || { echo "FAIL: --list does not name $s"; exit 1; }
done
"$exe" reproduce all --size smoke --jobs 2 --out "$tmp" > "$tmp/log" 2>&1
rc=$?
tail -n 30 "$tmp/log"
python3 - "$tmp" "$src/data/thesis_items.tsv" "$tmp/list" <<'EOF'
import json, os, sys
out, items, listing = sys.argv[1:4]
studies = [l.split()[0] for l in open(listing) if l.strip()]
fails = []
def need(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok: fails.append(what)
for st in studies:
    for f in ("summary.json", "report.md", "items.tsv"):
        p = os.path.join(out, st, f)
        need(os.path.exists(p) and os.path.getsize(p) > 0, f"{st}/{f} written")
    s = json.load(open(os.path.join(out, st, "summary.json")))
    need(s["study"] == st and s["size"] == "smoke", f"{st}: summary names the study and the size")
    for key in ("grains", "wall_s", "threads", "commit", "metrics", "checks", "items"):
        need(key in s, f"{st}: summary has {key}")
    for it in s["items"]:
        need(os.path.exists(os.path.join(out, st, it["file"])), f"{st}: {it['id']} -> {it['file']} exists")
rows = [l.rstrip("\n").split("\t") for l in open(items) if l.strip() and not l.startswith("#")]
index = open(os.path.join(out, "README.md")).read().splitlines()
table = [l for l in index if l.startswith("| ") and not l.startswith("| thesis ")]
need(len(table) == len(rows), f"index has {len(table)} rows for {len(rows)} thesis items")
for r, line in zip(rows, table):
    cells = [c.strip() for c in line.strip("|").split("|")]
    need(cells[0] == r[0], f"index row {r[0]} in thesis order")
    expect_not_yet = r[2] not in studies
    need((cells[-1] == "not yet") == expect_not_yet, f"{r[0]} ({r[2]}): status '{cells[-1]}'")
sys.exit(1 if fails else 0)
EOF
[ $? -eq 0 ] || { echo "FAIL: the reports or the index"; exit 1; }
summary="$tmp/biaxial/summary.json"
if [ ! -s "$summary" ]; then echo "FAIL: no summary.json (exit $rc)"; exit 1; fi
for f in report.md biaxial.h5 fig_3_16_gsd.png fig_3_19_q_axial.png fig_3_20_volumetric_axial.png \
         fig_3_20_mohr_peak.png fig_5_23_mohr_residual.png fig_3_18_rotation_end.png; do
  [ -s "$tmp/biaxial/$f" ] || { echo "FAIL: $f not written"; exit 1; }
done
python3 - "$summary" "$rc" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1])); rc = int(sys.argv[2])
m = {x["name"]: x["value"] for x in s["metrics"]}
fails = []
def need(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok: fails.append(what)
need(s["study"] == "biaxial" and s["size"] == "smoke", "summary names the study and the size")
need(100 <= s["grains"] <= 1000, f"smoke sample of a few hundred grains ({s['grains']})")
for key in ("wall_s", "threads", "commit"):
    need(key in s, f"summary has {key}")
for s3 in (50, 100, 150):
    t = f"s3_{s3}kPa"
    qp, qr = m[f"q_peak_{t}"], m[f"q_res_{t}"]
    need(qp >= 1.10 * qr, f"{t}: peak q {qp:.1f} kPa >= 1.10 x residual {qr:.1f} kPa")
    vmin, vend = m[f"eps_v_min_{t}"], m[f"eps_v_end_{t}"]  # percent, dilation positive
    need(vmin < -1e-2 and vend > 0, f"{t}: contraction (min {vmin:+.3f} %) then dilation (end {vend:+.3f} %)")
    need(m[f"inertial_number_{t}"] < 1e-3, f"{t}: quasi-static, I = {m[f'inertial_number_{t}']:.2g}")
need(20 <= m["phi_peak"] <= 40, f"phi_peak = {m['phi_peak']:.2f} deg in [20, 40]")
need(abs(m["c_peak"]) <= 5.0, f"|c| = {abs(m['c_peak']):.2f} kPa <= 5 kPa")
# the rolling resistance acts (thesis eq. 4.5-4.6): the median loaded contact carries at least
# 0.3 lambda Fn at the peak, and psi = 0 lowers the mobilised friction by more than 1 deg
mob = m["rolling_mob_median_peak_s3_100kPa"]
need(mob >= 0.3, f"100 kPa peak: median |M| / (lambda Fn) = {mob:.2f} >= 0.3")
d0 = m["psi_0_phi_mob_peak_diff"]
need(d0 <= -1.0, f"100 kPa: psi = 0 changes phi_mob at peak by {d0:+.2f} deg (need <= -1)")
ok = not fails
need((rc == 0) == ok, f"exit status {rc} agrees with the assertions ({'pass' if ok else 'fail'})")
need(s["pass"] == ok, "summary's pass flag agrees")
sys.exit(0 if ok and rc == 0 else 1)
EOF
[ $? -eq 0 ] || { echo "FAIL: the biaxial study's shape"; exit 1; }
"$exe" audit --size smoke --jobs 2 --from "$tmp" --report "$tmp/audit" --quiet > "$tmp/audit.txt" 2>&1
arc=$?
head -n 30 "$tmp/audit.txt"; tail -n 8 "$tmp/audit.txt"
[ $arc -eq 0 ] || { echo "FAIL: dem2d audit (exit $arc): a result moved beyond its band; if the change is meant, update the baselines in the same commit with: dem2d audit --update --why TEXT"; exit 1; }
[ -s "$tmp/audit/report.md" ] || { echo "FAIL: no audit report"; exit 1; }
echo "ok   audit of the smoke studies and the verification suite: nothing moved beyond its band"
