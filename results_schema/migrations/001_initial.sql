-- gsx results database, schema version 1. Units: results_schema/README.md.
-- Only the orchestrating gsx process writes; each stage's results arrive in one transaction.

CREATE TABLE experiments (
  experiment_id   INTEGER PRIMARY KEY,
  name            TEXT NOT NULL,
  experiment_hash TEXT NOT NULL UNIQUE,   -- SHA-256 of canonical_json
  canonical_json  TEXT NOT NULL,          -- the document in SI units, defaults filled in
  source          TEXT NOT NULL,          -- file it was read from
  first_run_at    TEXT NOT NULL,          -- ISO 8601 UTC
  last_run_at     TEXT NOT NULL
);

CREATE TABLE runs (
  run_id           INTEGER PRIMARY KEY,
  experiment_id    INTEGER NOT NULL REFERENCES experiments(experiment_id),
  run_label        TEXT NOT NULL,
  sample_label     TEXT,                  -- series label (I, II, ...) or NULL
  protocol         TEXT NOT NULL CHECK (protocol IN ('constant_pressure', 'constant_force')),
  confining_stress REAL NOT NULL,         -- Pa
  normal_force     REAL,                  -- N, constant_force only
  shear_velocity   REAL NOT NULL,         -- m/s
  n_particles      INTEGER NOT NULL,
  seed             INTEGER NOT NULL,
  lx               REAL NOT NULL,         -- m
  ly               REAL NOT NULL,         -- m
  lz               REAL NOT NULL,         -- m
  config_json      TEXT NOT NULL,         -- everything else: json_extract(config_json, '$.material.friction')
  UNIQUE (experiment_id, run_label)
);

