-- The paper's claims as statistics (issue 23): b-bar in parts and coordination numbers without
-- the plain z-bar's biases per snapshot; event classes; superposed-epoch statistics per class;
-- the stick phase pooled; b-bar as a warning of slip (docs/pipeline.md, "Statistics of a run").

-- b_mean = connected_fraction x b_mean_giant on a graph whose paths lie in its giant component.
ALTER TABLE network_measures ADD COLUMN connected_fraction REAL;  -- L(L-1)/(N(N-1)), L largest component
ALTER TABLE network_measures ADD COLUMN b_mean_giant REAL;        -- (mean_path_length - 1)/(L - 2)
ALTER TABLE network_measures ADD COLUMN z_bulk REAL;              -- z-bar of grains > 1 largest diameter from both plates' contact surfaces
ALTER TABLE network_measures ADD COLUMN bulk_grains INTEGER;      -- how many grains that is
ALTER TABLE network_measures ADD COLUMN z_load_bearing REAL;      -- 2 x contacts with f_n > 0.1 mean f_n / nodes
ALTER TABLE network_measures ADD COLUMN z_non_rattler REAL;       -- Thornton's (2C - N1)/(N - N0 - N1)

-- The spike test of issue 11 stays under names that say what it is: the largest b-bar in the
-- slip's window against the median and 1.4826 MAD of the stick snapshots before it.
ALTER TABLE slip_events RENAME COLUMN b_spike_z TO b_peak_robust_z;
ALTER TABLE slip_events RENAME COLUMN b_spike TO b_peak_above_stick;
ALTER TABLE slip_statistics RENAME COLUMN spike_fraction TO peak_above_stick_fraction;
ALTER TABLE slip_events ADD COLUMN event_class TEXT;  -- major, intermediate, micro (analysis.major_mu_drop, micro_mu_drop)

-- Per event and signal: the epoch scores (signals: b_mean, ln_path (ln(l - 1)), ln_connected
-- (ln f_conn), z_mean, z_bulk, z_load_bearing, z_non_rattler, thickness, mu).
CREATE TABLE slip_event_scores (
  stage_key   TEXT NOT NULL REFERENCES stages(stage_key),  -- events stage
  event_index INTEGER NOT NULL,
  signal      TEXT NOT NULL,
  s           REAL,   -- mean over the slip's second half - max(mean W-, mean W+), signal units
  s_scaled    REAL,   -- s / the noise pooled over the run's W- windows
  step        REAL,   -- mean W+ - mean W-
  dip         REAL,   -- mean over the slip's first half - mean of as many W- samples nearest it
  recovery    REAL,   -- mean over the slip's second half - mean over its first half
  PRIMARY KEY (stage_key, event_index, signal)
) WITHOUT ROWID;

-- Per event class (major, intermediate, micro, all) and signal.
CREATE TABLE epoch_statistics (
  stage_key      TEXT NOT NULL REFERENCES stages(stage_key),
  event_class    TEXT NOT NULL,
  signal         TEXT NOT NULL,
  events         INTEGER NOT NULL,  -- events of the class
  scored         INTEGER NOT NULL,  -- with enough samples in W-, the slip's second half and W+
  positive       INTEGER NOT NULL,  -- with s > 0
  fraction       REAL,              -- positive / scored, Wilson 95% interval below
  fraction_lo    REAL,
  fraction_hi    REAL,
  null_scored    INTEGER NOT NULL,  -- pseudo-events at random stick times
  null_positive  INTEGER NOT NULL,
  null_fraction  REAL,              -- the false-positive rate of s > 0 (about 1/3 for noise)
  null_lo        REAL,
  null_hi        REAL,
  noise          REAL,              -- pooled within-window standard deviation of W-, signal units
  mean_s_scaled  REAL,              -- mean of s / noise, bootstrap 95% band over events
  s_scaled_lo    REAL,
  s_scaled_hi    REAL,
  mean_step      REAL,
  step_lo        REAL,
  step_hi        REAL,
  mean_dip       REAL,
  dip_lo         REAL,
  dip_hi         REAL,
  null_mean_dip  REAL,              -- the dip at the pseudo-events
  mean_recovery  REAL,
  PRIMARY KEY (stage_key, event_class, signal)
) WITHOUT ROWID;

-- The stacked profile (signal - its W- mean) of a class against time from the slip's start
-- (alignment 'time', center in s) or against (t - t_start)/duration ('normalised').
CREATE TABLE epoch_profiles (
  stage_key   TEXT NOT NULL REFERENCES stages(stage_key),
  event_class TEXT NOT NULL,
  signal      TEXT NOT NULL,
  alignment   TEXT NOT NULL,
  bin         INTEGER NOT NULL,
  center      REAL NOT NULL,
  mean        REAL,     -- mean over events of each event's mean in the bin
  lo          REAL,     -- bootstrap 95% band over events
  hi          REAL,
  events      INTEGER NOT NULL,
  PRIMARY KEY (stage_key, event_class, signal, alignment, bin)
) WITHOUT ROWID;

