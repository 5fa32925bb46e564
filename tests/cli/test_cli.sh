#!/usr/bin/env bash
# CLI contract: exit codes and one-line errors; pack output certified by verify.
set -u
bin="$1"; data="$2"; tmp="$(mktemp -d)"; fail=0
trap 'rm -rf "$tmp"' EXIT
# The default scene without its "outputs" line: a plain packing scene.
grep -v '"outputs"' "$data/default.json" | sed 's|"seed": 1,|"seed": 1|' > "$tmp/plain.json"
check() {  # name expected_rc pattern cmd...
  local name="$1" want="$2" pat="$3"; shift 3
  out="$("$@" 2>&1)"; rc=$?
  if [ "$rc" != "$want" ]; then echo "FAIL $name: exit $rc, want $want: $out"; fail=1; return; fi
  if [ -n "$pat" ] && ! grep -q -- "$pat" <<<"$out"; then echo "FAIL $name: no '$pat' in: $out"; fail=1; fi
}
check help 0 "afpack pack" "$bin" --help
check unknown-command 2 "unknown command" "$bin" frobnicate
check missing-scene 2 "cannot open file" "$bin" pack "$tmp/none.json" --out "$tmp/o"
check no-out 2 "--out DIR is required" "$bin" pack "$tmp/plain.json"
check bad-kernel 2 "unknown kernel" "$bin" pack "$tmp/plain.json" --out "$tmp/o" --kernel wrong
[ -e "$tmp/o" ] && { echo "FAIL: bad input left an output directory"; fail=1; }
check pack 0 '"overlapping_pairs": 0' "$bin" pack "$tmp/plain.json" --out "$tmp/o" --max-particles 300 --json
for f in particles.wkt particles.csv domain.wkt report.json packing.svg; do
  [ -s "$tmp/o/$f" ] || { echo "FAIL: missing $f"; fail=1; }
done
check verify-ok 0 '"certified": true' "$bin" verify --domain "$tmp/o/domain.wkt" --particles "$tmp/o/particles.wkt"
# Corrupt one particle so it overlaps its neighbour: verify must say so and exit 1.
head -n 1 "$tmp/o/particles.wkt" > "$tmp/bad.wkt"; head -n 1 "$tmp/o/particles.wkt" >> "$tmp/bad.wkt"
check verify-overlap 1 '"overlapping_pairs": 1' "$bin" verify --domain "$tmp/o/domain.wkt" --particles "$tmp/bad.wkt"
echo "POLYGON((0 0, 1 0))" > "$tmp/broken.wkt"
check verify-bad-input 2 "broken.wkt:1:" "$bin" verify --domain "$tmp/o/domain.wkt" --particles "$tmp/broken.wkt"
# bench-accuracy: one row per kernel; filtered and exact certified by the exact verifier.
out="$("$bin" bench-accuracy "$tmp/plain.json" --max-particles 200 2>&1)"
for k in fast filtered exact; do grep -q "^| $k |" <<<"$out" || { echo "FAIL: bench-accuracy has no $k row: $out"; fail=1; }; done
for k in filtered exact; do
  ov="$(grep "^| $k |" <<<"$out" | awk -F'|' '{gsub(/ /,"",$7); gsub(/ /,"",$8); print $7 $8}')"
  [ "$ov" = "00" ] || { echo "FAIL: bench-accuracy $k overlapping/outside = $ov"; fail=1; }
