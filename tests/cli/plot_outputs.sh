#!/usr/bin/env bash
# dem2d prepare writes a sample; dem2d plot draws every picture from it and from a run
# output that reads the sample through grains.file. Args: dem2d, source dir.
set -u
exe="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; pass=0
ok()  { pass=$((pass+1)); echo "ok   $1"; }
bad() { fail=$((fail+1)); echo "FAIL $1"; }
# A PNG starts with the 8 bytes 89 50 4e 47 0d 0a 1a 0a.
is_png() { [ -s "$1" ] && [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; }
expect_fail() {  # name, expected-substring, command...
  local name="$1" want="$2"; shift 2
  out=$("$@" 2>&1); rc=$?
  if [ $rc -ne 0 ] && grep -qF -- "$want" <<<"$out"; then ok "$name (exit $rc)";
  else bad "$name: exit $rc, output:"; echo "$out" | head -5; fi
}

# A tiny sample: 1.2 x 1.2 cm of d in [1, 2] mm, about 80 grains, compressed to 10 kPa.
out=$("$exe" prepare --width 0.012 --height 0.012 --dmin 1e-3 --dmax 2e-3 --pressure 10e3 --seed 2 \
      --out "$tmp/sample.h5" --quiet 2>&1); rc=$?
if [ $rc -eq 0 ] && [ -s "$tmp/sample.h5" ] && [ -s "$tmp/sample.xdmf" ]; then ok "prepare writes sample.h5 and sample.xdmf";
else bad "prepare: exit $rc"; echo "$out" | tail -5; echo "$pass passed, $((fail)) failed"; exit 1; fi
for word in "porosity" "void ratio" "coordination" "steps" "wall time"; do
  if grep -q "$word" <<<"$out"; then ok "prepare summary names $word"; else bad "prepare summary lacks '$word'"; fi
done

# Every picture from the sample.
for what in grains chains rose rose_force gsd; do
  o=$("$exe" plot "$tmp/sample.h5" --what "$what" --out "$tmp/sample_$what.png" 2>&1); rc=$?
  if [ $rc -eq 0 ] && is_png "$tmp/sample_$what.png" && [ -s "$tmp/sample_$what.svg" ]; then ok "plot sample --what $what";
  else bad "plot sample --what $what: exit $rc"; echo "$o" | head -3; fi
done

# A run output: the sample read through grains.file, friction on, a short free run (no walls:
# the sample relaxes a little), two snapshots.
cat > "$tmp/scene.toml" <<EOF
title = "sample read back"
gravity = [0.0, 0.0]
[model]
tangential = "stick_slip"
[time_step]
eps = 0.1
[[materials]]
name = "sand"
density = 2600.0
kn = 1.2e7
ks = 9.6e6
nu_n = 41.38
nu_s = 33.10
mu_s = 0.5
mu_k = 0.4
[[groups]]
name = "sand"
material = "sand"
[grains]
file = "$tmp/sample.h5"
[[stages]]
name = "relax"
duration = 2.0e-4
[output]
file = "$tmp/run.h5"
snapshot_every = 1.0e-4
EOF
o=$("$exe" run "$tmp/scene.toml" --quiet 2>&1); rc=$?
if [ $rc -eq 0 ] && [ -s "$tmp/run.h5" ]; then ok "run reads the sample through grains.file";
else bad "run with grains.file: exit $rc"; echo "$o" | head -5; fi
for what in grains chains rose rose_force; do
  o=$("$exe" plot "$tmp/run.h5" --what "$what" --snapshot 0 --out "$tmp/run_$what.png" 2>&1); rc=$?
  if [ $rc -eq 0 ] && is_png "$tmp/run_$what.png"; then ok "plot run output --what $what --snapshot 0";
  else bad "plot run output --what $what: exit $rc"; echo "$o" | head -3; fi
done
o=$("$exe" plot "$tmp/run.h5" --what gsd --dmin 1e-3 --dmax 2e-3 --out "$tmp/run_gsd.png" 2>&1); rc=$?
if [ $rc -eq 0 ] && is_png "$tmp/run_gsd.png"; then ok "plot run output --what gsd with --dmin/--dmax";
else bad "plot run output --what gsd: exit $rc"; echo "$o" | head -3; fi

# Errors for people.
expect_fail snapshot_out_of_range "--snapshot 99" "$exe" plot "$tmp/sample.h5" --what grains --snapshot 99 --out "$tmp/x.png"
expect_fail gsd_needs_sizes "--dmin" "$exe" plot "$tmp/run.h5" --what gsd --out "$tmp/x.png"
expect_fail unknown_picture "what" "$exe" plot "$tmp/sample.h5" --what roses --out "$tmp/x.png"
expect_fail missing_file "no such file" "$exe" plot "$tmp/none.h5" --what grains --out "$tmp/x.png"
expect_fail recipe_typo "did you mean 'pressure'" "$exe" prepare --set presure=1e4 --out "$tmp/y.h5"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
