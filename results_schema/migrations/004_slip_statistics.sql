-- Slip statistics (issue 11): what the layer did through each slip, b-bar's response in a window
-- around it, and a row of summary statistics per run.
ALTER TABLE slip_events ADD COLUMN duration REAL;          -- s, t_end - t_start
ALTER TABLE slip_events ADD COLUMN thickness_change REAL;  -- m, h(t_end) - h(t_start); < 0 compaction
ALTER TABLE slip_events ADD COLUMN z_mean_change REAL;     -- z-bar(t_end) - z-bar(t_start)
ALTER TABLE slip_events ADD COLUMN b_peak_delay REAL;      -- s, time of b_mean_peak - t_start
ALTER TABLE slip_events ADD COLUMN b_spike_z REAL;         -- (b_mean_peak - stick median) / robust std
ALTER TABLE slip_events ADD COLUMN b_spike INTEGER;        -- 1: b_mean_peak is a spike (analysis.spike_sigmas)

CREATE TABLE slip_statistics (
  stage_key          TEXT PRIMARY KEY REFERENCES stages(stage_key),  -- events stage
  events             INTEGER NOT NULL,  -- slip events (drops of at least analysis.min_mu_drop)
  spike_fraction     REAL NOT NULL,     -- of events whose b-bar peak is a spike
  mean_mu_drop       REAL,              -- mean friction drop
  b_slip_rate_r      REAL,              -- largest Pearson r of b-bar with -dmu/dt over lags
  b_slip_rate_lag    REAL,              -- s, its lag (positive: b-bar lags the slip rate)
  mean_normal_stress REAL NOT NULL,     -- Pa, the normal stress the layer carried (constant_force: not the nominal)
  mean_mu            REAL NOT NULL      -- mean tau / sigma over the shear
) WITHOUT ROWID;

CREATE VIEW run_slip_statistics AS
  SELECT r.run_id, r.run_label, r.sample_label, r.protocol, r.confining_stress, ss.*
  FROM runs r JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role = 'events'
  JOIN slip_statistics ss ON ss.stage_key = rs.stage_key;
