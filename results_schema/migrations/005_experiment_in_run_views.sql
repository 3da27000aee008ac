-- The run views name their experiment, so that a query can keep to one experiment and one run
-- (results_schema/queries/: :experiment and :run, NULL for all) in a workdir that holds several.
DROP VIEW run_time_series;
DROP VIEW run_network;
DROP VIEW run_slip_events;
DROP VIEW run_slip_statistics;

CREATE VIEW run_time_series AS
  SELECT e.name AS experiment, r.run_id, r.run_label, r.sample_label, r.protocol,
         r.confining_stress, ts.*
  FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id
  JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role LIKE 'shear/%'
  JOIN time_series ts ON ts.stage_key = rs.stage_key;

CREATE VIEW run_network AS
  SELECT e.name AS experiment, r.run_id, r.run_label, r.sample_label, r.protocol,
         r.confining_stress, nm.*
  FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id
  JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role LIKE 'analyze/%'
  JOIN network_measures nm ON nm.stage_key = rs.stage_key;

CREATE VIEW run_slip_events AS
  SELECT e.name AS experiment, r.run_id, r.run_label, r.sample_label, r.protocol,
         r.confining_stress, se.*
  FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id
  JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role = 'events'
  JOIN slip_events se ON se.stage_key = rs.stage_key;

CREATE VIEW run_slip_statistics AS
  SELECT e.name AS experiment, r.run_id, r.run_label, r.sample_label, r.protocol,
         r.confining_stress, ss.*
  FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id
  JOIN run_stages rs ON rs.run_id = r.run_id AND rs.role = 'events'
  JOIN slip_statistics ss ON ss.stage_key = rs.stage_key;