done
check open-method 0 '"method": "open"' "$bin" pack "$tmp/plain.json" --out "$tmp/o2" --max-particles 200 --method open --json
# Particles that cannot fit at all: exit 2, naming both inradii; nothing is written.
cat > "$tmp/nofit.json" <<'JSON'
{"domain": {"type": "rectangle", "width": 1, "height": 1}, "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"fixed": 2}}}
JSON
check no-fit 2 "its inradius is 0.5, the smallest particle's inradius is 1.73" "$bin" pack "$tmp/nofit.json" --out "$tmp/nofit"
[ ! -e "$tmp/nofit" ] || { echo "FAIL: no-fit wrote $tmp/nofit"; fail=1; }
# A heuristic whose list (one polygon: its area passes the domain's) fits nowhere, while
# smaller particles of the distribution would: exit 2 saying so, not "no particle fits".
cat > "$tmp/hnofit.json" <<'JSON'
{"domain": {"type": "circle", "radius": 5, "vertices": 32}, "method": "gravity", "particles": {"shapes": [{"type": "regular", "vertices": 6, "fraction": 1, "size": {"fixed": 20}}, {"type": "regular", "vertices": 6, "fraction": 1e-6, "size": {"fixed": 0.5}}]}}
JSON
check heuristic-no-fit 2 "the gravity heuristic placed none of the 1 polygon of its list" "$bin" pack "$tmp/hnofit.json" --out "$tmp/hnofit"
[ ! -e "$tmp/hnofit" ] || { echo "FAIL: heuristic-no-fit wrote $tmp/hnofit"; fail=1; }
# verify reports the largest empty disc.
check verify-led 0 '"largest_empty_disc": {"radius": ' "$bin" verify --domain "$tmp/o/domain.wkt" --particles "$tmp/o/particles.wkt"
# The pipeline runs only what is asked: a plain scene has the stages pack and verify only.
stages="$(python3 -c 'import json,sys; print(",".join(s["name"] for s in json.load(open(sys.argv[1]))["stages"]))' "$tmp/o/report.json")"
[ "$stages" = "pack,verify" ] || { echo "FAIL: plain pack ran stages $stages"; fail=1; }
# Effects: Torres's diffusion example runs mesh, diffusion, effective_conductivity and
# writes its pictures and mesh.vtu with u and flux, byte-identical on a second run.
check torres 0 '"k_eff"' "$bin" pack "$data/torres/diffusion.json" --out "$tmp/td" --json
stages="$(python3 -c 'import json,sys; print(",".join(s["name"] for s in json.load(open(sys.argv[1]))["stages"]))' "$tmp/td/report.json")"
[ "$stages" = "pack,verify,mesh,effects.diffusion,effects.effective_conductivity" ] || { echo "FAIL: torres stages $stages"; fail=1; }
for f in field.svg flux.svg mesh.vtu; do [ -s "$tmp/td/$f" ] || { echo "FAIL: torres: missing $f"; fail=1; }; done
grep -q 'Name="u"' "$tmp/td/mesh.vtu" && grep -q 'Name="flux"' "$tmp/td/mesh.vtu" || { echo "FAIL: mesh.vtu lacks u or flux"; fail=1; }
"$bin" pack "$data/torres/diffusion.json" --out "$tmp/td2" > /dev/null 2>&1
cmp -s "$tmp/td/mesh.vtu" "$tmp/td2/mesh.vtu" || { echo "FAIL: mesh.vtu differs between two identical runs"; fail=1; }
sed 's|"source": "32\*y\*(1-y)+32\*x\*(1-x)"|"source": "32*y*(1-"|' "$data/torres/diffusion.json" > "$tmp/badsrc.json"
check bad-source 2 'effects\[0\].source: cannot parse' "$bin" pack "$tmp/badsrc.json" --out "$tmp/bs"
sed 's|"type": "effective_conductivity"|"type": "conduction"|' "$data/torres/diffusion.json" > "$tmp/badeff.json"
check bad-effect 2 "effects\[1\].type: unknown effect 'conduction'" "$bin" pack "$tmp/badeff.json" --out "$tmp/be"
# A plain scene writes no mesh file and its report has no "mesh" object.
for f in arrangement.txt mesh.vtu mesh.off mesh_veamy.txt mesh_torres.txt contacts.csv; do
  [ ! -e "$tmp/o/$f" ] || { echo "FAIL: plain pack wrote $f"; fail=1; }
done
grep -q '"mesh"' "$tmp/o/report.json" && { echo "FAIL: plain pack report has a mesh object"; fail=1; }
# "outputs": ["mesh"] writes every mesh file, and only what is listed (plus report.json).
sed 's|^{|{"outputs": ["mesh"], "mesh": {"weld_tolerance": 1e-9},|' "$tmp/plain.json" > "$tmp/mesh.json"
check pack-mesh 0 '"porosity"' "$bin" pack "$tmp/mesh.json" --out "$tmp/om" --max-particles 300 --json
for f in arrangement.txt mesh.vtu mesh.off mesh_veamy.txt mesh_torres.txt contacts.csv report.json; do
  [ -s "$tmp/om/$f" ] || { echo "FAIL: pack with mesh outputs: missing $f"; fail=1; }
done
[ ! -e "$tmp/om/particles.wkt" ] || { echo "FAIL: particles.wkt written though not listed"; fail=1; }
# Deterministic: the same scene and seed give byte-identical mesh files.
"$bin" pack "$tmp/mesh.json" --out "$tmp/om2" --max-particles 300 > /dev/null 2>&1
for f in arrangement.txt mesh.vtu mesh.off mesh_veamy.txt mesh_torres.txt contacts.csv mesh.svg; do
  cmp -s "$tmp/om/$f" "$tmp/om2/$f" || { echo "FAIL: $f differs between two identical runs"; fail=1; }
done
# The fast kernel does not certify: its 300-hole packing overlaps by ulps (24 pairs, seed
# 1), so a mesh is refused with the kernel named, and nothing is written.
sed 's|^{|{"outputs": ["mesh"],|' "$data/bench_holes300.json" > "$tmp/fastmesh.json"
check fast-mesh 2 'not certified ([1-9][0-9]* overlapping pairs, 0 outside), so it is not meshed; the fast kernel does not certify' "$bin" pack "$tmp/fastmesh.json" --out "$tmp/ofm"
[ ! -e "$tmp/ofm" ] || { echo "FAIL: a refused mesh wrote $tmp/ofm"; fail=1; }
sed 's|^{|{"outputs": ["contacts.csv", "particles.wkt"],|' "$tmp/plain.json" > "$tmp/mesh1.json"
check pack-one-mesh-file 0 "" "$bin" pack "$tmp/mesh1.json" --out "$tmp/om1" --max-particles 100
[ -s "$tmp/om1/contacts.csv" ] && [ -s "$tmp/om1/particles.wkt" ] && [ ! -e "$tmp/om1/mesh.vtu" ] ||
  { echo "FAIL: outputs [contacts.csv, particles.wkt] wrote: $(ls "$tmp/om1")"; fail=1; }
sed 's|^{|{"outputs": ["mesh.vtk"],|' "$tmp/plain.json" > "$tmp/badout.json"
check bad-output-name 2 "outputs\[0\]: unknown output 'mesh.vtk'" "$bin" pack "$tmp/badout.json" --out "$tmp/ob"
sed 's|^{|{"mesh": {"weld_tol": 1},|' "$tmp/plain.json" > "$tmp/badmesh.json"
check bad-mesh-field 2 "mesh.weld_tol: unknown field" "$bin" pack "$tmp/badmesh.json" --out "$tmp/ob"
# afpack mesh on a packing file: verified first, then meshed; a bad packing is refused.
check mesh-cmd 0 '"voids"' "$bin" mesh --domain "$tmp/o/domain.wkt" --particles "$tmp/o/particles.wkt" --out "$tmp/mo"
for f in arrangement.txt mesh.vtu mesh.off mesh_veamy.txt mesh_torres.txt contacts.csv report.json; do
  [ -s "$tmp/mo/$f" ] || { echo "FAIL: afpack mesh: missing $f"; fail=1; }
done
check mesh-uncertified 1 "not certified" "$bin" mesh --domain "$tmp/o/domain.wkt" --particles "$tmp/bad.wkt" --out "$tmp/mbad"
[ ! -e "$tmp/mbad" ] || { echo "FAIL: mesh of a bad packing wrote $tmp/mbad"; fail=1; }
check mesh-bad-tol 2 "--weld-tolerance: 'x' is not a number" "$bin" mesh --domain "$tmp/o/domain.wkt" --particles "$tmp/o/particles.wkt" --out "$tmp/mt" --weld-tolerance x
check mesh-bad-gap 2 "--boundary-gap: '-1' is not a finite number >= 0" "$bin" mesh --domain "$tmp/o/domain.wkt" --particles "$tmp/o/particles.wkt" --out "$tmp/mt" --boundary-gap -1
# A fine circle is packed as its chords; the mesh of the files welds the particles to the
# wall only when given the pack report's departure as --boundary-gap.
awk 'BEGIN { printf "{\"domain\": {\"wkt\": \"POLYGON(("; for (i = 0; i <= 4000; i++) printf "%s%.17g %.17g", (i ? ", " : ""), 20 * cos(6.283185307179586 * (i % 4000) / 4000), 20 * sin(6.283185307179586 * (i % 4000) / 4000); printf "))\"}, \"particles\": {\"shapes\": [{\"type\": \"regular\", \"vertices\": 6}], \"size\": {\"distribution\": \"uniform\", \"min\": 0.8, \"max\": 1.6}}, \"method\": \"open\", \"max_particles\": 300}\n" }' > "$tmp/fine.json"
check fine-pack 0 '"boundary_vertices_dropped": [1-9]' "$bin" pack "$tmp/fine.json" --out "$tmp/of" --json
gap=$(grep -o '"boundary_max_deviation": [0-9.e-]*' "$tmp/of/report.json" | awk '{ print $2 * 1.000001 }')
"$bin" mesh --domain "$tmp/of/domain.wkt" --particles "$tmp/of/particles.wkt" --out "$tmp/mf0" > /dev/null 2>&1
"$bin" mesh --domain "$tmp/of/domain.wkt" --particles "$tmp/of/particles.wkt" --out "$tmp/mf1" --boundary-gap "$gap" > /dev/null 2>&1
pb0=$(grep -o '"particle_boundary": [0-9]*' "$tmp/mf0/report.json" | awk '{ print $2 }')
pb1=$(grep -o '"particle_boundary": [0-9]*' "$tmp/mf1/report.json" | awk '{ print $2 }')
[ -n "$pb0" ] && [ -n "$pb1" ] && [ "$pb1" -gt $((4 * pb0 + 10)) ] || { echo "FAIL: --boundary-gap $gap: particle_boundary $pb0 -> $pb1"; fail=1; }
check mesh-missing 2 "expected --domain" "$bin" mesh --domain "$tmp/o/domain.wkt" --out "$tmp/mt"
# The human summary (the default) lists every file written; the default scene writes its plots.
check summary 0 "certified: yes" "$bin" pack "$data/default.json" --out "$tmp/od"
for f in psd.svg rose.svg coordination.svg porosity.svg voids.svg mesh.svg; do
  [ -s "$tmp/od/$f" ] || { echo "FAIL: default scene: missing $f"; fail=1; }
done
listed="$("$bin" pack "$data/default.json" --out "$tmp/od" | grep '^  files in')"
for f in $(ls "$tmp/od"); do grep -q " $f" <<<"$listed" || { echo "FAIL: summary does not list $f: $listed"; fail=1; }; done
grep -q '"statistics"' "$tmp/od/report.json" || { echo "FAIL: default report has no statistics"; fail=1; }
# The progress line never appears in a pipe (stderr is not a terminal here); on a
# terminal (script(1) gives one) it does, and --quiet silences it.
out="$("$bin" pack "$data/bench_box_1e5.json" --out "$tmp/pg" --max-particles 9000 2>&1)"
grep -q "particles placed" <<<"$out" && { echo "FAIL: progress line in a pipe"; fail=1; }
if command -v script > /dev/null; then
  tty_out="$(script -qc "$bin pack $data/bench_box_1e5.json --out $tmp/pg --max-particles 9000" /dev/null 2>&1)"
  grep -q "particles placed" <<<"$tty_out" || { echo "FAIL: no progress line on a terminal"; fail=1; }
  tty_out="$(script -qc "$bin pack $data/bench_box_1e5.json --out $tmp/pg --max-particles 9000 --quiet" /dev/null 2>&1)"
  grep -q "particles placed" <<<"$tty_out" && { echo "FAIL: --quiet printed a progress line"; fail=1; }
fi
# particles.csv: the principal axis always, the coordination when the mesh stage ran
# (-1 otherwise); a rectangle's principal axis is its rotation modulo 180.
head -1 "$tmp/od/particles.csv" | grep -q ',principal_angle,coordination$' || { echo "FAIL: csv header"; fail=1; }
awk -F, 'NR > 1 && $10 < 0 { bad = 1 } END { exit bad }' "$tmp/od/particles.csv" || { echo "FAIL: default scene csv lacks coordination"; fail=1; }
awk -F, 'NR > 1 && $10 != -1 { bad = 1 } END { exit bad }' "$tmp/o/particles.csv" || { echo "FAIL: plain scene csv has coordination"; fail=1; }
awk -F, 'NR > 1 && $2 == "rectangle" { d = ($6 % 180) - $9; if (d > 1e-6 || d < -1e-6) bad = 1 } END { exit bad }' "$tmp/od/particles.csv" ||
  { echo "FAIL: rectangle principal angle is not its rotation"; fail=1; }
# packing.svg: colour by contacts (runs the mesh), and a heat map above its particle limit.
sed 's|^{|{"packing_svg": {"color": "contacts"},|' "$tmp/plain.json" > "$tmp/pc.json"
check svg-contacts 0 "mesh:" "$bin" pack "$tmp/pc.json" --out "$tmp/pc" --max-particles 200
sed 's|^{|{"packing_svg": {"max_particles": 10},|' "$tmp/plain.json" > "$tmp/ph.json"
check svg-heatmap 0 "" "$bin" pack "$tmp/ph.json" --out "$tmp/ph" --max-particles 200
grep -q 'class="heatmap"' "$tmp/ph/packing.svg" && ! grep -q '<polygon' "$tmp/ph/packing.svg" ||
  { echo "FAIL: packing.svg above its limit is not a heat map"; fail=1; }
sed 's|^{|{"packing_svg": {"color": "red"},|' "$tmp/plain.json" > "$tmp/pb.json"
check svg-bad-color 2 "packing_svg.color: must be" "$bin" pack "$tmp/pb.json" --out "$tmp/pb"
# --time-limit: a certified partial packing marked incomplete; a bad value is exit 2.
check time-limit 0 '"complete": false' "$bin" pack "$data/bench_box_1e5.json" --out "$tmp/tl" --time-limit 0.05 --json
grep -q '"certified": true' "$tmp/tl/report.json" || { echo "FAIL: time-limited packing not certified"; fail=1; }
check time-limit-bad 2 "--time-limit: 'soon' is not a number" "$bin" pack "$tmp/plain.json" --out "$tmp/tlb" --time-limit soon
grep -q '"complete": true' "$tmp/o/report.json" || { echo "FAIL: a full packing is not marked complete"; fail=1; }
# The peak RSS is reported, and it is at least the particle storage it must hold.
python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); sys.exit(0 if r["peak_rss_bytes"] >= 64 * r["particles"] else 1)' \
  "$tmp/o/report.json" || { echo "FAIL: report.json peak_rss_bytes missing or below the particles' storage"; fail=1; }
