-- V1: the affordance tables, the feedback tables and the planner's views (SQLite dialect).
-- The same schema as ../postgresql/V1.sql; only the identity columns and the string aggregation
-- are written differently. Times are epoch milliseconds (UTC). Statements end with ';' at the end
-- of a line (SchemaMigrations splits there).

-- One row: grows by one with every change of the affordances (push, removal, import, doubt).
CREATE TABLE repository_state (
    id       INTEGER PRIMARY KEY CHECK (id = 1),
    revision BIGINT  NOT NULL
);
INSERT INTO repository_state (id, revision) VALUES (1, 0);

-- One push of a behaviour's affordances, with the provenance of the partitioner that made them.
-- A later push of the same behaviour replaces it (replaced_by); nothing is ever deleted.
CREATE TABLE learning_run (
    run_id                    INTEGER PRIMARY KEY,
    behaviour                 TEXT    NOT NULL,
    application_spaces_module TEXT    NOT NULL,
    partitioner               TEXT    NOT NULL,
    partitioner_class         TEXT    NOT NULL,
    part                      TEXT    NOT NULL,
    learned_at                BIGINT  NOT NULL,
    stored_at                 BIGINT  NOT NULL,
    trajectory_sets           INTEGER NOT NULL,
    source                    TEXT    NOT NULL,
    replaced_by               BIGINT  REFERENCES learning_run (run_id),
    removed_at                BIGINT
);
CREATE INDEX learning_run_by_behaviour ON learning_run (behaviour, run_id);

-- The behaviours the repository answers for, and the run that is current for each.
CREATE TABLE behaviour (
    behaviour   TEXT   PRIMARY KEY,
    current_run BIGINT NOT NULL UNIQUE REFERENCES learning_run (run_id)
);

-- The TrajectorySets of the space when the run was learned.
CREATE TABLE run_trajectory_set (
    run_id            BIGINT NOT NULL REFERENCES learning_run (run_id),
    trajectory_set_id TEXT   NOT NULL,
    PRIMARY KEY (run_id, trajectory_set_id)
);

-- The learned TrajectorySets of each partition (= DSG of a GraphPartitioner).
CREATE TABLE partition_member (
    run_id            BIGINT  NOT NULL REFERENCES learning_run (run_id),
    partition_no      INTEGER NOT NULL,
    trajectory_set_id TEXT    NOT NULL,
    PRIMARY KEY (run_id, partition_no, trajectory_set_id)
);

-- The nodes of each partition's Dependency Sub-Graph: (trajectory ID, comparator, clusters).
CREATE TABLE dsg_node (
    run_id        BIGINT  NOT NULL REFERENCES learning_run (run_id),
    partition_no  INTEGER NOT NULL,
    trajectory_id TEXT    NOT NULL,
    comparator    TEXT    NOT NULL,
    clusters      TEXT    NOT NULL,
    PRIMARY KEY (run_id, partition_no, trajectory_id, comparator)
);

-- Cue events (pre-application) and outcome events (post-application).
CREATE TABLE event (
    event_pk     INTEGER PRIMARY KEY,
    run_id       BIGINT  NOT NULL REFERENCES learning_run (run_id),
    event_id     TEXT    NOT NULL,
    kind         TEXT    NOT NULL CHECK (kind IN ('CUE', 'OUTCOME')),
    partition_no INTEGER NOT NULL,
    support      INTEGER NOT NULL,
    UNIQUE (run_id, event_id)
);
CREATE INDEX event_by_id ON event (event_id);

CREATE TABLE event_channel (
    event_pk BIGINT NOT NULL REFERENCES event (event_pk),
    channel  TEXT   NOT NULL,
    PRIMARY KEY (event_pk, channel)
);

-- The EventCharacterisers of a run: kind, accuracy, and the stored model itself (the XML of the
-- EventCharacteriser file format, model_sha256 its digest, model_reference where the learning
-- keeps the same object).
CREATE TABLE characteriser (
    characteriser_pk  INTEGER PRIMARY KEY,
    run_id            BIGINT  NOT NULL REFERENCES learning_run (run_id),
    name              TEXT    NOT NULL,
    class_name        TEXT    NOT NULL,
    kind              TEXT    NOT NULL CHECK (kind IN ('PROTOTYPE', 'NEURAL_NETWORK', 'OTHER')),
    channels          TEXT    NOT NULL,
    resolution        INTEGER,
    training_accuracy DOUBLE PRECISION,
    test_accuracy     DOUBLE PRECISION,
    majority_rate     DOUBLE PRECISION,
    test_sets         INTEGER,
    model_reference   TEXT    NOT NULL,
    model_sha256      TEXT    NOT NULL,
    document          TEXT    NOT NULL,
    UNIQUE (run_id, name)
);

-- The prototype trajectories of a PROTOTYPE characteriser: one per (partition, channel, part), made
-- of that many member trajectories, resampled to that many points.
CREATE TABLE prototype (
    characteriser_pk BIGINT  NOT NULL REFERENCES characteriser (characteriser_pk),
    partition_no     INTEGER NOT NULL,
    channel          TEXT    NOT NULL,
    part             TEXT    NOT NULL,
    data_type        TEXT    NOT NULL,
    members          INTEGER NOT NULL,
    points           INTEGER NOT NULL,
    PRIMARY KEY (characteriser_pk, partition_no, channel, part)
);

