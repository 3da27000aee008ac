-- The stick phase pooled over cycles: each signal regressed on the phase of the stick (0 just
-- after a slip, 1 at the next one's start) with one offset per cycle, and the slope's bootstrap
-- 95% band over cycles; relative_slope is the slope over the signal's mean. Does b-bar rise and
-- z-bar fall through the stick (paper, Results)?
-- Parameters: :experiment, :run, :signal; unbound: every one.
SELECT experiment, run_label, signal, sticks, samples, mean, slope, slope_lo, slope_hi,
       slope / mean AS relative_slope
  FROM run_stick_trends
 WHERE (:experiment IS NULL OR experiment = :experiment) AND (:run IS NULL OR run_label = :run)
   -- the newest recording of each experiment only: an experiment recorded again (its file
   -- edited) shares its stages with the earlier versions, whose rows would repeat
   AND run_id IN (SELECT r.run_id FROM runs r JOIN experiments e USING (experiment_id)
                   WHERE e.last_run_at = (SELECT max(last_run_at) FROM experiments
                                           WHERE name = e.name))
   AND (:signal IS NULL OR signal = :signal)
 ORDER BY run_id, signal;
