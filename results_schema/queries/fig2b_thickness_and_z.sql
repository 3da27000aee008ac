-- Fig. 2b: sample thickness h(t) and mean coordination number z_mean(t) of one run.
SELECT time, thickness, z_mean FROM run_time_series
 WHERE run_id = (SELECT min(run_id) FROM runs)
 ORDER BY time;
