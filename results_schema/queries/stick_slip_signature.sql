-- The paper's stick-slip signature per run, after a shear strain of :after_strain (shear
-- displacement / h; unbound: 0.3, past the usual transient): the slip events and how many
-- compact the layer (dh < 0), lose contacts (dz-bar < 0) and show a b-bar spike (of those
-- tested), also for the drops of 0.04 or more; and how many stick phases (from one event's end
-- to the next one's start) dilate it, and in how many b-bar rises (its last snapshot in the
-- phase above its first, counted from 50 us after the slip, past b-bar's relaxation from the
-- spike; phases with two such snapshots or more).
-- Parameters (gsx query --param NAME=VALUE; unbound: every one): :experiment, :run (run_label),
-- :after_strain.
WITH steady_start AS (
  SELECT run_id, min(time) AS t0 FROM run_time_series
   WHERE phase = 'shearing' AND shear_displacement >= coalesce(:after_strain, 0.3) * thickness
   GROUP BY run_id),
events AS (
  SELECT e.*, lag(e.t_end) OVER (PARTITION BY e.run_id ORDER BY e.t_start) AS previous_end
    FROM run_slip_events e JOIN steady_start s USING (run_id)
   WHERE e.t_start >= s.t0
     AND (:experiment IS NULL OR e.experiment = :experiment)
     AND (:run IS NULL OR e.run_label = :run)),
sticks AS (
  SELECT run_id,
         (SELECT thickness FROM run_time_series t WHERE t.run_id = e.run_id AND t.time <= e.t_start
           ORDER BY t.time DESC LIMIT 1) -
         (SELECT thickness FROM run_time_series t WHERE t.run_id = e.run_id AND t.time <= e.previous_end
           ORDER BY t.time DESC LIMIT 1) AS dilation,
         (SELECT b_mean FROM run_network n WHERE n.run_id = e.run_id AND n.time <= e.t_start
             AND n.time >= e.previous_end + 50e-6 ORDER BY n.time DESC LIMIT 1) -
         (SELECT b_mean FROM run_network n WHERE n.run_id = e.run_id AND n.time <= e.t_start
             AND n.time >= e.previous_end + 50e-6 ORDER BY n.time LIMIT 1) AS b_rise,
         (SELECT count(*) FROM run_network n WHERE n.run_id = e.run_id AND n.time <= e.t_start
             AND n.time >= e.previous_end + 50e-6) AS snapshots
    FROM events e WHERE previous_end IS NOT NULL)
SELECT e.experiment, e.run_label, e.confining_stress / 1e6 AS sigma_mpa, count(*) AS events,
       sum(e.mu_drop >= 0.02) AS drops_002, max(e.mu_drop) AS max_drop, avg(e.mu_drop) AS mean_drop,
       sum(e.thickness_change < 0) AS compacting, sum(e.z_mean_change < 0) AS z_dropping,
       count(e.b_peak_above_stick) AS tested, sum(e.b_peak_above_stick) AS spikes,
       round(1.0 * sum(e.b_peak_above_stick) / count(e.b_peak_above_stick), 3) AS peak_above_stick_fraction,
       sum(e.mu_drop >= 0.04) AS drops_004, sum(e.b_peak_above_stick * (e.mu_drop >= 0.04)) AS spikes_004,
       avg(e.b_mean_peak - e.b_mean_before) AS mean_b_rise,
       (SELECT count(*) FROM sticks s WHERE s.run_id = e.run_id) AS stick_phases,
       (SELECT sum(dilation > 0) FROM sticks s WHERE s.run_id = e.run_id) AS dilating,
       (SELECT count(*) FROM sticks s WHERE s.run_id = e.run_id AND snapshots >= 2) AS sampled_sticks,
       (SELECT sum(b_rise > 0) FROM sticks s WHERE s.run_id = e.run_id AND snapshots >= 2) AS b_rising
  FROM events e GROUP BY e.run_id ORDER BY e.run_id;
