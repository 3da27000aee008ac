-- Cost of the stages by kind: wall and CPU seconds, peak memory.
SELECT s.kind, count(*) AS stages, sum(p.wall_seconds) AS wall_seconds,
       sum(p.cpu_seconds) AS cpu_seconds, max(p.peak_memory_bytes) / 1048576.0 AS peak_mib
  FROM stages s JOIN provenance p USING (stage_key)
 GROUP BY s.kind ORDER BY wall_seconds DESC;
