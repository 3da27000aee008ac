-- Fig. 7b: complementary CDF of particle betweenness b per sample, averaged over its snapshots
-- (the paper takes 4 points in a stick phase; restrict `snapshot` to choose them).
-- Parameters (gsx query --param NAME=VALUE; unbound: every one): :experiment, :protocol
-- (constant_pressure or constant_force).
SELECT n.experiment, n.sample_label, n.protocol, json_extract(c.value, '$[0]') AS b,
       avg(json_extract(c.value, '$[1]')) AS ccdf
  FROM run_network n, json_each(n.b_ccdf_json) c
 WHERE n.sample_label IS NOT NULL AND (:experiment IS NULL OR n.experiment = :experiment)
   AND (:protocol IS NULL OR n.protocol = :protocol)
 GROUP BY n.experiment, n.sample_label, n.protocol, b
 ORDER BY n.experiment, n.protocol, n.sample_label, b;
