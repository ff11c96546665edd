/**
 * The Affordance Representation Repository (spec 4.2, 5.1.5; the spec leaves it unspecified, this
 * package specifies it): cue events, behaviours and outcome events in n:m:l relations, each event
 * described by its relevant channels, its partition and its EventCharacterisers, with the learned
 * Partitioner's provenance; kept in a relational database (SQLite embedded, PostgreSQL shared) with
 * versioned schema migrations and documented SQL views; the feedback of planners (usage reports,
 * track records, doubtful DSGs); the RMI module, the one-time import of the pre-database store, and
 * a command to query it.
 */
package macs.ofai.learning.modules.repository;
