package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;

/**
 * A relation of the repository with its events resolved: where {@code cue} is seen, applying
 * {@code behaviour} leads to {@code outcome}.
 *
 * @param cue       the cue event, or null where none is known
 * @param behaviour the behaviour
 * @param outcome   the outcome event
 * @param support   the number of TrajectorySets that showed it
 */
public record Affordance(AffordanceEvent cue, String behaviour, AffordanceEvent outcome, int support)
        implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;
}
