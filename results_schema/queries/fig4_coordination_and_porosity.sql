-- Fig. 4: z_mean and porosity n (h between the plates' contact surfaces) per confining stress:
-- means and range over the shear.
-- Parameters (gsx query --param NAME=VALUE; unbound: every one): :experiment, :run (run_label).
SELECT experiment, confining_stress / 1e6 AS confining_stress_mpa, count(*) AS samples,
       avg(z_mean) AS z_mean, avg(porosity) AS porosity,
       min(porosity) AS porosity_min, max(porosity) AS porosity_max
  FROM run_time_series
 WHERE (:experiment IS NULL OR experiment = :experiment) AND (:run IS NULL OR run_label = :run)
 GROUP BY experiment, confining_stress ORDER BY experiment, confining_stress;