CREATE TABLE stages (
  stage_key       TEXT PRIMARY KEY,       -- SHA-256 of kind, parameters, input keys, physics version
  kind            TEXT NOT NULL CHECK (kind IN ('pack', 'consolidate', 'shear', 'analyze', 'events', 'report')),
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

CREATE TABLE stage_inputs (
  stage_key TEXT NOT NULL REFERENCES stages(stage_key),
  position  INTEGER NOT NULL,
  input_key TEXT NOT NULL REFERENCES stages(stage_key),
  PRIMARY KEY (stage_key, position)
) WITHOUT ROWID;

-- Stages are shared between runs (one packing serves a whole sweep); role names the stage's
-- place in a run: pack, consolidate, shear/<segment>, analyze/<segment>, events, report.
CREATE TABLE run_stages (
  run_id    INTEGER NOT NULL REFERENCES runs(run_id),
  role      TEXT NOT NULL,
  stage_key TEXT NOT NULL REFERENCES stages(stage_key),
  PRIMARY KEY (run_id, role)
) WITHOUT ROWID;
CREATE INDEX run_stages_by_stage ON run_stages(stage_key);

CREATE TABLE provenance (
  stage_key             TEXT PRIMARY KEY REFERENCES stages(stage_key),
  gsx_version           TEXT NOT NULL,
  git_commit            TEXT NOT NULL,
  compiler              TEXT NOT NULL,
  compiler_flags        TEXT NOT NULL,
  eigen_version         TEXT NOT NULL,
  boost_version         TEXT NOT NULL,
  sqlite_version        TEXT NOT NULL,
  nlohmann_json_version TEXT NOT NULL,
  spdlog_version        TEXT NOT NULL,
  host                  TEXT NOT NULL,
  threads               INTEGER NOT NULL,
  command_line          TEXT NOT NULL,
  experiment_json       TEXT NOT NULL,
  experiment_hash       TEXT NOT NULL,
  seed                  INTEGER,
  started_at            TEXT NOT NULL,
  finished_at           TEXT NOT NULL,
  wall_seconds          REAL NOT NULL,
  cpu_seconds           REAL NOT NULL,    -- user + system of the worker process
  peak_memory_bytes     INTEGER NOT NULL, -- maximum resident set of the worker process
  exit_status           INTEGER NOT NULL,
  error_text            TEXT
);

CREATE TABLE artifacts (
  stage_key TEXT NOT NULL REFERENCES stages(stage_key),
  path      TEXT NOT NULL,                -- relative to the stage directory
  sha256    TEXT NOT NULL,
  bytes     INTEGER NOT NULL,
  PRIMARY KEY (stage_key, path)
) WITHOUT ROWID;

-- Macroscopic signals sampled during consolidation and shear (paper, fig. 2-4).
CREATE TABLE time_series (
  stage_key          TEXT NOT NULL REFERENCES stages(stage_key),
  step               INTEGER NOT NULL,    -- timestep index since the start of the stage's phase
  time               REAL NOT NULL,       -- s since the start of shear (consolidation: of loading)
  shear_displacement REAL NOT NULL,       -- m, top plate in x
  mu                 REAL NOT NULL,       -- shear force / normal force on the top plate
  normal_stress      REAL NOT NULL,       -- Pa
  shear_stress       REAL NOT NULL,       -- Pa
  thickness          REAL NOT NULL,       -- h, m
  porosity           REAL NOT NULL,       -- n = 1 - V_solid / (lx h lz)
  z_mean             REAL NOT NULL,       -- mean coordination number
  kinetic_energy     REAL NOT NULL,       -- J
  inertial_number    REAL NOT NULL,
  PRIMARY KEY (stage_key, step)
) WITHOUT ROWID;

-- Contact-network measures per snapshot (paper, fig. 2, 3, 7a).
CREATE TABLE network_measures (
  stage_key          TEXT NOT NULL REFERENCES stages(stage_key),  -- analyze stage
  snapshot           INTEGER NOT NULL,    -- index within the run
  step               INTEGER NOT NULL,
  time               REAL NOT NULL,       -- s since the start of shear
  shear_displacement REAL NOT NULL,       -- m
  nodes              INTEGER NOT NULL,    -- gouge particles
  contacts           INTEGER NOT NULL,    -- gouge-gouge contacts
  b_mean             REAL NOT NULL,       -- mean normalised betweenness (networkx normalized=True)
  b_max              REAL NOT NULL,
  b_p50              REAL NOT NULL,
  b_p90              REAL NOT NULL,
  b_p99              REAL NOT NULL,
  z_mean             REAL NOT NULL,
  rattler_fraction   REAL NOT NULL,       -- nodes with z < 2
  components         INTEGER NOT NULL,
  largest_component  INTEGER NOT NULL,
  mean_path_length   REAL NOT NULL,       -- hops
  pe_total           REAL,                -- J
  b_ccdf_json        TEXT NOT NULL,       -- [[threshold, fraction of particles with b >= it], ...]
  PRIMARY KEY (stage_key, snapshot)
) WITHOUT ROWID;

-- Per-particle data of each snapshot stay in the stage directory; this table points at them.
CREATE TABLE particle_snapshots (
  stage_key TEXT NOT NULL REFERENCES stages(stage_key),           -- analyze stage
  snapshot  INTEGER NOT NULL,
  path      TEXT NOT NULL,                -- CSV: particle, x, y, z, radius, b, z_contacts, pe
  sha256    TEXT NOT NULL,
  particles INTEGER NOT NULL,
  PRIMARY KEY (stage_key, snapshot)
) WITHOUT ROWID;

CREATE TABLE slip_events (
  stage_key    TEXT NOT NULL REFERENCES stages(stage_key),        -- events stage
  event_index  INTEGER NOT NULL,
  t_start      REAL NOT NULL,             -- s, peak of mu before the slip
  t_end        REAL NOT NULL,             -- s, trough after it
  mu_before    REAL NOT NULL,
  mu_after     REAL NOT NULL,
  mu_drop      REAL NOT NULL,
  b_mean_before REAL,                     -- last snapshot at or before t_start
  b_mean_peak  REAL,                      -- largest b_mean in [t_start, t_end]
  PRIMARY KEY (stage_key, event_index)
) WITHOUT ROWID;

-- Views: each run's signals with its parameters as columns.
CREATE VIEW run_time_series AS
  SELECT r.run_id, r.run_label, r.sample_label, r.protocol, r.confining_stress, ts.*
  FROM runs r JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role LIKE 'shear/%'
  JOIN time_series ts ON ts.stage_key = rs.stage_key;

CREATE VIEW run_network AS
  SELECT r.run_id, r.run_label, r.sample_label, r.protocol, r.confining_stress, nm.*
  FROM runs r JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role LIKE 'analyze/%'
  JOIN network_measures nm ON nm.stage_key = rs.stage_key;

CREATE VIEW run_slip_events AS
  SELECT r.run_id, r.run_label, r.sample_label, r.protocol, r.confining_stress, se.*
  FROM runs r JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role = 'events'
  JOIN slip_events se ON se.stage_key = rs.stage_key;