CREATE TABLE event_characteriser (
    event_pk         BIGINT NOT NULL REFERENCES event (event_pk),
    characteriser_pk BIGINT NOT NULL REFERENCES characteriser (characteriser_pk),
    PRIMARY KEY (event_pk, characteriser_pk)
);

-- The n:m:l relations: where the cue is seen (NULL: no cue is known), the behaviour leads to the outcome.
CREATE TABLE relation (
    relation_pk      INTEGER PRIMARY KEY,
    run_id           BIGINT  NOT NULL REFERENCES learning_run (run_id),
    cue_event_pk     BIGINT  REFERENCES event (event_pk),
    outcome_event_pk BIGINT  NOT NULL REFERENCES event (event_pk),
    support          INTEGER NOT NULL
);
CREATE INDEX relation_by_run ON relation (run_id);
CREATE INDEX relation_by_cue ON relation (cue_event_pk);

-- Feedback (spec 5.1.5): a planner used an affordance; what it predicted, what it observed.
CREATE TABLE usage_report (
    report_pk            INTEGER PRIMARY KEY,
    relation_pk          BIGINT  NOT NULL REFERENCES relation (relation_pk),
    observed_outcome_id  TEXT,
    outcome_as_predicted BOOLEAN NOT NULL,
    reporter             TEXT    NOT NULL,
    used_at              BIGINT  NOT NULL,
    stored_at            BIGINT  NOT NULL
);
CREATE INDEX usage_report_by_relation ON usage_report (relation_pk);

-- A DSG of a run whose predictions failed beyond the limit: the learning re-partitions its space.
CREATE TABLE doubtful_dsg (
    run_id             BIGINT           NOT NULL REFERENCES learning_run (run_id),
    partition_no       INTEGER          NOT NULL,
    marked_at          BIGINT           NOT NULL,
    uses               INTEGER          NOT NULL,
    failures           INTEGER          NOT NULL,
    failure_rate_limit DOUBLE PRECISION NOT NULL,
    minimum_uses       INTEGER          NOT NULL,
    PRIMARY KEY (run_id, partition_no)
);

-- Stores of the pre-database format imported once (by the SHA-256 of their files).
CREATE TABLE legacy_import (
    sha256      TEXT    PRIMARY KEY,
    source      TEXT    NOT NULL,
    imported_at BIGINT  NOT NULL,
    behaviours  INTEGER NOT NULL
);

-- ---------------------------------------------------------------- views (documented in the README)

-- Every event with its channels and characterisers as sorted comma-separated lists.
CREATE VIEW event_summary AS
SELECT e.event_pk, e.run_id, r.behaviour, e.event_id, e.kind, e.partition_no, e.support,
       (SELECT group_concat(channel, ',') FROM
           (SELECT c.channel FROM event_channel c WHERE c.event_pk = e.event_pk ORDER BY c.channel)) AS channels,
       (SELECT group_concat(name, ',') FROM
           (SELECT k.name FROM event_characteriser ek JOIN characteriser k ON k.characteriser_pk = ek.characteriser_pk
            WHERE ek.event_pk = e.event_pk ORDER BY k.name)) AS characterisers
FROM event e JOIN learning_run r ON r.run_id = e.run_id;

-- The track record of every relation: uses reported, failed predictions, failure rate.
CREATE VIEW affordance_track_record AS
SELECT rel.relation_pk, rel.run_id, run.behaviour, cue.event_id AS cue_event, outc.event_id AS outcome_event,
       outc.partition_no AS dsg,
       (SELECT count(*) FROM usage_report u WHERE u.relation_pk = rel.relation_pk) AS uses,
       (SELECT count(*) FROM usage_report u WHERE u.relation_pk = rel.relation_pk AND NOT u.outcome_as_predicted) AS failures,
       (SELECT CASE WHEN count(*) = 0 THEN NULL
                    ELSE CAST(sum(CASE WHEN u.outcome_as_predicted THEN 0 ELSE 1 END) AS DOUBLE PRECISION) / count(*) END
        FROM usage_report u WHERE u.relation_pk = rel.relation_pk) AS failure_rate
FROM relation rel
JOIN learning_run run ON run.run_id = rel.run_id
JOIN event outc ON outc.event_pk = rel.outcome_event_pk
LEFT JOIN event cue ON cue.event_pk = rel.cue_event_pk;