# SIGINT / SIGTERM at several points of a real run: the previous output stays as it was
# (or, if the run had finished, is fully replaced) and no staging directory is left.
"$bin" pack "$data/bench_box_1e5.json" --out "$tmp/sg" --max-particles 20000 > /dev/null 2>&1
cp "$tmp/sg/particles.wkt" "$tmp/sg_before.wkt"
for sig in INT TERM; do
  for delay in 0.05 0.3 0.6 1.0 1.5; do
    "$bin" pack "$data/bench_box_1e5.json" --out "$tmp/sg" --seed 7 > /dev/null 2>&1 &
    pid=$!
    sleep "$delay"; kill -s "$sig" "$pid" 2> /dev/null; wait "$pid" 2> /dev/null
    ls -d "$tmp"/sg.partial.* "$tmp"/sg.old.* > /dev/null 2>&1 && { echo "FAIL: SIG$sig at $delay s left a staging directory"; fail=1; }
    if ! cmp -s "$tmp/sg/particles.wkt" "$tmp/sg_before.wkt"; then
      grep -q '"complete": true' "$tmp/sg/report.json" || { echo "FAIL: SIG$sig at $delay s left a changed, incomplete output"; fail=1; }
      "$bin" pack "$data/bench_box_1e5.json" --out "$tmp/sg" --max-particles 20000 > /dev/null 2>&1
    fi
  done
