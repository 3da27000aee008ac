-- Fig. 2b: sample thickness h(t) and mean coordination number z_mean(t) per run.
-- Parameters (gsx query --param NAME=VALUE; unbound: every one): :experiment, :run (run_label).
SELECT experiment, run_label, time, thickness, z_mean FROM run_time_series
 WHERE (:experiment IS NULL OR experiment = :experiment) AND (:run IS NULL OR run_label = :run)
 ORDER BY experiment, run_label, time;