-- The stick phase pooled: x regressed on the phase (0 after a slip, 1 at the next one's start)
-- with one offset per stick; band from a bootstrap over sticks.
CREATE TABLE stick_trends (
  stage_key TEXT NOT NULL REFERENCES stages(stage_key),
  signal    TEXT NOT NULL,
  sticks    INTEGER NOT NULL,
  samples   INTEGER NOT NULL,
  mean      REAL,   -- of the signal over the samples used
  slope     REAL,   -- change per unit phase, signal units
  slope_lo  REAL,
  slope_hi  REAL,
  PRIMARY KEY (stage_key, signal)
) WITHOUT ROWID;

-- A score as a warning of a major slip within the horizon, from stick samples only (none inside a
-- slip), the ROC weighted by the time each sample stands for; bands from a bootstrap over whole
-- stick-slip cycles. Scores: b_detrended, b_slope, ln_path, and the baselines mu, thickness,
-- time_since_slip.
CREATE TABLE precursor_skill (
  stage_key       TEXT NOT NULL REFERENCES stages(stage_key),
  score           TEXT NOT NULL,
  horizon         REAL NOT NULL,   -- s
  positives       INTEGER NOT NULL,  -- stick samples with a major slip starting within the horizon
  negatives       INTEGER NOT NULL,
  auc             REAL,
  auc_lo          REAL,
  auc_hi          REAL,
  threshold       REAL,            -- score at a false-alarm rate of analysis.false_alarm_rate
  targets         INTEGER NOT NULL,  -- major slips with stick samples before them
  warned          INTEGER NOT NULL,  -- of those, above the threshold just before the onset
  median_lead     REAL,            -- s, from which the score stays above threshold to the onset (0: not warned)
  lead_q1         REAL,
  lead_q3         REAL,
  auc_mu          REAL,            -- a logistic model of mu alone
  auc_with_mu     REAL,            -- of mu and the score
  delta_auc       REAL,            -- auc_with_mu - auc_mu, with its band
  delta_lo        REAL,
  delta_hi        REAL,
  PRIMARY KEY (stage_key, score, horizon)
) WITHOUT ROWID;

CREATE TABLE precursor_roc (
  stage_key           TEXT NOT NULL REFERENCES stages(stage_key),
  score               TEXT NOT NULL,
  horizon             REAL NOT NULL,
  point               INTEGER NOT NULL,
  false_positive_rate REAL NOT NULL,
  true_positive_rate  REAL NOT NULL,
  threshold           REAL,
  PRIMARY KEY (stage_key, score, horizon, point)
) WITHOUT ROWID;

CREATE VIEW run_slip_event_scores AS
  SELECT e.name AS experiment, r.run_id, r.run_label, r.sample_label, r.protocol,
         r.confining_stress, t.*
  FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id
  JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role = 'events'
  JOIN slip_event_scores t ON t.stage_key = rs.stage_key;

CREATE VIEW run_epoch_statistics AS
  SELECT e.name AS experiment, r.run_id, r.run_label, r.sample_label, r.protocol,
         r.confining_stress, t.*
  FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id
  JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role = 'events'
  JOIN epoch_statistics t ON t.stage_key = rs.stage_key;

CREATE VIEW run_epoch_profiles AS
  SELECT e.name AS experiment, r.run_id, r.run_label, r.sample_label, r.protocol,
         r.confining_stress, t.*
  FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id
  JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role = 'events'
  JOIN epoch_profiles t ON t.stage_key = rs.stage_key;

CREATE VIEW run_stick_trends AS
  SELECT e.name AS experiment, r.run_id, r.run_label, r.sample_label, r.protocol,
         r.confining_stress, t.*
  FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id
  JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role = 'events'
  JOIN stick_trends t ON t.stage_key = rs.stage_key;

CREATE VIEW run_precursor_skill AS
  SELECT e.name AS experiment, r.run_id, r.run_label, r.sample_label, r.protocol,
         r.confining_stress, t.*
  FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id
  JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role = 'events'
  JOIN precursor_skill t ON t.stage_key = rs.stage_key;

CREATE VIEW run_precursor_roc AS
  SELECT e.name AS experiment, r.run_id, r.run_label, r.sample_label, r.protocol,
         r.confining_stress, t.*
  FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id
  JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role = 'events'
  JOIN precursor_roc t ON t.stage_key = rs.stage_key;
