-- V3: every time in the views also as ISO 8601 UTC text beside its epoch milliseconds
-- (learned_at_utc, stored_at_utc, removed_at_utc, marked_at_utc), for people reading the rows.
-- The views are made again in dependency order; the tables are unchanged.
DROP VIEW cue_outcomes;
DROP VIEW affordance_triples;
DROP VIEW affordance_history;
DROP VIEW partitioner_provenance;
DROP VIEW doubtful_dsgs;
CREATE VIEW affordance_history AS
SELECT run.behaviour, cue.event_id AS cue_event, outc.event_id AS outcome_event, rel.support,
       outc.partition_no AS dsg,
       (SELECT string_agg(c.channel, ',' ORDER BY c.channel) FROM event_channel c
        WHERE c.event_pk = cue.event_pk) AS cue_channels,
       (SELECT string_agg(c.channel, ',' ORDER BY c.channel) FROM event_channel c
        WHERE c.event_pk = outc.event_pk) AS outcome_channels,
       (SELECT string_agg(k.name, ',' ORDER BY k.name) FROM event_characteriser ek
        JOIN characteriser k ON k.characteriser_pk = ek.characteriser_pk WHERE ek.event_pk = cue.event_pk) AS cue_characterisers,
       (SELECT string_agg(k.name, ',' ORDER BY k.name) FROM event_characteriser ek
        JOIN characteriser k ON k.characteriser_pk = ek.characteriser_pk WHERE ek.event_pk = outc.event_pk) AS outcome_characterisers,
       (SELECT count(*) FROM usage_report u WHERE u.relation_pk = rel.relation_pk) AS uses,
       (SELECT count(*) FROM usage_report u WHERE u.relation_pk = rel.relation_pk AND NOT u.outcome_as_predicted) AS failures,
       EXISTS (SELECT 1 FROM doubtful_dsg d WHERE d.run_id = run.run_id AND d.partition_no = outc.partition_no) AS doubtful,
       EXISTS (SELECT 1 FROM behaviour b WHERE b.current_run = run.run_id) AS is_current,
       run.run_id, run.partitioner, run.learned_at, run.stored_at, run.replaced_by, run.removed_at, rel.relation_pk,
       to_char(to_timestamp(run.learned_at / 1000.0) AT TIME ZONE 'UTC', 'YYYY-MM-DD"T"HH24:MI:SS.MS"Z"') AS learned_at_utc, to_char(to_timestamp(run.stored_at / 1000.0) AT TIME ZONE 'UTC', 'YYYY-MM-DD"T"HH24:MI:SS.MS"Z"') AS stored_at_utc,
       to_char(to_timestamp(run.removed_at / 1000.0) AT TIME ZONE 'UTC', 'YYYY-MM-DD"T"HH24:MI:SS.MS"Z"') AS removed_at_utc
FROM relation rel
JOIN learning_run run ON run.run_id = rel.run_id
JOIN event outc ON outc.event_pk = rel.outcome_event_pk
LEFT JOIN event cue ON cue.event_pk = rel.cue_event_pk;
CREATE VIEW affordance_triples AS
SELECT h.behaviour, h.cue_event, h.outcome_event, h.support, h.dsg, h.cue_channels, h.outcome_channels,
       h.cue_characterisers, h.outcome_characterisers, h.uses, h.failures, h.doubtful, h.run_id, h.partitioner,
       h.learned_at, h.relation_pk, h.learned_at_utc
FROM behaviour b JOIN affordance_history h ON h.run_id = b.current_run;
CREATE VIEW cue_outcomes AS
SELECT t.behaviour, t.cue_event, t.outcome_event, t.support,
       SUM(t.support) OVER (PARTITION BY t.behaviour, t.cue_event) AS cue_support,
       CAST(t.support AS DOUBLE PRECISION) / SUM(t.support) OVER (PARTITION BY t.behaviour, t.cue_event) AS frequency,
       t.outcome_channels, t.cue_channels, t.run_id
FROM affordance_triples t
WHERE t.cue_event IS NOT NULL;
CREATE VIEW partitioner_provenance AS
SELECT r.run_id, r.behaviour AS application_space, r.application_spaces_module, r.partitioner,
       r.partitioner_class, r.part, p.partition_no AS dsg, r.learned_at, to_char(to_timestamp(r.learned_at / 1000.0) AT TIME ZONE 'UTC', 'YYYY-MM-DD"T"HH24:MI:SS.MS"Z"') AS learned_at_utc,
       r.trajectory_sets,
       (SELECT string_agg(n.trajectory_id || '/' || n.comparator || '{' || n.clusters || '}', ' '
                           ORDER BY n.trajectory_id, n.comparator) FROM dsg_node n
        WHERE n.run_id = r.run_id AND n.partition_no = p.partition_no) AS dsg_nodes,
       (SELECT string_agg(m.trajectory_set_id, ',' ORDER BY m.trajectory_set_id) FROM partition_member m
        WHERE m.run_id = r.run_id AND m.partition_no = p.partition_no) AS members,
       EXISTS (SELECT 1 FROM behaviour b WHERE b.current_run = r.run_id) AS is_current
FROM learning_run r
JOIN event p ON p.run_id = r.run_id AND p.kind = 'OUTCOME';
CREATE VIEW doubtful_dsgs AS
SELECT r.behaviour, d.run_id, d.partition_no AS dsg, d.uses, d.failures, d.failure_rate_limit, d.minimum_uses,
       d.marked_at, to_char(to_timestamp(d.marked_at / 1000.0) AT TIME ZONE 'UTC', 'YYYY-MM-DD"T"HH24:MI:SS.MS"Z"') AS marked_at_utc, r.replaced_by,
       EXISTS (SELECT 1 FROM behaviour b WHERE b.current_run = r.run_id) AS is_current
FROM doubtful_dsg d JOIN learning_run r ON r.run_id = d.run_id;
