-- Fig. 2a: macroscopic friction mu(t) and mean betweenness b_mean(t) of one run.
SELECT 'mu' AS signal, time, mu AS value FROM run_time_series
 WHERE run_id = (SELECT min(run_id) FROM runs)
UNION ALL
SELECT 'b_mean', time, b_mean FROM run_network
 WHERE run_id = (SELECT min(run_id) FROM runs)
ORDER BY signal, time;
