package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;
import java.util.List;

/**
 * An outcome the given cues predict for a behaviour.
 *
 * @param behaviour   the behaviour to apply
 * @param outcome     the predicted outcome event
 * @param matchedCues the given cue events that relate to it
 * @param support     the summed support of those relations
 */
public record OutcomePrediction(String behaviour, AffordanceEvent outcome, List<String> matchedCues, int support)
        implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    public OutcomePrediction {
        matchedCues = List.copyOf(matchedCues);
    }
}
