-- The stacked profile of a signal around the slips of a class (superposed epochs): the mean over
-- events of (signal - its mean in W-) against time from the slip's start (alignment 'time', s)
-- or against (t - t_start)/duration ('normalised'), with a bootstrap 95% band over events.
-- Parameters: :experiment, :run, :class, :signal, :alignment; unbound: every one.
SELECT experiment, run_label, event_class, signal, alignment, bin, center, mean, lo, hi, events
  FROM run_epoch_profiles
 WHERE (:experiment IS NULL OR experiment = :experiment) AND (:run IS NULL OR run_label = :run)
   -- the newest recording of each experiment only: an experiment recorded again (its file
   -- edited) shares its stages with the earlier versions, whose rows would repeat
   AND run_id IN (SELECT r.run_id FROM runs r JOIN experiments e USING (experiment_id)
                   WHERE e.last_run_at = (SELECT max(last_run_at) FROM experiments
                                           WHERE name = e.name))
   AND (:class IS NULL OR event_class = :class) AND (:signal IS NULL OR signal = :signal)
   AND (:alignment IS NULL OR alignment = :alignment)
 ORDER BY run_id, event_class, signal, alignment, bin;
