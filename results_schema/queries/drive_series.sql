-- Per run: how the claims statistics move with the drive (issue 24; docs/reproduction.md, How
-- the findings change with the drive), for an experiment whose runs differ in drive velocity
-- (the velocity steps of experiments/velocity_steps_scaled.json). The inertial number is the
-- mean over the run's own time series (a continued run's: its continuation only); the duty
-- cycle is the share of that time the layer spends in slip events; the S > 0 fractions (with
-- their Wilson intervals and the null at random stick times), z-bar's dip less the null's, and
-- b-bar's stick slope are those of claims_epoch.sql and claims_stick_trends.sql for the major
-- slips; the AUC is b-bar's detrended precursor score beside mu's at :horizon_us.
-- Runs of the experiment's newest recording whose events stage is done (a run still shearing has
-- no statistics yet, not zero slips); plate_mass (kg; NULL: its grains') tells
-- runs apart that differ in their top plate too (experiments/plate_mass_scaled.json).
-- Parameters: :experiment, :horizon_us (e.g. 100).
WITH newest AS (
  SELECT r.run_id FROM runs r JOIN experiments e USING (experiment_id)
   WHERE (:experiment IS NULL OR e.name = :experiment)
     AND e.last_run_at = (SELECT max(last_run_at) FROM experiments WHERE name = e.name)
     AND r.run_id IN (SELECT rs.run_id FROM run_stages rs JOIN stages s USING (stage_key)
                       WHERE rs.role = 'events' AND s.status = 'done')
), own AS (
  SELECT run_id, run_label, avg(inertial_number) AS inertial_number,
         max(time) - min(time) AS duration,
         max(shear_displacement) - min(shear_displacement) AS displacement
    FROM run_time_series
   WHERE run_id IN (SELECT run_id FROM newest)
   GROUP BY run_id
), slips AS (
  SELECT run_id, count(*) AS events, sum(event_class = 'major') AS major_events,
         sum(t_end - t_start) AS slipping
    FROM run_slip_events
   WHERE run_id IN (SELECT run_id FROM newest)
   GROUP BY run_id
), epochs AS (
  SELECT run_id,
         max(CASE signal WHEN 'b_mean' THEN fraction END) AS b_fraction,
         max(CASE signal WHEN 'b_mean' THEN fraction_lo END) AS b_lo,
         max(CASE signal WHEN 'b_mean' THEN fraction_hi END) AS b_hi,
         max(CASE signal WHEN 'b_mean' THEN null_fraction END) AS b_null,
         max(CASE signal WHEN 'ln_connected' THEN fraction END) AS connected_fraction,
         max(CASE signal WHEN 'ln_connected' THEN fraction_lo END) AS connected_lo,
         max(CASE signal WHEN 'ln_connected' THEN fraction_hi END) AS connected_hi,
         max(CASE signal WHEN 'ln_path' THEN fraction END) AS path_fraction,
         max(CASE signal WHEN 'ln_path' THEN fraction_lo END) AS path_lo,
         max(CASE signal WHEN 'ln_path' THEN fraction_hi END) AS path_hi,
         max(CASE signal WHEN 'z_mean' THEN mean_dip - null_mean_dip END) AS z_dip,
         max(CASE signal WHEN 'z_mean' THEN dip_lo - null_mean_dip END) AS z_dip_lo,
         max(CASE signal WHEN 'z_mean' THEN dip_hi - null_mean_dip END) AS z_dip_hi,
         max(CASE signal WHEN 'b_mean' THEN scored END) AS major_scored
    FROM run_epoch_statistics
   WHERE event_class = 'major' AND run_id IN (SELECT run_id FROM newest)
   GROUP BY run_id
), trends AS (
  SELECT run_id, slope AS b_stick_slope, slope_lo AS b_slope_lo, slope_hi AS b_slope_hi
    FROM run_stick_trends
   WHERE signal = 'b_mean' AND run_id IN (SELECT run_id FROM newest)
), skill AS (
  SELECT run_id,
         max(CASE score WHEN 'b_detrended' THEN auc END) AS b_auc,
         max(CASE score WHEN 'b_detrended' THEN auc_lo END) AS b_auc_lo,
         max(CASE score WHEN 'b_detrended' THEN auc_hi END) AS b_auc_hi,
         max(CASE score WHEN 'mu' THEN auc END) AS mu_auc
    FROM run_precursor_skill
   WHERE abs(horizon * 1e6 - :horizon_us) < 0.5
     AND run_id IN (SELECT run_id FROM newest)
   GROUP BY run_id
)
SELECT r.run_label, r.shear_velocity,
       coalesce(json_extract(r.config_json, '$.continuation.plates.mass'),
                json_extract(r.config_json, '$.plates.mass')) AS plate_mass,
       own.inertial_number, own.displacement,
       coalesce(slips.events, 0) AS events, coalesce(slips.major_events, 0) AS major_events,
       coalesce(slips.slipping, 0) / own.duration AS duty_cycle,
       epochs.major_scored, epochs.b_fraction, epochs.b_lo, epochs.b_hi, epochs.b_null,
       epochs.connected_fraction, epochs.connected_lo, epochs.connected_hi,
       epochs.path_fraction, epochs.path_lo, epochs.path_hi,
       epochs.z_dip, epochs.z_dip_lo, epochs.z_dip_hi,
       trends.b_stick_slope, trends.b_slope_lo, trends.b_slope_hi,
       skill.b_auc, skill.b_auc_lo, skill.b_auc_hi, skill.mu_auc
  FROM runs r JOIN own USING (run_id)
  LEFT JOIN slips USING (run_id) LEFT JOIN epochs USING (run_id)
  LEFT JOIN trends USING (run_id) LEFT JOIN skill USING (run_id)
 ORDER BY own.inertial_number;
