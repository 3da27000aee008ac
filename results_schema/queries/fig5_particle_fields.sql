-- Fig. 5: the per-particle files (x, y, z, radius, b, z_contacts, pe) of one run's snapshots,
-- with the stage directory they sit in (stages/<stage_key>/<path>), and the SHA-256 and grain
-- count the analyze stage wrote them with, to check them by.
-- Parameters (gsx query --param NAME=VALUE; unbound: every one): :experiment, :run (run_label),
-- e.g. --param 'run=loading.confining_stress=1e+07' for fig3's 10 MPa run.
SELECT e.name AS experiment, r.run_label, ps.snapshot,
       'stages/' || ps.stage_key || '/' || ps.path AS file, ps.sha256, ps.particles
  FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id
  JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role LIKE 'analyze/%'
  JOIN particle_snapshots ps ON ps.stage_key = rs.stage_key
 WHERE (:experiment IS NULL OR e.name = :experiment) AND (:run IS NULL OR r.run_label = :run)
 ORDER BY r.run_id, ps.snapshot;
