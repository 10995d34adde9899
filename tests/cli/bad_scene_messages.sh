#!/usr/bin/env bash
# A bad scene exits non-zero with a message naming the key (docs/scenes.md). Args: dem2d, source dir.
set -u
exe="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
base="$src/data/scenes/single_grain_driven.toml"
fail=0; pass=0
expect() {  # name, expected-substring, command...
  local name="$1" want="$2"; shift 2
  out=$("$@" 2>&1); rc=$?
  if [ $rc -ne 0 ] && grep -qF -- "$want" <<<"$out"; then pass=$((pass+1)); echo "ok   $name (exit $rc)";
  else fail=$((fail+1)); echo "FAIL $name: exit $rc, output:"; echo "$out" | head -5; fi
}
# unknown key with the closest valid key
sed 's/^mu_k *=/mu_kk =/' "$base" > "$tmp/unknown.toml"
grep -q "mu_kk" "$tmp/unknown.toml" || { echo "FAIL setup: no mu_k line in $base"; exit 1; }
expect unknown_key "mu_kk" "$exe" run "$tmp/unknown.toml" --out "$tmp/o.h5"
expect unknown_key_hint "did you mean" "$exe" run "$tmp/unknown.toml" --out "$tmp/o.h5"
expect negative_radius "r" "$exe" run "$base" --out "$tmp/o.h5" --set "grains.list[0].r=-0.001"
expect negative_radius_value "-0.001" "$exe" run "$base" --out "$tmp/o.h5" --set "grains.list[0].r=-0.001"
expect mu_k_above_mu_s "mu_k" "$exe" run "$base" --out "$tmp/o.h5" --set "materials.grain.mu_k=0.9"
expect missing_file "no such file" "$exe" run "$tmp/none.toml"
expect unknown_override "did you mean" "$exe" run "$base" --out "$tmp/o.h5" --set "time_step.epss=0.01"
expect dt_above_critical "critical" "$exe" run "$base" --out "$tmp/o.h5" --set "time_step.dt=1e-3"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
