-- Fig. 7b: complementary CDF of particle betweenness b per sample, averaged over its snapshots
-- (the paper takes 4 points in a stick phase; restrict `snapshot` to choose them).
SELECT n.sample_label, json_extract(c.value, '$[0]') AS b, avg(json_extract(c.value, '$[1]')) AS ccdf
  FROM run_network n, json_each(n.b_ccdf_json) c
 WHERE n.protocol = 'constant_pressure'
 GROUP BY n.sample_label, b ORDER BY n.sample_label, b;
