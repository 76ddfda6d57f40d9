#!/usr/bin/env bash
# The 2D raster comparison: softgfx (library, and `softgfx render2d` on the same primitives as
# SVG) against Cairo (CAIRO_ANTIALIAS_NONE) and AGG (aliased) on ../shared/bench/prims2d.txt.gz,
# printed as a markdown table of medians over --reps passes (CPU ms of the drawing thread and
# Mpixel/s; render2d reports its own time_ms.render).
#   bench/raster2d/run.sh [--reps N] [--prims FILE] [--no-build]
set -euo pipefail
cd "$(dirname "$0")/../.."
reps=7
prims=../shared/bench/prims2d.txt.gz
build=1
while (($#)); do
  case "$1" in
    --reps) reps=$2; shift 2 ;;
    --prims) prims=$2; shift 2 ;;
    --no-build) build=0; shift ;;
    *) echo "usage: $0 [--reps N] [--prims FILE] [--no-build]" >&2; exit 2 ;;
  esac
done
if ((build)); then
  cmake --preset bench >/dev/null
  cmake --build --preset bench --target compare_raster2d svg_load softgfx_cli >/dev/null
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

build-bench/bench/raster2d/compare_raster2d --prims "$prims" --reps "$reps" --svg "$tmp" --tsv >"$tmp/compare.tsv"

# softgfx render2d on the SVG files, if this build has it: median of time_ms.render.
: >"$tmp/render2d.tsv"
r2d_note=""
if build-bench/softgfx --help 2>/dev/null | grep -q "^ *render2d"; then
  for pair in "lines:lines" "polygons:polygons" "circle outlines:circles_outline" "filled circles:circles_filled"; do
    kind=${pair%%:*} file=${pair#*:}
    : >"$tmp/times"
    for ((i = 0; i < reps; i++)); do
      if ! json=$(build-bench/softgfx render2d "$tmp/$file.svg" -o "$tmp/$file.png" --json 2>"$tmp/r2d.err"); then
        r2d_note="softgfx render2d failed: $(head -1 "$tmp/r2d.err")"
        break 2
      fi
      sed -n 's/.*"render":[[:space:]]*\([0-9.eE+-]*\).*/\1/p' <<<"$json" >>"$tmp/times"
    done
    sort -g "$tmp/times" | awk -v k="$kind" '{a[NR] = $1} END {if (NR) print k "\t" ((NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2)}' >>"$tmp/render2d.tsv"
  done
else
  r2d_note="this build has no softgfx render2d"
fi

awk -F'\t' -v cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')" -v reps="$reps" '
  FNR == 1 && FILENAME ~ /compare/ { next }
  FILENAME ~ /render2d/ { r2d[$1] = $2; next }
  { px[$1] = $3; ms[$1, $2] = $4; mp[$1, $2] = $5; ag[$1, $2] = $6; wall[$1, $2] = $7; seen[$1, $2] = 1
    if (!($1 in order)) { order[$1] = ++n; kinds[n] = $1 } }
  function cell(k, e) { return seen[k, e] ? sprintf("%.1f ms (%.0f)", ms[k, e], mp[k, e]) : "–" }
  END {
    printf "Median of %d passes on %s; CPU ms of the drawing thread (Mpixel/s in brackets).\n", reps, cpu
    print "render2d: render_svg on the primitives written as SVG, in the same passes (CPU ms); the CLI column is"
    print "`softgfx render2d`'"'"'s own time_ms.render (wall-clock, separate runs).\n"
    print "| primitives | pixels | softgfx | render2d | render2d CLI | Cairo | AGG scanline | AGG primitives | faster anchor | softgfx speed-up | render2d speed-up |"
    print "|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|"
    for (i = 1; i <= n; i++) {
      k = kinds[i]
      best = ""; bt = 0
      split("cairo agg agg-prim", anchors, " ")
      for (j = 1; j <= 3; j++) { e = anchors[j]; if (seen[k, e] && (best == "" || ms[k, e] < bt)) { best = e; bt = ms[k, e] } }
      name = best == "cairo" ? "Cairo" : best == "agg" ? "AGG scanline" : "AGG primitives"
      r = (k in r2d) ? sprintf("%.1f ms", r2d[k]) : "–"
      printf "| %s | %.1f M | %s | %s | %s | %s | %s | %s | %s | %.1f× | %s |\n", k, px[k] / 1e6, cell(k, "softgfx"),
             cell(k, "render2d"), r, cell(k, "cairo"), cell(k, "agg"), cell(k, "agg-prim"), name, bt / ms[k, "softgfx"],
             seen[k, "render2d"] ? sprintf("%.2f×", bt / ms[k, "render2d"]) : "–"
    }
    print ""
    print "Pixel agreement with the softgfx image (share of touched pixels of equal colour):"
    print ""
    print "| primitives | Cairo | AGG scanline | AGG primitives |"
    print "|---|---:|---:|---:|"
    for (i = 1; i <= n; i++) {
      k = kinds[i]
      printf "| %s | %.3f | %.3f | %s |\n", k, ag[k, "cairo"], ag[k, "agg"], seen[k, "agg-prim"] ? sprintf("%.3f", ag[k, "agg-prim"]) : "–"
    }
  }' "$tmp/compare.tsv" "$tmp/render2d.tsv"
if [[ -n "$r2d_note" ]]; then printf '\n(render2d column empty: %s)\n' "$r2d_note"; fi

# SVG loading: parse_svg in process (thread CPU), then render2d's time_ms.load (wall-clock, the
# file read included) on the same generated 100 000-line drawing.
echo
build-bench/bench/raster2d/svg_load --reps "$reps" --write "$tmp/lines_load.svg"
: >"$tmp/load"
for ((i = 0; i < reps; i++)); do
  build-bench/softgfx render2d "$tmp/lines_load.svg" -o "$tmp/lines_load.png" --json |
    sed -n 's/.*"load":[[:space:]]*\([0-9.eE+-]*\).*/\1/p' >>"$tmp/load"
done
sort -g "$tmp/load" | awk -v bytes="$(stat -c %s "$tmp/lines_load.svg")" '{a[NR] = $1} END {
  m = (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2
  printf "softgfx render2d time_ms.load: median %.1f ms over %d runs, %.0f MB/s\n", m, NR, bytes / 1e3 / m }'
