-- Fig. 7a: mean coordination number and mean betweenness per sample (I-IV) and protocol.
SELECT sample_label, protocol, count(*) AS snapshots, avg(z_mean) AS z_mean, avg(b_mean) AS b_mean
  FROM run_network WHERE sample_label IS NOT NULL
 GROUP BY sample_label, protocol ORDER BY protocol, sample_label;
