-- Fig. 4: z_mean(t) and porosity n(t) per confining stress; and their means.
SELECT confining_stress / 1e6 AS confining_stress_mpa, count(*) AS samples,
       avg(z_mean) AS z_mean, avg(porosity) AS porosity,
       min(porosity) AS porosity_min, max(porosity) AS porosity_max
  FROM run_time_series GROUP BY confining_stress ORDER BY confining_stress;
