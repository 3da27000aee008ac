-- Fig. 2a: macroscopic friction mu(t) (tau / sigma) and mean betweenness b_mean(t) per run.
-- Parameters (gsx query --param NAME=VALUE; unbound: every one): :experiment, :run (run_label).
SELECT experiment, run_label, 'mu' AS signal, time, mu AS value FROM run_time_series
 WHERE (:experiment IS NULL OR experiment = :experiment) AND (:run IS NULL OR run_label = :run)
UNION ALL
SELECT experiment, run_label, 'b_mean', time, b_mean FROM run_network
 WHERE (:experiment IS NULL OR experiment = :experiment) AND (:run IS NULL OR run_label = :run)
ORDER BY experiment, run_label, signal, time;
