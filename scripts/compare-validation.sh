#!/usr/bin/env bash
# How results may change: a change that moves results is judged against the method's own
# spread, the validation rows run at time.acoustic_cfl 0.36, 0.40 and 0.44 (README, How results
# may change).
#   scripts/compare-validation.sh base [--all] [RUN...]
#       runs them and writes each row's band (its min, max and mean over the three) to
#       assets/validation-band.tsv; remade only when the physics changes on purpose. With RUN...
#       named and the file there, only those runs' rows are replaced (the others kept, a comment
#       line saying which were remade when), for a change that moves some rows on purpose
#   scripts/compare-validation.sh check [--reuse] [--all] [--variant SUFFIX] [RUN...]
#       runs them on this tree and checks each row against the band: its mean over the three
#       must lie inside the band widened by 0.3 points of relative error (0.3 degrees for
#       angles; 3 % of the band's mean for rows with no reference or a reference of 0, such as
#       speeds and drifts), and the mean over the rows of |relative error| must not be larger
#       than the band's; exits 1 when either fails
# RUN...: validation runs (droplab validate --list); by default every run at the paper's
# resolution, with --all the _fine, _half_dx and _quarter_dx runs too. Rows whose step is not
# acoustic (the capillary-limited free drops) come out the same three times: their band is that
# value. A restarted run starts from its source at the default CFL (validate's --set does not
# reach the start). The three tables are kept under out/compare/MODE/; --reuse (before --all)
# scores the ones there again instead of running. check --variant SUFFIX runs RUN + SUFFIX for
# each run (the validation runs' variant of that suffix: a keyed option, cases/validation/) and
# scores it against the band of RUN, to judge the option against the base it would replace; its
# tables are kept under out/compare/check_SUFFIX/.
set -euo pipefail
cd "$(dirname "$0")/.."
usage() { sed -n 2,23p "$0" >&2; exit 2; }
[[ $# -ge 1 && ( $1 == base || $1 == check ) ]] || usage
mode=$1
shift
reuse=0
if [[ ${1:-} == --reuse ]]; then reuse=1; shift; fi
all=0
if [[ ${1:-} == --all ]]; then all=1; shift; fi
variant=
if [[ ${1:-} == --variant ]]; then
  [[ $mode == check && -n ${2:-} ]] || { echo "compare-validation.sh: --variant SUFFIX is for check" >&2; exit 2; }
  variant=$2
  shift 2
fi
band=assets/validation-band.tsv
bin=${DROPLAB:-build/app/droplab}
[[ -x $bin ]] || { echo "compare-validation.sh: no $bin: build first (README, The two commands)" >&2; exit 1; }
[[ $mode == base || -f $band ]] || { echo "compare-validation.sh: no $band: run 'base' on the tree before the change" >&2; exit 1; }

runs=("$@")
named=$#
if [[ ${#runs[@]} -eq 0 ]]; then
  # The runs' names, the first column of the list (its two header rows left out).
  mapfile -t runs < <("$bin" validate --list | awk -F' [|] ' 'NR > 2 { sub(/^[|] /, "", $1); print $1 }')
  if (( ! all )); then
    mapfile -t runs < <(printf '%s\n' "${runs[@]}" | grep -Ev '_(fine|half_dx|quarter_dx)(_|$)')
  fi
fi
if [[ -n $variant ]]; then
  # The runs that have that variant, by its name.
  mapfile -t runs < <("$bin" validate --list | awk -F' [|] ' 'NR > 2 { sub(/^[|] /, "", $1); print $1 }' |
    awk -v suffix="$variant" -v names="${runs[*]}" '
      BEGIN { n = split(names, w, " "); for (k = 1; k <= n; ++k) base[w[k]] = k }
      { has[$1] = 1 }
      END { for (k = 1; k <= n; ++k) if ((w[k] suffix) in has) print w[k] suffix }')
  [[ ${#runs[@]} -gt 0 ]] || { echo "compare-validation.sh: no run has the variant $variant" >&2; exit 1; }
fi
out=out/compare/$mode${variant:+_${variant#_}}
mkdir -p "$out"
cfls="0.36 0.40 0.44"
for cfl in $cfls; do
  (( reuse )) && [[ -f $out/cfl_$cfl.md ]] && continue
  echo "compare-validation.sh: ${#runs[@]} runs at time.acoustic_cfl = $cfl" >&2
  "$bin" validate "${runs[@]}" --set "time.acoustic_cfl=$cfl" --out "$out/cfl_$cfl" \
    > "$out/cfl_$cfl.md" || echo "compare-validation.sh: some runs failed at $cfl; their rows say how" >&2
done

# A quantity of one run to all its digits, from its summary.json: measured (over_run, else
# equilibrium) and reference ("nan" where absent).
precise() {
  awk -v q="$2" '
    /^  "[a-z_]+": \{/ { section = $1; gsub(/[":]/, "", section) }
    /^  \}/ { section = "" }
    $1 == "\"" q "\":" { v = $2; sub(/,$/, "", v); value[section] = v }
    END { m = ("over_run" in value) ? value["over_run"] : ("equilibrium" in value) ? value["equilibrium"] : "nan"
          r = ("reference" in value) ? value["reference"] : "nan"
          print m, r }' "$1/summary.json"
}

# Each accuracy row of a table as run, quantity, kind and score: "rel" the relative error in
# percent, "deg" the angle's error in degrees, "value" the measured value where there is no
# nonzero reference; "failed" where the run failed or the value is undefined.
scores() {
  local table=$1 dir=$2
  awk -F'|' '
    function trim(x) { gsub(/^ +| +$/, "", x); return x }
    /^\| run \| particles/ { exit }
    NF < 6 || /^\| run \|/ || /^\| ---/ { next }
    { run = trim($2); q = trim($3); m = trim($4)
      if (q ~ /^\(/) { print run, "(run)", "failed"; next }
      unit = q; sub(/^[^(]*\(/, "", unit); sub(/\).*/, "", unit); sub(/ \(.*/, "", q)
      print run, q, (m ~ /nan|undefined/) ? "failed" : unit }' "$table" |
    while read -r run q unit; do
      if [[ $unit == failed ]]; then printf '%s\t%s\tfailed\tnan\n' "$run" "$q"; continue; fi
      read -r m r < <(precise "$dir/$run" "$q")
      awk -v run="$run" -v q="$q" -v unit="$unit" -v m="$m" -v r="$r" 'BEGIN {
        if (r == "nan" || r + 0 == 0) printf "%s\t%s\tvalue\t%.9g\n", run, q, m
        else if (unit == "deg") printf "%s\t%s\tdeg\t%.9g\n", run, q, m - r
        else printf "%s\t%s\trel\t%.9g\n", run, q, 100 * (m / r - 1) }'
    done
}
for cfl in $cfls; do scores "$out/cfl_$cfl.md" "$out/cfl_$cfl" > "$out/cfl_$cfl.tsv"; done

# The three runs of each row side by side: run, quantity, kind, min, max, mean (failed: nan).
join3() {
  awk -F'\t' '
    { key = $1 "\t" $2; if (!(key in kind)) { order[++n] = key; kind[key] = $3 }
      if ($3 == "failed") bad[key] = 1
      v = $4 + 0; c[key]++; s[key] += v
      if (c[key] == 1 || v < lo[key]) lo[key] = v
      if (c[key] == 1 || v > hi[key]) hi[key] = v }
    END { for (k = 1; k <= n; ++k) { key = order[k]
            if (bad[key] || c[key] != 3) printf "%s\tfailed\tnan\tnan\tnan\n", key
            else printf "%s\t%s\t%.9g\t%.9g\t%.9g\n", key, kind[key], lo[key], hi[key], s[key] / 3 } }' \
    "$out"/cfl_*.tsv
}

if [[ $mode == base ]] && (( named )) && [[ -f $band ]]; then
  # The named runs' rows in place of theirs; a row new to the band goes at its end.
  join3 > "$out/joined.tsv"
  note="# the rows of ${runs[*]} remade ($(date -u +%Y-%m-%d), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown))"
  awk -F'\t' -v note="$note" -v names="${runs[*]}" '
    BEGIN { split(names, w, " "); for (k in w) named[w[k]] = 1 }
    FNR == NR { if (!($1 in named)) next
                key = $1 "\t" $2; fresh[key] = $0; remade[$1] = 1; order[++n] = key; next }
    $1 == "run" { print note; print; next }
    $1 in remade { key = $1 "\t" $2; if (key in fresh && !(key in done)) print fresh[key]; done[key] = 1; next }
    { print }
    END { for (k = 1; k <= n; ++k) if (!(order[k] in done)) print fresh[order[k]] }' \
    "$out/joined.tsv" "$band" > "$band.new"
  mv "$band.new" "$band"
  echo "compare-validation.sh: replaced the rows of ${#runs[@]} runs in $band" >&2
  exit 0
fi
if [[ $mode == base ]]; then
  {
    echo "# the band of each validation row over time.acoustic_cfl $cfls (scripts/compare-validation.sh base, $(date -u +%Y-%m-%d), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown))"
    printf 'run\tquantity\tkind\tmin\tmax\tmean\n'
    join3
  } > "$band"
  echo "compare-validation.sh: wrote $band ($(grep -vc '^#\|^run' "$band") rows)" >&2
  exit 0
fi

# A variant's rows are scored against its base's band.
join3 | awk -F'\t' -v OFS='\t' -v suffix="$variant" '
  suffix != "" && substr($1, length($1) - length(suffix) + 1) == suffix { $1 = substr($1, 1, length($1) - length(suffix)) }
  { print }' > "$out/joined.tsv"
awk -F'\t' '
  function abs(x) { return x < 0 ? -x : x }
  FNR == NR { if ($1 ~ /^#/ || $1 == "run") next
              key = $1 "\t" $2; bkind[key] = $3; blo[key] = $4; bhi[key] = $5; bmean[key] = $6; next }
  {
    key = $1 "\t" $2
    if (!(key in bkind)) { printf "| %s | %s | (not in the band) | %s | new |\n", $1, $2, $6; next }
    if (bkind[key] == "failed") { printf "| %s | %s | (failed in the base) | %s | skipped |\n", $1, $2, $6; next }
    if ($3 == "failed") { printf "| %s | %s | %s to %s | failed | FAIL |\n", $1, $2, blo[key], bhi[key]; ++fails; next }
    w = bkind[key] == "value" ? 0.03 * abs(bmean[key]) : 0.3
    ok = $6 >= blo[key] - w && $6 <= bhi[key] + w
    unit = bkind[key] == "rel" ? " %" : bkind[key] == "deg" ? " deg" : ""
    printf "| %s | %s | %.4g to %.4g%s | %.4g%s | %s |\n", $1, $2, blo[key], bhi[key], unit, $6, unit, ok ? "ok" : "FAIL"
    if (!ok) ++fails
    if (bkind[key] == "rel") { ++nrel; base_err += abs(bmean[key]); new_err += abs($6) }
  }
  BEGIN { print "| run | quantity | base band | mean of the three | verdict |"; print "| --- | --- | --- | --- | --- |" }
  END {
    if (nrel) printf "\nmean |relative error| over %d rows: base %.3f %%, this tree %.3f %%: %s\n", nrel, base_err / nrel, new_err / nrel, new_err <= base_err ? "ok" : "FAIL"
    if (nrel && new_err > base_err) ++fails
    printf "%s\n", fails ? "compare-validation.sh: FAIL (" fails ")" : "compare-validation.sh: every row within the band"
    exit fails ? 1 : 0
  }' "$band" "$out/joined.tsv"
