-- Per run: its slip statistics with the normal stress it actually carried (constant_force runs
-- carry their force over their own area, not the nominal stress), and per event means from
-- run_slip_events: duration, compaction, loss of contacts, b-bar's spike and when it came.
-- Parameters (gsx query --param NAME=VALUE; unbound: every one): :experiment, :run (run_label).
SELECT s.experiment, s.run_label, s.protocol, s.confining_stress / 1e6 AS nominal_mpa,
       s.mean_normal_stress / 1e6 AS carried_mpa, s.mean_mu, s.events, s.mean_mu_drop,
       s.peak_above_stick_fraction, s.b_slip_rate_r, s.b_slip_rate_lag,
       avg(e.duration) AS mean_duration, avg(e.thickness_change) AS mean_dh,
       avg(e.z_mean_change) AS mean_dz, avg(e.b_mean_peak - e.b_mean_before) AS mean_b_spike,
       avg(e.b_peak_delay) AS mean_b_peak_delay
  FROM run_slip_statistics s LEFT JOIN run_slip_events e USING (run_id)
 WHERE (:experiment IS NULL OR s.experiment = :experiment) AND (:run IS NULL OR s.run_label = :run)
 GROUP BY s.run_id ORDER BY s.run_id;
