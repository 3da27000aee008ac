#!/usr/bin/env bash
# One layer sheared by gsx and by LIGGGHTS, both measured by gsx's analysis: runs
# experiments/liggghts_agreement.json (the quickstart's layer under displacement control), exports
# its consolidated layer (gsx export liggghts), shears that with Debian's LIGGGHTS for the same
# displacement, imports LIGGGHTS' dumps into the same workdir (gsx import liggghts) and prints the
# two runs side by side: the time series' means, the network's, the slip events. Minutes on
# 2 cores. The LIGGGHTS run departs from gsx's where its script says (m* of plate contacts).
# Usage: bench/liggghts/agreement.sh [WORKDIR] [GSX]
#   (default /tmp/gsx_liggghts_agreement and build/release/pipeline/gsx)
set -euo pipefail
cd "$(dirname "$0")/../.."
workdir="$(realpath -m "${1:-/tmp/gsx_liggghts_agreement}")"
gsx="$(realpath "${2:-build/release/pipeline/gsx}")"
command -v liggghts >/dev/null || scripts/install-deps.sh --tests
"$gsx" run experiments/liggghts_agreement.json -w "$workdir" --progress log
lig="$workdir/liggghts"
"$gsx" export liggghts -w "$workdir" --out "$lig"
(cd "$lig" && liggghts -in layer.in -log log.liggghts -echo none > liggghts.out)
# The experiment's material (Y, nu, rho) and load.
"$gsx" import liggghts --atoms "$lig/atoms.dump" --contacts "$lig/contacts.dump" \
  --liggghts-input "$lig/layer.in" --gouge-types 1 --material 20e9,0.25,2900 \
  --normal-stress "500 kPa" --name liggghts_agreement_liggghts --label liggghts \
  -w "$workdir" --progress log
# The first millisecond (the start of shear) left out of the means.
"$gsx" query -w "$workdir" "
  SELECT experiment, count(*) AS samples, avg(normal_stress) AS sigma_mean,
         sqrt(avg(normal_stress * normal_stress) - avg(normal_stress) * avg(normal_stress))
           AS sigma_sd,
         avg(mu) AS mu_mean, sqrt(avg(mu * mu) - avg(mu) * avg(mu)) AS mu_sd,
         avg(thickness) AS thickness_mean, avg(porosity) AS porosity_mean,
         avg(z_mean) AS z_mean
  FROM run_time_series WHERE time >= 1e-3 GROUP BY experiment ORDER BY experiment"
"$gsx" query -w "$workdir" "
  SELECT experiment, count(*) AS snapshots, avg(contacts) AS contacts_mean,
         avg(b_mean) AS b_mean, avg(b_max) AS b_max_mean, avg(z_mean) AS z_mean,
         avg(pe_total) AS pe_mean
  FROM run_network WHERE time >= 1e-3 GROUP BY experiment ORDER BY experiment"
"$gsx" query -w "$workdir" "
  SELECT experiment, count(event_index) AS slip_events, avg(mu_drop) AS mu_drop_mean,
         max(mu_drop) AS mu_drop_max
  FROM run_slip_events GROUP BY experiment ORDER BY experiment"
echo "figures: $workdir/figures (quicklook_base.svg: gsx, quicklook_liggghts.svg: LIGGGHTS)"
