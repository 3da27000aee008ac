-- Fig. 3: mu(t) per confining stress, with the mean betweenness of each snapshot.
-- Parameters (gsx query --param NAME=VALUE; unbound: every one): :experiment, :run (run_label).
SELECT ts.experiment, ts.confining_stress / 1e6 AS confining_stress_mpa, ts.time, ts.mu, nm.b_mean
  FROM run_time_series ts
  LEFT JOIN run_network nm ON nm.run_id = ts.run_id AND nm.step = ts.step
 WHERE (:experiment IS NULL OR ts.experiment = :experiment)
   AND (:run IS NULL OR ts.run_label = :run)
 ORDER BY ts.experiment, ts.confining_stress, ts.time;