done
# A write that fails (file size limit, SIGXFSZ ignored): exit 2 naming the file and the OS
# error; the previous output intact.
out="$(trap '' XFSZ; ulimit -f 20; "$bin" pack "$data/default.json" --out "$tmp/sg" --seed 3 2>&1)"; rc=$?
[ "$rc" = 2 ] && grep -q "sg/.*: write failed (File too large)" <<<"$out" || { echo "FAIL: failing write: exit $rc: $out"; fail=1; }
cmp -s "$tmp/sg/particles.wkt" "$tmp/sg_before.wkt" || { echo "FAIL: a failed write changed the previous output"; fail=1; }
ls -d "$tmp"/sg.partial.* > /dev/null 2>&1 && { echo "FAIL: a failed write left a staging directory"; fail=1; }
# An output path that is a file, below a file, or not writable: exit 2 naming it, the file
# untouched. (Root ignores permissions: a read-only file system stands in for it.)
echo keep > "$tmp/afile"
check out-is-file 2 "afile: exists and is not a directory" "$bin" pack "$tmp/plain.json" --out "$tmp/afile" --max-particles 50
[ "$(cat "$tmp/afile")" = keep ] || { echo "FAIL: --out onto a file changed it"; fail=1; }
check out-below-file 2 "afile/sub: cannot create output directory (Not a directory)" "$bin" pack "$tmp/plain.json" --out "$tmp/afile/sub" --max-particles 50
if [ "$(id -u)" = 0 ]; then
  check out-not-writable 2 "/proc/afpack_out: cannot create output directory" "$bin" pack "$tmp/plain.json" --out /proc/afpack_out --max-particles 50