-- Every relation of every run, with its events, track record and whether it is current.
-- (Written over the tables, not over event_summary, so that a condition on behaviour or run_id
-- reaches the indexes.)
CREATE VIEW affordance_history AS
SELECT run.behaviour, cue.event_id AS cue_event, outc.event_id AS outcome_event, rel.support,
       outc.partition_no AS dsg,
       (SELECT group_concat(channel, ',') FROM
           (SELECT c.channel FROM event_channel c WHERE c.event_pk = cue.event_pk ORDER BY c.channel)) AS cue_channels,
       (SELECT group_concat(channel, ',') FROM
           (SELECT c.channel FROM event_channel c WHERE c.event_pk = outc.event_pk ORDER BY c.channel)) AS outcome_channels,
       (SELECT group_concat(name, ',') FROM
           (SELECT k.name FROM event_characteriser ek JOIN characteriser k ON k.characteriser_pk = ek.characteriser_pk
            WHERE ek.event_pk = cue.event_pk ORDER BY k.name)) AS cue_characterisers,
       (SELECT group_concat(name, ',') FROM
           (SELECT k.name FROM event_characteriser ek JOIN characteriser k ON k.characteriser_pk = ek.characteriser_pk
            WHERE ek.event_pk = outc.event_pk ORDER BY k.name)) AS outcome_characterisers,
       (SELECT count(*) FROM usage_report u WHERE u.relation_pk = rel.relation_pk) AS uses,
       (SELECT count(*) FROM usage_report u WHERE u.relation_pk = rel.relation_pk AND NOT u.outcome_as_predicted) AS failures,
       EXISTS (SELECT 1 FROM doubtful_dsg d WHERE d.run_id = run.run_id AND d.partition_no = outc.partition_no) AS doubtful,
       EXISTS (SELECT 1 FROM behaviour b WHERE b.current_run = run.run_id) AS is_current,
       run.run_id, run.partitioner, run.learned_at, run.stored_at, run.replaced_by, run.removed_at, rel.relation_pk
FROM relation rel
JOIN learning_run run ON run.run_id = rel.run_id
JOIN event outc ON outc.event_pk = rel.outcome_event_pk
LEFT JOIN event cue ON cue.event_pk = rel.cue_event_pk;

-- The affordance triples (cue event, behaviour, outcome event) the repository answers with now:
-- the relations of each behaviour's current run.
CREATE VIEW affordance_triples AS
SELECT h.behaviour, h.cue_event, h.outcome_event, h.support, h.dsg, h.cue_channels, h.outcome_channels,
       h.cue_characterisers, h.outcome_characterisers, h.uses, h.failures, h.doubtful, h.run_id, h.partitioner,
       h.learned_at, h.relation_pk
FROM behaviour b JOIN affordance_history h ON h.run_id = b.current_run;

-- The current cue and outcome events.
CREATE VIEW cue_events AS
SELECT s.* FROM event_summary s JOIN behaviour b ON b.current_run = s.run_id WHERE s.kind = 'CUE';
CREATE VIEW outcome_events AS
SELECT s.* FROM event_summary s JOIN behaviour b ON b.current_run = s.run_id WHERE s.kind = 'OUTCOME';

-- The characterisers describing each current event: kind, accuracy, model.
CREATE VIEW event_characterisers AS
SELECT r.behaviour, e.event_id, e.kind AS event_kind, k.name AS characteriser, k.kind, k.class_name,
       k.channels, k.resolution, k.training_accuracy, k.test_accuracy, k.majority_rate, k.test_sets,
       k.model_reference, k.model_sha256, e.run_id
FROM event e
JOIN behaviour b ON b.current_run = e.run_id
JOIN learning_run r ON r.run_id = e.run_id
JOIN event_characteriser ek ON ek.event_pk = e.event_pk
JOIN characteriser k ON k.characteriser_pk = ek.characteriser_pk;

-- What made each run's partitions: space, partitioner, DSG nodes, members, when, from how many sets.
CREATE VIEW partitioner_provenance AS
SELECT r.run_id, r.behaviour AS application_space, r.application_spaces_module, r.partitioner,
       r.partitioner_class, r.part, p.partition_no AS dsg, r.learned_at, r.trajectory_sets,
       (SELECT group_concat(node, ' ') FROM
           (SELECT n.trajectory_id || '/' || n.comparator || '{' || n.clusters || '}' AS node FROM dsg_node n
            WHERE n.run_id = r.run_id AND n.partition_no = p.partition_no ORDER BY n.trajectory_id, n.comparator)) AS dsg_nodes,
       (SELECT group_concat(trajectory_set_id, ',') FROM
           (SELECT m.trajectory_set_id FROM partition_member m
            WHERE m.run_id = r.run_id AND m.partition_no = p.partition_no ORDER BY m.trajectory_set_id)) AS members,
       EXISTS (SELECT 1 FROM behaviour b WHERE b.current_run = r.run_id) AS is_current
FROM learning_run r
JOIN event p ON p.run_id = r.run_id AND p.kind = 'OUTCOME';

-- The DSGs marked doubtful, with the run that replaced theirs (NULL while still current).
CREATE VIEW doubtful_dsgs AS
SELECT r.behaviour, d.run_id, d.partition_no AS dsg, d.uses, d.failures, d.failure_rate_limit, d.minimum_uses,
       d.marked_at, r.replaced_by,
       EXISTS (SELECT 1 FROM behaviour b WHERE b.current_run = r.run_id) AS is_current
FROM doubtful_dsg d JOIN learning_run r ON r.run_id = d.run_id;
