#!/usr/bin/env bash
# Throughput of peer SPH codes beside droplet's on the same 2D water drop: particle-steps per
# second, particles x steps / wall seconds of the stepping loop alone, one row per code,
# size and thread count, written to peers.csv.
#
# The drop: a water disc of R = 4 mm and of R = 8 mm at 0.1 mm spacing, density 1000 kg/m^3,
# viscosity 0.001 Pa s, surface tension 0.0728 N/m, no gravity, no walls, released at rest.
# The peers get a square lattice of that spacing (N = 5024 and 20108) at 0.2% under rest
# density, both the same Becker & Teschner cohesion and a fixed step of 2.5e-6 s; droplet its
# own concentric rings (N = 4921 and 19441) from the scenes below, released from their
# slight ellipse. splishsplash_drop.py and salva2d/src/main.rs say why.
#
#   bash docs/peers/run.sh                 the measurement: run it on an idle machine, since
#                                          every figure is a wall time
#   STEPS=200 bash docs/peers/run.sh       a quick check of the whole chain
#
# Variables (defaults in brackets):
#   STEPS        steps of a run at R = 4 mm [3000: about 20 s for a peer on one thread]
#   STEPS_LARGE  steps of a run at R = 8 mm [STEPS/4: the same work at four times the particles]
#   THREADS      thread counts [1 2]
#   WORK         scratch: the venv, the salva2d build, every run's log [/tmp/droplet-peers]
#   OUT          the CSV [peers.csv beside this script]
#   DROPLET      droplet's binary [target/release/droplet of this repository, built if absent]
#   PYTHON       a Python 3.11, for the cp311 pySPlisHSPlasH wheel [python3]
# Needs: Python 3.11 with venv, cargo, and the system's libGL and libX11 (the wheel links
# them; installed with apt-get when missing and run as root).
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(cd "$HERE/../.." && pwd)
STEPS=${STEPS:-3000}
STEPS_LARGE=${STEPS_LARGE:-$(( (STEPS + 3) / 4 ))}
THREADS=${THREADS:-1 2}
WORK=${WORK:-/tmp/droplet-peers}
OUT=${OUT:-$HERE/peers.csv}
PYTHON=${PYTHON:-python3}
SPLASH_VERSION=2.19.0
SALVA_VERSION=0.11.0   # the one pinned in salva2d/Cargo.toml
mkdir -p "$WORK/logs"

say() { printf '%s\n' "$*" >&2; }

read -r load _ < /proc/loadavg
if awk -v l="$load" 'BEGIN { exit !(l > 0.5) }'; then
    say "warning: load average $load: other work is running, the figures will be low and noisy"
fi

# --- SPlisHSPlasH: the pinned wheel in a venv --------------------------------------------
libpath() { ldconfig -p | awk -v lib="$1" '$1 == lib { print $NF; exit }'; }
if [ -z "$(libpath libGL.so.1)" ] || [ -z "$(libpath libX11.so.6)" ] || [ -z "$(libpath libGLdispatch.so.0)" ]; then
    if [ "$(id -u)" = 0 ] && command -v apt-get > /dev/null; then
        apt-get update -qq && apt-get install -y -qq libgl1 libx11-6 > /dev/null
    else
        say "error: the wheel needs the system's libGL.so.1 and libX11.so.6 (Debian: libgl1 libx11-6)"
        exit 1
    fi
fi
if [ ! -x "$WORK/venv/bin/python" ]; then
    "$PYTHON" -m venv "$WORK/venv"
fi
"$WORK/venv/bin/pip" install --quiet --disable-pip-version-check "pysplishsplash==$SPLASH_VERSION"
# The wheel bundles its own libGLdispatch but also loads the system's libGLX through libGL,
# which then binds to the bundled, uninitialised copy and crashes the import (SIGSEGV in
# __glDispatchInit). Preloading the system's libGLdispatch gives both the same one.
SPLASH_PRELOAD=$(libpath libGLdispatch.so.0)

# --- salva2d: built from a copy, so that nothing is written into the repository ------------
rm -rf "$WORK/salva2d-src"
cp -r "$HERE/salva2d" "$WORK/salva2d-src"
cargo build --quiet --release --locked --manifest-path "$WORK/salva2d-src/Cargo.toml" \
    --target-dir "$WORK/salva2d-target"
