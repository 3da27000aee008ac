-- Fig. 5: the per-particle files (x, y, z, radius, b, z_contacts, pe) of the snapshots of the
-- run at 10 MPa, with the stage directory they sit in: stages/<stage_key>/<path>.
SELECT r.run_label, ps.snapshot, 'stages/' || ps.stage_key || '/' || ps.path AS file, ps.particles
  FROM runs r JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role LIKE 'analyze/%'
  JOIN particle_snapshots ps ON ps.stage_key = rs.stage_key
 WHERE r.confining_stress = 1e7
 ORDER BY r.run_id, ps.snapshot;
