package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;
import java.util.Objects;

/**
 * One cue–behaviour–outcome relation of the repository: applying {@code behaviour} where
 * {@code cueEventID} is seen leads to {@code outcomeEventID}. Relations are n:m:l: one cue may
 * relate to several behaviours and outcomes, one outcome to several cues, and so on.
 *
 * @param cueEventID     the cue event, or null where no cue is known (the outcome happens regardless)
 * @param behaviour      the behaviour
 * @param outcomeEventID the outcome event
 * @param support        the number of TrajectorySets that showed it
 */
public record AffordanceRelation(String cueEventID, String behaviour, String outcomeEventID, int support)
        implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    public AffordanceRelation {
        Objects.requireNonNull(behaviour, "behaviour");
        Objects.requireNonNull(outcomeEventID, "outcomeEventID");
    }
}
