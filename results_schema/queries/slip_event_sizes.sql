-- Slip events per confining stress: how many, their mean friction drop, and the b_mean spike.
-- Parameters (gsx query --param NAME=VALUE; unbound: every one): :experiment, :run (run_label).
SELECT experiment, confining_stress / 1e6 AS confining_stress_mpa, count(*) AS events,
       avg(mu_drop) AS mean_mu_drop, max(mu_drop) AS max_mu_drop,
       avg(b_mean_peak - b_mean_before) AS mean_b_spike
  FROM run_slip_events
 WHERE (:experiment IS NULL OR experiment = :experiment) AND (:run IS NULL OR run_label = :run)
 GROUP BY experiment, confining_stress ORDER BY experiment, confining_stress;
