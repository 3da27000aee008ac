-- Fig. 7a: mean coordination number and mean betweenness per sample (I-IV) and protocol, over the
-- stick phases: the snapshots outside every slip event [t_start, t_end] of their run, after a
-- shear strain of :after_strain (displacement / box.ly; unbound: all; e.g. 0.3 leaves the
-- transient out). The spread is the standard deviation over those snapshots. Beside the paper's
-- z-bar and b-bar: z_bulk (away from the plates, whose missing contacts lower z-bar in a thin
-- sample) and b-bar's parts, the connected fraction and the mean path length (schema 7 on).
-- Parameters (gsx query --param NAME=VALUE; unbound: every one): :experiment, :after_strain.
SELECT n.experiment, n.sample_label, n.protocol, count(*) AS snapshots,
       avg(n.z_mean) AS z_mean, sqrt(max(avg(n.z_mean * n.z_mean) - avg(n.z_mean) * avg(n.z_mean), 0)) AS z_mean_sd,
       avg(n.b_mean) AS b_mean, sqrt(max(avg(n.b_mean * n.b_mean) - avg(n.b_mean) * avg(n.b_mean), 0)) AS b_mean_sd,
       avg(n.z_bulk) AS z_bulk, avg(n.bulk_grains) AS bulk_grains,
       avg(n.connected_fraction) AS connected_fraction, avg(n.mean_path_length) AS mean_path_length
  FROM run_network n JOIN runs r USING (run_id)
 WHERE n.sample_label IS NOT NULL AND (:experiment IS NULL OR n.experiment = :experiment)
   AND (:after_strain IS NULL OR n.shear_displacement >= :after_strain * r.ly)
   AND NOT EXISTS (SELECT 1 FROM run_slip_events e
                    WHERE e.run_id = n.run_id AND n.time BETWEEN e.t_start AND e.t_end)
 GROUP BY n.experiment, n.sample_label, n.protocol
 ORDER BY n.experiment, n.protocol, n.sample_label;
