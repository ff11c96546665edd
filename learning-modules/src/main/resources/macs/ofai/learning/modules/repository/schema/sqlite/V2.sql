-- V2: the outcomes each current cue event foretells, with their frequencies (DESIGN 13).
-- A cue event that precedes several outcomes keeps them all: frequency = the relation's support over
-- the cue event's support (the applications it was seen in). The answer of predict for a view of
-- that cue event, before the weighing by distance.
CREATE VIEW cue_outcomes AS
SELECT t.behaviour, t.cue_event, t.outcome_event, t.support,
       SUM(t.support) OVER (PARTITION BY t.behaviour, t.cue_event) AS cue_support,
       CAST(t.support AS REAL) / SUM(t.support) OVER (PARTITION BY t.behaviour, t.cue_event) AS frequency,
       t.outcome_channels, t.cue_channels, t.run_id
FROM affordance_triples t
WHERE t.cue_event IS NOT NULL;
