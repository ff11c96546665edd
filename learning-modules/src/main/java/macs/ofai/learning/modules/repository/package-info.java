/**
 * The Affordance Representation Repository (spec 4.2; the spec leaves it unspecified, this package
 * specifies it): cue events, behaviours and outcome events in n:m:l relations, each event described
 * by its relevant channels, its partition and its EventCharacterisers; an embedded durable store
 * (append-only log with fsync and atomic snapshots), the RMI module, and a command to query it.
 */
package macs.ofai.learning.modules.repository;