else
  mkdir -p "$tmp/ro" && chmod 555 "$tmp/ro"
  check out-not-writable 2 "ro/out: cannot create output directory (Permission denied)" "$bin" pack "$tmp/plain.json" --out "$tmp/ro/out" --max-particles 50
  chmod 755 "$tmp/ro"
fi
# Limits, each exit 2 before any work, naming the field.
cat > "$tmp/far.json" <<'JSON'
{"domain": {"wkt": "POLYGON((1e16 0, 1.0000000001e16 0, 1.0000000001e16 1e6, 1e16 1e6, 1e16 0))"}, "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"fixed": 1}}}
JSON
check limit-coordinates 2 "vertex 0 has a coordinate of 1e+16, beyond +-1e15" "$bin" pack "$tmp/far.json" --out "$tmp/lim"
cat > "$tmp/tiny.json" <<'JSON'
{"domain": {"type": "rectangle", "width": 1e7, "height": 1e7}, "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"fixed": 1e-5}}}
JSON
check limit-size 2 "particles.size: the smallest size 1e-05 is below 1e-10 of the largest coordinate" "$bin" pack "$tmp/tiny.json" --out "$tmp/lim"
cat > "$tmp/mem.json" <<'JSON'
{"domain": {"type": "rectangle", "width": 1e5, "height": 1e5}, "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"fixed": 1}}, "max_particles": 100000000, "outputs": ["mesh"]}
JSON
check limit-memory 2 "max_particles: the run may place 1e+08 particles and needs about" "$bin" pack "$tmp/mem.json" --out "$tmp/lim"
[ ! -e "$tmp/lim" ] || { echo "FAIL: a refused scene wrote $tmp/lim"; fail=1; }
# afpack stats on a packing file; per-command help with an example.
check stats-cmd 0 '"fabric_anisotropy"' "$bin" stats --domain "$tmp/od/domain.wkt" --particles "$tmp/od/particles.wkt" --out "$tmp/st"
for f in psd.svg rose.svg coordination.svg porosity.svg voids.svg particles.vtu stats.json; do
  [ -s "$tmp/st/$f" ] || { echo "FAIL: afpack stats: missing $f"; fail=1; }
done
check stats-bad 1 "not certified" "$bin" stats --domain "$tmp/o/domain.wkt" --particles "$tmp/bad.wkt"
for c in pack mesh stats verify; do check "help-$c" 0 "Example:" "$bin" "$c" --help; done
# The gravity heuristic: its report block, the --method override, layers refused by a front.
check gravity 0 '"discarded": ' "$bin" pack "$data/torres/gravity_5-7v.json" --out "$tmp/gr" --json
check gravity-layers 0 '"efficiency": 0.7' "$bin" pack "$data/torres/gravity_layers.json" --out "$tmp/gl" --json
check gravity-method 0 '"method": "gravity"' "$bin" pack "$tmp/plain.json" --out "$tmp/gm" --max-particles 200 --method gravity --json
check layers-open 2 "the scene has layers, which only the gravity and density heuristics pack" "$bin" pack "$data/torres/gravity_layers.json" --out "$tmp/glo" --method open
# The density heuristic: the same report block, the --method override on a layered scene,
# the summary's wording, and an unknown method named.
check density 0 '"room_reused": ' "$bin" pack "$data/torres/density_5-7v.json" --out "$tmp/de" --json
check density-method 0 '"method": "density"' "$bin" pack "$data/torres/gravity_layers.json" --out "$tmp/dm" --method density --json
check density-summary 0 "(density heuristic, filtered kernel" "$bin" pack "$data/torres/density_holed.json" --out "$tmp/dh"
check time-limit-first 2 "before the first particle was placed" "$bin" pack "$data/../tests/fuzz/regressions/scene/density_long_spike_time_limit.json" --out "$tmp/tl" --time-limit 0.05
check method-unknown 2 "--method: must be open, closed, gravity or density" "$bin" pack "$tmp/plain.json" --out "$tmp/mu" --method densty
# The LMGC90 export: one $bdyty per particle of the report, listed in the summary.
cat > "$tmp/lmgc.json" <<'JSON'
{"domain": {"type": "rectangle", "width": 20, "height": 20}, "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"distribution": "uniform", "min": 1.0, "max": 1.2}}, "outputs": ["BODIES.DAT"]}
JSON
check lmgc90 0 "BODIES.DAT" "$bin" pack "$tmp/lmgc.json" --out "$tmp/lm"
n_bodies="$(grep -c '^\$bdyty' "$tmp/lm/BODIES.DAT")"
n_report="$(grep -m1 '"particles": [0-9]' "$tmp/lm/report.json" | tr -dc 0-9)"
[ -n "$n_report" ] && [ "$n_bodies" = "$n_report" ] || { echo "FAIL: BODIES.DAT has $n_bodies bodies, the report $n_report particles"; fail=1; }
exit $fail