SALVA=$WORK/salva2d-target/release/salva2d-drop

# --- droplet ------------------------------------------------------------------------------
if [ -z "${DROPLET:-}" ]; then
    DROPLET=$REPO/target/release/droplet
    [ -x "$DROPLET" ] || cargo build --quiet --release --locked --manifest-path "$REPO/Cargo.toml" --bin droplet
fi

# --- the runs -----------------------------------------------------------------------------
echo "code,method,threads,particles,steps,wall_seconds,particle_steps_per_second" > "$OUT"
failed=0

# A peer prints "RESULT,particles,steps,wall,rate,stable|UNSTABLE" as its last line.
peer_row() { # code method threads log
    local line
    line=$(grep '^RESULT,' "$4" | tail -1 || true)
    if [ -z "$line" ]; then
        say "error: $1 printed no result, see $4"; failed=1; return
    fi
    IFS=, read -r _ n steps wall rate state <<< "$line"
    [ "$state" = stable ] || { say "warning: $1 did not stay one drop, see $4"; failed=1; }
    echo "$1,$2,$3,$n,$steps,$wall,$rate" >> "$OUT"
    say "$(printf '%-12s %5s threads %6s particles %7.3f s %10.4g particle-steps/s' "$1" "$3" "$n" "$wall" "$rate")"
}

# droplet writes summary.json: its wall_seconds times the stepping loop only.
droplet_row() { # method threads dir log
    local line
    line=$("$PYTHON" - "$3/summary.json" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
ok = s["outcome"]["status"] == "completed" and s["drops"]["end"] == 1
print(s["particles"], s["steps"], s["wall_seconds"], s["particle_steps_per_second"], "stable" if ok else "UNSTABLE", sep=",")
EOF
    ) || { say "error: droplet wrote no summary, see $4"; failed=1; return; }
    IFS=, read -r n steps wall rate state <<< "$line"
    [ "$state" = stable ] || { say "warning: droplet did not stay one drop, see $4"; failed=1; }
    echo "droplet,$1,$2,$n,$steps,$wall,$rate" >> "$OUT"
    say "$(printf '%-12s %5s threads %6s particles %7.3f s %10.4g particle-steps/s' droplet "$2" "$n" "$wall" "$rate")"
}

for radius in 4e-3 8e-3; do
    steps=$STEPS
    [ "$radius" = 8e-3 ] && steps=$STEPS_LARGE
    for t in $THREADS; do
        log=$WORK/logs/splishsplash-R$radius-t$t.log
        OMP_NUM_THREADS=$t LD_PRELOAD=$SPLASH_PRELOAD "$WORK/venv/bin/python" "$HERE/splishsplash_drop.py" \
            --radius "$radius" --steps "$steps" --workdir "$WORK/splishsplash-R$radius-t$t" > "$log" 2>&1 || true
        peer_row splishsplash "WCSPH + Becker-Teschner 2007 + standard viscosity (pySPlisHSPlasH $SPLASH_VERSION)" "$t" "$log"

        log=$WORK/logs/salva2d-R$radius-t$t.log
        RAYON_NUM_THREADS=$t "$SALVA" --radius "$radius" --steps "$steps" > "$log" 2>&1 || true
        peer_row salva2d "DFSPH + Becker-Teschner 2007 + artificial viscosity (salva2d $SALVA_VERSION)" "$t" "$log"

        for scene in oscillating_csf_1261 paper/oscillating_csf_1261; do
            case $scene in
                paper/*) method="WCSPH + CSF with the paper's numerics (scenarios/$scene.yaml)" ;;
                *) method="WCSPH + CSF with the engine's defaults (scenarios/$scene.yaml)" ;;
            esac
            dir=$WORK/droplet-${scene//\//-}-R$radius-t$t
            log=$WORK/logs/droplet-${scene//\//-}-R$radius-t$t.log
            RAYON_NUM_THREADS=$t "$DROPLET" run "$REPO/scenarios/$scene.yaml" --set "geometry.radius=$radius" \
                --set "run.steps=$steps" --out "$dir" --force > "$log" 2>&1 || true
            droplet_row "$method" "$t" "$dir" "$log"
        done
    done
done

say "wrote $OUT (logs in $WORK/logs)"
exit $failed
