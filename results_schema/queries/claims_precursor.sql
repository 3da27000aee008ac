-- b-bar as a warning of a major slip (paper, Conclusions): for each score and horizon H, the AUC
-- of "a major slip starts within H" over stick samples only (time-weighted), its band from a
-- bootstrap over whole stick-slip cycles, the gain over mu alone in a logistic model, and the
-- lead times at the threshold of analysis.false_alarm_rate. AUC 0.5 is no skill; below 0.5 the
-- score falls before slips. Scores: b_detrended, b_slope, ln_path; baselines mu, thickness,
-- time_since_slip.
-- Parameters: :experiment, :run, :score; unbound: every one.
SELECT experiment, run_label, score, horizon * 1e6 AS horizon_us, positives, negatives,
       round(auc, 3) AS auc, round(auc_lo, 3) AS auc_lo, round(auc_hi, 3) AS auc_hi,
       round(delta_auc, 3) AS delta_auc, round(delta_lo, 3) AS delta_lo,
       round(delta_hi, 3) AS delta_hi, targets, warned, median_lead * 1e6 AS median_lead_us,
       lead_q1 * 1e6 AS lead_q1_us, lead_q3 * 1e6 AS lead_q3_us
  FROM run_precursor_skill
 WHERE (:experiment IS NULL OR experiment = :experiment) AND (:run IS NULL OR run_label = :run)
   -- the newest recording of each experiment only: an experiment recorded again (its file
   -- edited) shares its stages with the earlier versions, whose rows would repeat
   AND run_id IN (SELECT r.run_id FROM runs r JOIN experiments e USING (experiment_id)
                   WHERE e.last_run_at = (SELECT max(last_run_at) FROM experiments
                                           WHERE name = e.name))
   AND (:score IS NULL OR score = :score)
 ORDER BY run_id, score, horizon;
