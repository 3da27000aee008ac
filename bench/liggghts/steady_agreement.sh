#!/usr/bin/env bash
# gsx against itself and against LIGGGHTS on the scaled reference's steady layer (issue 24):
# runs experiments/liggghts_steady_scaled.json (the reference's state at 0.48 mm sheared on 10 ms
# at 12 mm/s, as it is and perturbed by 1e-12 m with three seeds), exports the unperturbed run's
# starting state (gsx export liggghts: the top plate as fix rigid, no tangential history), shears
# it with Debian's LIGGGHTS for the same steps, imports LIGGGHTS' dumps into the same workdir and
# prints every run side by side. mu is compared at the dumps' 20 us cadence (LIGGGHTS' time
# series is its dumps'; gsx's rows at those steps), slips at each run's own cadence.
# Costs: the reference up to 0.48 mm (~15 min of one core, none in its own workdir), four gsx
# continuations (~4 min each), LIGGGHTS (~5 min).
# Usage: bench/liggghts/steady_agreement.sh [WORKDIR] [GSX]
#   (default /tmp/gsx_liggghts_steady, or the reference's workdir to share its stages; and
#   build/release/pipeline/gsx)
set -euo pipefail
cd "$(dirname "$0")/../.."
workdir="$(realpath -m "${1:-/tmp/gsx_liggghts_steady}")"
gsx="$(realpath "${2:-build/release/pipeline/gsx}")"
command -v liggghts >/dev/null || scripts/install-deps.sh --tests
"$gsx" run experiments/liggghts_steady_scaled.json -w "$workdir" --progress log
lig="$workdir/liggghts_steady"
if [ ! -f "$lig/contacts.dump" ] || [ ! -f "$lig/done" ]; then
  "$gsx" export liggghts -w "$workdir" --run "sample=gsx" --out "$lig"
  (cd "$lig" && liggghts -in layer.in -log log.liggghts -echo none > liggghts.out && touch done)
fi
# The reference's material (Y, nu, rho) and load.
"$gsx" import liggghts --atoms "$lig/atoms.dump" --contacts "$lig/contacts.dump" \
  --liggghts-input "$lig/layer.in" --gouge-types 1 --material 35e9,0.25,2900 \
  --normal-stress "500 kPa" --name liggghts_steady_scaled_liggghts --label liggghts \
  -w "$workdir" --progress log
# gsx's rows every 4 us, LIGGGHTS' at its dumps every 20 us: both on the 20-us grid of times.
"$gsx" query -w "$workdir" "
  SELECT run_label, count(*) AS samples, avg(normal_stress) AS sigma_mean,
         avg(mu) AS mu_mean, sqrt(avg(mu * mu) - avg(mu) * avg(mu)) AS mu_sd,
         avg(thickness) AS thickness_mean, avg(porosity) AS porosity_mean
  FROM run_time_series
  WHERE experiment IN ('liggghts_steady_scaled', 'liggghts_steady_scaled_liggghts')
    AND CAST(round(time * 1e6) AS INTEGER) % 20 = 0
  GROUP BY run_id ORDER BY run_id"
"$gsx" query -w "$workdir" "
  SELECT run_label, count(*) AS snapshots, avg(contacts) AS contacts_mean, avg(b_mean) AS b_mean,
         avg(z_mean) AS z_mean, avg(connected_fraction) AS f_conn
  FROM run_network
  WHERE experiment IN ('liggghts_steady_scaled', 'liggghts_steady_scaled_liggghts')
  GROUP BY run_id ORDER BY run_id"
"$gsx" query -w "$workdir" "
  SELECT run_label, count(event_index) AS slip_events, sum(mu_drop >= 0.04) AS major,
         avg(mu_drop) AS mu_drop_mean, max(mu_drop) AS mu_drop_max
  FROM run_slip_events
  WHERE experiment IN ('liggghts_steady_scaled', 'liggghts_steady_scaled_liggghts')
  GROUP BY run_id ORDER BY run_id"
