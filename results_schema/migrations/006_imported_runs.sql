-- Runs imported from another engine (gsx import liggghts): a stage of kind 'import' stands for
-- pack, consolidate and shear, with the role 'import'. SQLite cannot change a CHECK constraint in
-- place, so the stages table is rebuilt (its rows kept) with the foreign keys that point at it
-- deferred to the commit, when every referenced stage exists again.
PRAGMA defer_foreign_keys = ON;
CREATE TEMP TABLE stages_before_006 AS SELECT * FROM stages;
DROP TABLE stages;
CREATE TABLE stages (
  stage_key       TEXT PRIMARY KEY,       -- SHA-256 of kind, parameters, input keys, physics version
  kind            TEXT NOT NULL CHECK (kind IN ('pack', 'consolidate', 'shear', 'analyze', 'events', 'report', 'import')),
  params_json     TEXT NOT NULL,
  physics_version TEXT NOT NULL,
  threads         INTEGER NOT NULL,
  status          TEXT NOT NULL CHECK (status IN ('pending', 'running', 'done', 'failed', 'skipped')),
  attempts        INTEGER NOT NULL DEFAULT 0,
  progress        REAL,                   -- fraction done, 0..1
  host            TEXT,
  pid             INTEGER,
  started_at      TEXT,
  finished_at     TEXT,
  wall_seconds    REAL,
  error_text      TEXT,
  log_path        TEXT                    -- relative to the workdir
);
INSERT INTO stages SELECT * FROM stages_before_006;
DROP TABLE stages_before_006;

-- An imported run's time series is its import stage's.
DROP VIEW run_time_series;
CREATE VIEW run_time_series AS
  SELECT e.name AS experiment, r.run_id, r.run_label, r.sample_label, r.protocol,
         r.confining_stress, ts.*
  FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id
  JOIN run_stages rs ON rs.run_id = r.run_id AND (rs.role LIKE 'shear/%' OR rs.role = 'import')
  JOIN time_series ts ON ts.stage_key = rs.stage_key;
