-- Per run, event class and signal: the superposed-epoch test of "b-bar spikes at slip" (issue 23;
-- docs/reproduction.md): the fraction of events with S > 0 (the slip's second half above both
-- windows beside it) with its Wilson interval, beside the same at random stick times (the null,
-- about 1/3 for noise); S in units of the pooled noise; the step W+ - W- (microslips reduce
-- b-bar?); z-bar's dip in the slip against the null's.
-- Parameters: :experiment, :run (run_label), :class (major, intermediate, micro, all),
-- :signal (b_mean, ln_path, ln_connected, z_mean, z_bulk, z_load_bearing, z_non_rattler,
-- thickness, mu); unbound: every one.
SELECT experiment, run_label, event_class, signal, events, scored,
       round(fraction, 3) AS fraction, round(fraction_lo, 3) AS lo, round(fraction_hi, 3) AS hi,
       round(null_fraction, 3) AS null_fraction, round(null_lo, 3) AS null_lo,
       round(null_hi, 3) AS null_hi, noise, round(mean_s_scaled, 2) AS mean_s_scaled,
       round(s_scaled_lo, 2) AS s_lo, round(s_scaled_hi, 2) AS s_hi, mean_step, step_lo, step_hi,
       mean_dip, dip_lo, dip_hi, null_mean_dip, mean_recovery
  FROM run_epoch_statistics
 WHERE (:experiment IS NULL OR experiment = :experiment) AND (:run IS NULL OR run_label = :run)
   -- the newest recording of each experiment only: an experiment recorded again (its file
   -- edited) shares its stages with the earlier versions, whose rows would repeat
   AND run_id IN (SELECT r.run_id FROM runs r JOIN experiments e USING (experiment_id)
                   WHERE e.last_run_at = (SELECT max(last_run_at) FROM experiments
                                           WHERE name = e.name))
   AND (:class IS NULL OR event_class = :class) AND (:signal IS NULL OR signal = :signal)
 ORDER BY run_id, CASE event_class WHEN 'major' THEN 0 WHEN 'intermediate' THEN 1
                  WHEN 'micro' THEN 2 ELSE 3 END, signal;
